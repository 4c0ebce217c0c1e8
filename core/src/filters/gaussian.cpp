#include "vislab/filters/gaussian.h"

namespace vislab::filters {

namespace {
// Blurs rows y0..y1 of the interior columns 1..w-2 without wrap arithmetic (the hot loop), the border
// columns with it; the 3x3 kernel is separable: [1 2 1]^T [1 2 1] / 16.
void blurRow(const field::ScalarGrid& in, field::ScalarGrid& out, int y) {
  const int w = in.width, h = in.height;
  const float* up = &in.data[static_cast<size_t>(field::wrapIndex(y + 1, h)) * w];
  const float* mid = &in.data[static_cast<size_t>(y) * w];
  const float* dn = &in.data[static_cast<size_t>(field::wrapIndex(y - 1, h)) * w];
  float* o = &out.data[static_cast<size_t>(y) * w];
  auto col = [&](int x) { return up[x] + 2.0f * mid[x] + dn[x]; };
  if (w == 1) {
    o[0] = col(0) * 4.0f / 16.0f;
    return;
  }
  for (int x = 1; x + 1 < w; ++x) o[x] = (col(x - 1) + 2.0f * col(x) + col(x + 1)) * (1.0f / 16.0f);
  o[0] = (col(w - 1) + 2.0f * col(0) + col(1)) * (1.0f / 16.0f);
  o[w - 1] = (col(w - 2) + 2.0f * col(w - 1) + col(0)) * (1.0f / 16.0f);
}
}  // namespace

field::ScalarGrid gaussianBlur3x3(const field::ScalarGrid& in) {
  field::ScalarGrid out(in.width, in.height);
  for (int y = 0; y < in.height; ++y) blurRow(in, out, y);
  return out;
}

}  // namespace vislab::filters
