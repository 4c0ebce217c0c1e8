#pragma once
#include <cstdint>
#include <vector>

#include "vislab/volume/gradient.h"
#include "vislab/volume/volume.h"

namespace vislab::volume {

// A volume as 16-bit integers, kept only where that is exact: every voxel an integer in [0, 65535] (unsigned) or
// else in [-32768, 32767] (signed), as the voxels of 8-bit scans and of integer-valued float files are. The CPU ray
// packets then gather a quarter of the bytes, and one 32-bit element brings a voxel together with its +x
// neighbour. One padding element after the last voxel, so that element never reaches past the end. Volumes whose
// voxels are 16-bit already (volume::NativeVoxels) need no copy: the packets gather those.
struct CompactVolume {
  glm::ivec3 dims{0};
  bool isSigned = false;        // value holds int16 bit patterns
  std::vector<uint16_t> value;  // x fastest, voxelCount + 1 entries (the last one 0)

  bool empty() const { return value.empty(); }
};

// Gradients as 16-bit integers where exact: each world component times a per-axis scale, as (x, y, z, 0) per voxel,
// so a voxel and its +x neighbour are one 16-byte load for the Phong packets. Central differences of integer voxels
// are halves of integers over the spacing: for a volume whose index axes lie along the world's (any spacing, axes
// flipped or swapped), scale 2 x the spacing of the index axis along that world axis makes every component an
// integer (2 for unit spacing). One padding voxel at the end, as CompactVolume.
// With the volume (the second compactGradients), the fourth element holds the voxel's value where the voxels fit 16
// bits exactly, as CompactVolume's bits: the Phong packets then read a voxel's value and gradient from one cache line
// (the stent CT's Phong frame waited on the separate arrays' lines).
struct CompactGradients {
  glm::ivec3 dims{0};
  glm::vec3 scale{2.0f};       // stored = gradient x scale, per world axis
  std::vector<int16_t> twice;  // 4 (voxelCount + 1) entries: x, y, z, value (or 0)
  bool holdsValues = false;    // the fourth elements are the voxels' values
  bool valuesSigned = false;   // ... as int16 (else uint16 bit patterns)

  bool empty() const { return twice.empty(); }
};

// True when every voxel of v is an integer in [0, 65535] (NaN is not).
bool fitsUint16(const Volume& v);
// True when every voxel of v is an integer in [-32768, 32767].
bool fitsInt16(const Volume& v);
// The compact copy of v, or an empty CompactVolume when it does not fit 16 bits exactly or v is 16-bit already.
CompactVolume compactVolume(const Volume& v);
// The scales that make the gradients of a volume with geometry geo integers (CompactGradients::scale): 2 x the
// spacing of the index axis along each world axis where the direction is a signed permutation, else 2.
glm::vec3 gradientScale(const Geometry& geo);
// The compact copy of g (computed with geometry geo), or empty where some scaled component is not an integer in
// [-32768, 32767] (within float rounding: 0.01).
CompactGradients compactGradients(const GradientVolume& g, const Geometry& geo);
// The same for the gradients g of v, with v's values in the fourth elements where they fit 16 bits exactly.
CompactGradients compactGradients(const GradientVolume& g, const Volume& v);

}  // namespace vislab::volume
