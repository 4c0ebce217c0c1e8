#include "vislab/volume/volume.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

namespace vislab::volume {

size_t Volume::bytesPerVoxel() const {
  return std::visit(
      [](const auto& n) -> size_t {
        using N = std::decay_t<decltype(n)>;
        if constexpr (std::is_same_v<N, std::monostate>)
          return sizeof(float);
        else
          return sizeof(typename N::value_type);
      },
      native);
}

uint64_t Volume::voxelBytes() const {
  if (!isNative()) return static_cast<uint64_t>(data.size()) * sizeof(float);
  return static_cast<uint64_t>(voxelCount() + kNativePadding) * bytesPerVoxel();
}

void updateRange(Volume& v) {
  const size_t n = v.isNative() ? v.voxelCount() : v.data.size();
  auto range = [n](const auto* d) {
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (size_t i = 0; i < n; ++i) {
      const float x = static_cast<float>(d[i]);
      if (std::isnan(x)) continue;
      lo = x < lo ? x : lo;
      hi = x > hi ? x : hi;
    }
    return std::pair{lo, hi};
  };
  const auto [lo, hi] = v.empty() ? std::pair{1.0f, 0.0f} : visitVoxels(v, range);
  v.minValue = lo <= hi ? lo : 0.0f;
  v.maxValue = lo <= hi ? hi : 0.0f;
}

VoxelVector<float> floatVoxels(const Volume& v) {
  if (!v.isNative()) return v.data;
  VoxelVector<float> out(v.voxelCount());
  visitVoxels(v, [&](const auto* d) { std::copy_n(d, out.size(), out.begin()); });
  return out;
}

Volume withFloatVoxels(const Volume& v) {
  if (!v.isNative()) return v;
  Volume f;
  f.dims = v.dims;
  f.data = floatVoxels(v);
  f.type = v.type;
  f.minValue = v.minValue;
  f.maxValue = v.maxValue;
  f.geometry = v.geometry;
  f.arrayName = v.arrayName;
  f.arrays = v.arrays;
  f.arrayKind = v.arrayKind;
  f.warnings = v.warnings;
  return f;
}

bool floatsWhenSmall(const Volume& v) {
  return v.isNative() && v.voxelCount() < kFloatBelowVoxels;
}

void floatWhereSmall(Volume& v) {
  if (floatsWhenSmall(v)) toFloatStorage(v);
}

void toFloatStorage(Volume& v) {
  if (!v.isNative()) return;
  v.data = floatVoxels(v);
  v.native = std::monostate{};
}

}  // namespace vislab::volume
