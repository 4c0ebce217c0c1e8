#include "vislab/volume/compact_volume.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <limits>

namespace vislab::volume {

namespace {
// x is an integer that the 16-bit type T holds.
template <typename T>
bool fits(float x) {
  return x >= static_cast<float>(std::numeric_limits<T>::min()) &&
         x <= static_cast<float>(std::numeric_limits<T>::max()) && static_cast<float>(static_cast<T>(x)) == x;
}

// pred(i) for every i < n, in parallel; stops early in each block once one fails.
template <typename Pred>
bool allOf(size_t n, Pred pred) {
  return tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, n), true,
      [&](const tbb::blocked_range<size_t>& r, bool ok) {
        for (size_t i = r.begin(); ok && i < r.end(); ++i) ok = pred(i);
        return ok;
      },
      [](bool a, bool b) { return a && b; });
}

// The voxels as T's bit patterns, and the padding.
template <typename T>
std::vector<uint16_t> narrow(const Volume& v) {
  std::vector<uint16_t> out(v.voxelCount() + 1, 0);
  visitVoxels(v, [&](const auto* d) {
    std::transform(d, d + v.voxelCount(), out.begin(), [](auto x) { return static_cast<uint16_t>(static_cast<T>(x)); });
  });
  return out;
}

template <typename T>
bool fitsAll(const Volume& v) {
  if (v.minValue < static_cast<float>(std::numeric_limits<T>::min()) ||
      v.maxValue > static_cast<float>(std::numeric_limits<T>::max()))
    return false;                 // the common reject, without a pass
  if (v.isNative()) return true;  // integers within the range
  return allOf(v.data.size(), [&](size_t i) { return fits<T>(v.data[i]); });
}
}  // namespace

bool fitsUint16(const Volume& v) {
  return fitsAll<uint16_t>(v);
}

bool fitsInt16(const Volume& v) {
  return fitsAll<int16_t>(v);
}

CompactVolume compactVolume(const Volume& v) {
  CompactVolume c;
  const bool sixteen =
      std::holds_alternative<VoxelVector<uint16_t>>(v.native) || std::holds_alternative<VoxelVector<int16_t>>(v.native);
  if (v.empty() || sixteen) return c;
  if (fitsUint16(v)) {
    c.value = narrow<uint16_t>(v);
  } else if (fitsInt16(v)) {
    c.value = narrow<int16_t>(v);
    c.isSigned = true;
  } else {
    return c;
  }
  c.dims = v.dims;
  return c;
}

glm::vec3 gradientScale(const Geometry& geo) {
  glm::vec3 scale(2.0f);
  for (int w = 0; w < 3; ++w) {  // world axis w: the index axis whose direction column points along it
    int along = -1;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 col = geo.direction[k];
      const bool axis = std::fabs(std::fabs(col[w]) - 1.0) < 1e-9 && std::fabs(col[(w + 1) % 3]) < 1e-9 &&
                        std::fabs(col[(w + 2) % 3]) < 1e-9;
      if (axis) along = k;
    }
    if (along < 0) return glm::vec3(2.0f);  // oblique: the components mix axes
    scale[w] = static_cast<float>(2.0 * geo.spacing[along]);
  }
  return scale;
}

namespace {
// x is within float rounding of an integer that int16 holds.
bool nearInt16(float x) {
  return x >= -32768.0f && x <= 32767.0f && std::fabs(x - std::nearbyint(x)) <= 0.01f;
}
}  // namespace

CompactGradients compactGradients(const GradientVolume& g, const Geometry& geo) {
  CompactGradients c;
  const glm::vec3 scale = gradientScale(geo);
  const bool exact = allOf(g.data.size(), [&](size_t i) {
    const glm::vec3 t = scale * g.data[i];
    return nearInt16(t.x) && nearInt16(t.y) && nearInt16(t.z);
  });
  if (g.empty() || !exact) return c;
  c.dims = g.dims;
  c.scale = scale;
  c.twice.assign(4 * (g.data.size() + 1), 0);
  for (size_t i = 0; i < g.data.size(); ++i)
    for (int k = 0; k < 3; ++k) c.twice[4 * i + k] = static_cast<int16_t>(std::nearbyint(scale[k] * g.data[i][k]));
  return c;
}

CompactGradients compactGradients(const GradientVolume& g, const Volume& v) {
  CompactGradients c = compactGradients(g, v.geometry);
  if (c.empty() || v.dims != g.dims) return c;
  const bool isUnsigned = fitsUint16(v);
  if (!isUnsigned && !fitsInt16(v)) return c;
  visitVoxels(v, [&](const auto* d) {
    for (size_t i = 0; i < v.voxelCount(); ++i)
      c.twice[4 * i + 3] = isUnsigned ? static_cast<int16_t>(static_cast<uint16_t>(d[i])) : static_cast<int16_t>(d[i]);
  });
  c.holdsValues = true;
  c.valuesSigned = !isUnsigned;
  return c;
}

}  // namespace vislab::volume
