#include "vislab/filters/sobel.h"

#include <cmath>

namespace vislab::filters {

namespace {
// Row pointers of rows y-1, y, y+1 (wrapped).
struct Rows {
  const float* dn;
  const float* mid;
  const float* up;
};
Rows rowsAround(const field::ScalarGrid& in, int y) {
  const int w = in.width, h = in.height;
  return {&in.data[static_cast<size_t>(field::wrapIndex(y - 1, h)) * w], &in.data[static_cast<size_t>(y) * w],
          &in.data[static_cast<size_t>(field::wrapIndex(y + 1, h)) * w]};
}
// Kx as a convolution: gx = sum_dy w(dy) (f(x+1, y+dy) - f(x-1, y+dy)), w = 1 2 1.
inline float gxAt(const Rows& r, int xl, int x, int xr) {
  (void)x;
  return (r.dn[xr] - r.dn[xl]) + 2.0f * (r.mid[xr] - r.mid[xl]) + (r.up[xr] - r.up[xl]);
}
// Ky as a convolution: gy = sum_dx w(dx) (f(x+dx, y+1) - f(x+dx, y-1)).
inline float gyAt(const Rows& r, int xl, int x, int xr) {
  return (r.up[xl] - r.dn[xl]) + 2.0f * (r.up[x] - r.dn[x]) + (r.up[xr] - r.dn[xr]);
}

template <typename Op>
void forEachCell(const field::ScalarGrid& in, field::ScalarGrid& out, Op op) {
  const int w = in.width;
  for (int y = 0; y < in.height; ++y) {
    const Rows r = rowsAround(in, y);
    float* o = &out.data[static_cast<size_t>(y) * w];
    for (int x = 1; x + 1 < w; ++x) o[x] = op(r, x - 1, x, x + 1);
    o[0] = op(r, field::wrapIndex(-1, w), 0, field::wrapIndex(1, w));
    if (w > 1) o[w - 1] = op(r, w - 2, w - 1, 0);
  }
}
}  // namespace

SobelResult sobel(const field::ScalarGrid& in) {
  SobelResult res{field::ScalarGrid(in.width, in.height), field::ScalarGrid(in.width, in.height)};
  res.gx = sobelPart(in, GradientPart::X);
  res.gy = sobelPart(in, GradientPart::Y);
  return res;
}

field::ScalarGrid sobelPart(const field::ScalarGrid& in, GradientPart part) {
  field::ScalarGrid out(in.width, in.height);
  if (in.empty()) return out;
  switch (part) {
    case GradientPart::X:
      forEachCell(in, out, [](const Rows& r, int l, int c, int rr) { return gxAt(r, l, c, rr); });
      break;
    case GradientPart::Y:
      forEachCell(in, out, [](const Rows& r, int l, int c, int rr) { return gyAt(r, l, c, rr); });
      break;
    case GradientPart::Magnitude:
      forEachCell(in, out, [](const Rows& r, int l, int c, int rr) {
        const float gx = gxAt(r, l, c, rr), gy = gyAt(r, l, c, rr);
        return std::sqrt(gx * gx + gy * gy);
      });
      break;
    case GradientPart::Direction:
      forEachCell(in, out, [](const Rows& r, int l, int c, int rr) {
        return std::atan2(gyAt(r, l, c, rr), gxAt(r, l, c, rr));
      });
      break;
  }
  return out;
}

}  // namespace vislab::filters
