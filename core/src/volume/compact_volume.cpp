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

std::vector<uint16_t> narrow(const Volume& v) {
  std::vector<uint16_t> out(v.data.size() + 1, 0);
  std::transform(v.data.begin(), v.data.end(), out.begin(), [](float x) { return static_cast<uint16_t>(x); });
  return out;
}
}  // namespace

bool fitsUint16(const Volume& v) {
  if (v.minValue < 0.0f || v.maxValue > 65535.0f) return false;  // the common reject, without a pass
  return allOf(v.data.size(), [&](size_t i) { return fits<uint16_t>(v.data[i]); });
}

CompactVolume compactVolume(const Volume& v, const Volume& bound) {
  CompactVolume c;
  if (v.empty() || bound.dims != v.dims || bound.data.size() != v.data.size() || !fitsUint16(v) || !fitsUint16(bound))
    return c;
  c.dims = v.dims;
  c.value = narrow(v);
  c.bound = narrow(bound);
  return c;
}

CompactGradients compactGradients(const GradientVolume& g) {
  CompactGradients c;
  const bool exact = allOf(g.data.size(), [&](size_t i) {
    const glm::vec3 t = 2.0f * g.data[i];
    return fits<int16_t>(t.x) && fits<int16_t>(t.y) && fits<int16_t>(t.z);
  });
  if (g.empty() || !exact) return c;
  c.dims = g.dims;
  c.twice.assign(4 * (g.data.size() + 1), 0);
  for (size_t i = 0; i < g.data.size(); ++i)
    for (int k = 0; k < 3; ++k) c.twice[4 * i + k] = static_cast<int16_t>(2.0f * g.data[i][k]);
  return c;
}

}  // namespace vislab::volume
