#include "vislab/volume/volume.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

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

namespace {
// The lowest and highest of d[b..e), NaNs left out (integers have none: a loop the compiler vectorises).
template <typename T>
std::pair<float, float> rangeOf(const T* d, size_t b, size_t e) {
  T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
  if constexpr (std::is_floating_point_v<T>) {
    lo = std::numeric_limits<T>::infinity(), hi = -lo;
    for (size_t i = b; i < e; ++i)
      if (!std::isnan(d[i])) lo = std::min(lo, d[i]), hi = std::max(hi, d[i]);
  } else {
    for (size_t i = b; i < e; ++i) lo = std::min(lo, d[i]), hi = std::max(hi, d[i]);
  }
  if (b >= e || lo > hi) return {std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()};
  return {static_cast<float>(lo), static_cast<float>(hi)};
}
}  // namespace

// In parallel: a series' frames are read while one plays, and a mapped file's first pass here is its read.
void updateRange(Volume& v) {
  const size_t n = v.isNative() ? v.voxelCount() : v.data.size();
  auto range = [n](const auto* d) {
    using P = std::pair<float, float>;
    const P none{std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()};
    return tbb::parallel_reduce(
        tbb::blocked_range<size_t>(0, n, size_t{1} << 16), none,
        [d](const tbb::blocked_range<size_t>& r, P acc) {
          const P x = rangeOf(d, r.begin(), r.end());
          return P{std::min(acc.first, x.first), std::max(acc.second, x.second)};
        },
        [](P a, P b) {
          return P{std::min(a.first, b.first), std::max(a.second, b.second)};
        });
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
