#include "vislab/filters/sobel.h"

#include <cmath>
#include <type_traits>
#include <vector>

namespace vislab::filters {

const fields::EnumNames& gradientPartNames() {
  static constexpr const char* kNames[] = {"x", "y", "magnitude", "direction"};
  static_assert(std::size(kNames) == static_cast<size_t>(GradientPart::Direction) + 1, "a name per value, in order");
  static constexpr const char* kLabels[] = {"x (gx)", "y (gy)", "magnitude", "direction (radians)"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}

namespace {
// Per row y, two padded helper rows (index 0 and w+1 hold the wrapped neighbours):
//   s[x] = f(x, y-1) + 2 f(x, y) + f(x, y+1)   (vertical smoothing, for gx)
//   d[x] = f(x, y+1) - f(x, y-1)               (vertical difference, for gy)
// so that, as the course's kernels applied as convolutions,
//   gx = s[x+1] - s[x-1]   and   gy = d[x-1] + 2 d[x] + d[x+1].
// gx > 0 where the field grows with x (column), gy > 0 where it grows with y (row).
// The magnitude row kernel, compiled twice (AVX2 and baseline x86-64) and chosen at run time: the
// filter is compute-bound at SSE width.
__attribute__((target_clones("avx2", "default"))) void magnitudeRow(const float* s, const float* d, float* o, int w) {
  for (int x = 0; x < w; ++x) {
    const float gx = s[x + 1] - s[x - 1], gy = d[x - 1] + 2.0f * d[x] + d[x + 1];
    o[x] = std::sqrt(gx * gx + gy * gy);
  }
}

template <typename Combine>
field::ScalarGrid sobelRows(const field::ScalarGrid& in, Combine combine) {
  const int w = in.width, h = in.height;
  field::ScalarGrid out(w, h);
  if (in.empty()) return out;
  std::vector<float> sBuf(static_cast<size_t>(w) + 2), dBuf(static_cast<size_t>(w) + 2);
  for (int y = 0; y < h; ++y) {
    const float* up = &in.data[static_cast<size_t>(field::wrapIndex(y + 1, h)) * w];
    const float* mid = &in.data[static_cast<size_t>(y) * w];
    const float* dn = &in.data[static_cast<size_t>(field::wrapIndex(y - 1, h)) * w];
    float* s = sBuf.data() + 1;
    float* d = dBuf.data() + 1;
    for (int x = 0; x < w; ++x) {
      s[x] = dn[x] + 2.0f * mid[x] + up[x];
      d[x] = up[x] - dn[x];
    }
    s[-1] = s[w - 1];
    s[w] = s[0];
    d[-1] = d[w - 1];
    d[w] = d[0];
    float* o = &out.data[static_cast<size_t>(y) * w];
    if constexpr (std::is_same_v<Combine, std::nullptr_t>) {
      magnitudeRow(s, d, o, w);
    } else {
      for (int x = 0; x < w; ++x) o[x] = combine(s[x + 1] - s[x - 1], d[x - 1] + 2.0f * d[x] + d[x + 1]);
    }
  }
  return out;
}
}  // namespace

SobelResult sobel(const field::ScalarGrid& in) {
  return {sobelPart(in, GradientPart::X), sobelPart(in, GradientPart::Y)};
}

field::ScalarGrid sobelPart(const field::ScalarGrid& in, GradientPart part) {
  switch (part) {
    case GradientPart::X:
      return sobelRows(in, [](float gx, float) { return gx; });
    case GradientPart::Y:
      return sobelRows(in, [](float, float gy) { return gy; });
    case GradientPart::Magnitude:
      return sobelRows(in, nullptr);
    case GradientPart::Direction:
      return sobelRows(in, [](float gx, float gy) { return std::atan2(gy, gx); });
  }
  return field::ScalarGrid(in.width, in.height);
}

}  // namespace vislab::filters
