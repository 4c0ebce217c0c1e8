#pragma once
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/volume/volume.h"

namespace vislab::volume {

// The skip bound that MIP and compositing jump by: where the bound at a sample is no larger than the running
// maximum (MIP), or inside the TF's leading transparent run (compositing), the samples of the next kBoundSkipVoxels
// voxels cannot change the picture and are skipped. The CPU reads the bound at the sample's truncated position q;
// the samples within kBoundSkipVoxels of it (per axis) read the trilinear corners of positions in
// [q - kBoundSkipVoxels, q + 1 + kBoundSkipVoxels): voxels q - kBoundSkipVoxels to q + kBoundSkipVoxels + 1, which
// the bound at q must cover (kBoundBelow below, kBoundAbove above). The GPU reads a filtered bound, up to 1 voxel
// from the sample: its bound per voxel covers kBoundReach on both sides.
constexpr int kBoundSkipVoxels = 4;
constexpr int kBoundBelow = kBoundSkipVoxels, kBoundAbove = kBoundSkipVoxels + 1;
constexpr int kBoundReach = kBoundSkipVoxels + 2;
// Compositing: after a bound read that found something within reach (a noisy run of transparent values, say), the
// next kBoundRecheckSamples samples that would read it do not. The picture is the same either way: a jump passes
// over transparent samples only, and the samples it would have passed are taken and add nothing. Each read saved is
// a gather: in the stent CT's noise they were a quarter of an unshaded frame (128 against 16, 32, 64 and a wait that
// doubled from 1: the fastest there, and no slower on the MRI head or a 512^3 CT).
constexpr int kBoundRecheckSamples = 128;
// Samples from one to the next that may be taken after a jump at this step: the kBoundSkipVoxels voxels hold
// floor(kBoundSkipVoxels / step) skipped samples.
inline int boundJumpSamples(float step) {
  return static_cast<int>(kBoundSkipVoxels / step) + 1;
}

// The skip bound at brick resolution: per cell of kCell^3 voxels c kCell to c kCell + kCell - 1 along each axis, the
// largest voxel from kBoundBelow below the cell to kBoundAbove above it (13 voxels for 4-voxel cells, as many as a
// bound per voxel over kBoundReach on both sides spans), clipped to the volume; NaN voxels count as +inf, so nothing
// near one is skipped. 1 / 16 of a float per voxel instead of a float volume, and a grid small enough to stay in
// cache where the rays gather it.
struct BoundGrid {
  static constexpr int kShift = 2;
  static constexpr int kCell = 1 << kShift;  // voxels per cell along each axis
  glm::ivec3 dims{0};                        // the volume's voxels
  glm::ivec3 cells{0};                       // ceil(dims / kCell)
  std::vector<float> max;                    // per cell, x fastest

  bool empty() const { return max.empty(); }
  size_t cellIndex(glm::ivec3 voxel) const {
    const glm::ivec3 c = voxel >> kShift;
    return (static_cast<size_t>(c.z) * cells.y + c.y) * cells.x + c.x;
  }
  // The bound at a voxel inside the volume.
  float at(glm::ivec3 voxel) const { return max[cellIndex(voxel)]; }
};

// The bound grid of v (tile-parallel, TBB): one pass over the voxels, then small passes over the cells' rows.
BoundGrid boundGrid(const Volume& v);

// The GPU's bound per voxel (dilatedMax(v, kBoundReach)): its filtered fetch reads it beside each voxel.
Volume voxelSkipBound(const Volume& v);

}  // namespace vislab::volume
