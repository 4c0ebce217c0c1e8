#pragma once
#include "vislab/volume/volume.h"

namespace vislab::volume {

// Grey-value dilation: every voxel becomes the largest voxel of the (2 radius + 1)^3 cube around it (clipped
// to the volume). Separable (one pass per axis) with the van Herk / Gil-Werman running maximum, three
// comparisons per voxel and pass whatever the radius. The GPU MIP skips ahead where this bounds what the
// next samples can reach (see shaders/raycast.frag). radius < 1 returns a copy.
Volume dilatedMax(const Volume& v, int radius);

}  // namespace vislab::volume
