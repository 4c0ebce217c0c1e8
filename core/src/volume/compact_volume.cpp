#include "vislab/volume/compact_volume.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>

namespace vislab::volume {

namespace {
bool fitsValue(float x) {
  return x >= 0.0f && x <= 65535.0f && static_cast<float>(static_cast<uint16_t>(x)) == x;
}

std::vector<uint16_t> narrow(const Volume& v) {
  std::vector<uint16_t> out(v.data.size() + 1, 0);
  std::transform(v.data.begin(), v.data.end(), out.begin(), [](float x) { return static_cast<uint16_t>(x); });
  return out;
}
}  // namespace

bool fitsUint16(const Volume& v) {
  if (v.minValue < 0.0f || v.maxValue > 65535.0f) return false;  // the common reject, without a pass
  return tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, v.data.size()), true,
      [&](const tbb::blocked_range<size_t>& r, bool ok) {
        for (size_t i = r.begin(); ok && i < r.end(); ++i) ok = fitsValue(v.data[i]);
        return ok;
      },
      [](bool a, bool b) { return a && b; });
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
  if (g.empty()) return c;
  auto fits = [](float x) {
    return x >= -32768.0f && x <= 32767.0f && static_cast<float>(static_cast<int16_t>(x)) == x;
  };
  const bool ok = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, g.data.size()), true,
      [&](const tbb::blocked_range<size_t>& r, bool all) {
        for (size_t i = r.begin(); all && i < r.end(); ++i)
          all = fits(2.0f * g.data[i].x) && fits(2.0f * g.data[i].y) && fits(2.0f * g.data[i].z);
        return all;
      },
      [](bool a, bool b) { return a && b; });
  if (!ok) return c;
  c.dims = g.dims;
  c.twice.assign(4 * (g.data.size() + 1), 0);
  for (size_t i = 0; i < g.data.size(); ++i)
    for (int k = 0; k < 3; ++k) c.twice[4 * i + k] = static_cast<int16_t>(2.0f * g.data[i][k]);
  return c;
}

}  // namespace vislab::volume
