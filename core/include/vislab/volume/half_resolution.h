#pragma once
#include "vislab/volume/volume.h"

namespace vislab::volume {

// A volume at half the resolution along each axis, for previews (the lab marches it while a drag cannot keep up at
// full resolution): voxel j is the mean of the 2 x 2 x 2 block of voxels 2j .. 2j + 1 (a block cut by an odd edge
// repeats its last voxel), dims (d + 1) / 2. Each voxel sits at its block's centre, full index 2j + 0.5: the
// spacing doubles and the origin moves by half a voxel along each axis, so the preview covers the same world box
// (to within half a voxel at each end). Type, arrays and warnings are kept; the range is the preview's own.
Volume halfResolution(const Volume& v);

}  // namespace vislab::volume
