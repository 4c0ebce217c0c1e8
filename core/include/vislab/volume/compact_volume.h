#pragma once
#include <cstdint>
#include <vector>

#include "vislab/volume/gradient.h"
#include "vislab/volume/volume.h"

namespace vislab::volume {

// A volume and its skip bound (volume::skipBound) as 16-bit unsigned integers, kept only where that is exact:
// every voxel an integer in [0, 65535], as the voxels of 8- and 16-bit unsigned scans are. The CPU ray packets
// then gather half the bytes, and one 32-bit element brings a voxel together with its +x neighbour. Each array
// has one padding element after the last voxel, so that element never reaches past the end.
struct CompactVolume {
  glm::ivec3 dims{0};
  std::vector<uint16_t> value, bound;  // x fastest, voxelCount + 1 entries each (the last one 0)

  bool empty() const { return value.empty(); }
};

// Gradients as 16-bit integers where exact: twice each component (central differences of integer voxels are
// halves) as (x, y, z, 0) per voxel, so a voxel and its +x neighbour are one 16-byte load for the Phong packets.
// One padding voxel at the end, as CompactVolume.
struct CompactGradients {
  glm::ivec3 dims{0};
  std::vector<int16_t> twice;  // 4 (voxelCount + 1) entries

  bool empty() const { return twice.empty(); }
};

// True when every voxel of v is an integer in [0, 65535] (NaN is not).
bool fitsUint16(const Volume& v);
// The compact copies of v and bound, or an empty CompactVolume when either does not fit 16 bits exactly or
// their dims differ.
CompactVolume compactVolume(const Volume& v, const Volume& bound);
// The compact copy of g, or empty where some 2 g is not an integer in [-32768, 32767].
CompactGradients compactGradients(const GradientVolume& g);

}  // namespace vislab::volume
