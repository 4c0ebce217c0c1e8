#include "vislab/filters/gaussian.h"

#include <vector>

namespace vislab::filters {

field::ScalarGrid gaussianBlur3x3(const field::ScalarGrid& in) {
  // The kernel is separable: [1 2 1]^T [1 2 1] / 16. Per row, first the vertical pass into a padded
  // buffer v (v[0] and v[w+1] hold the wrapped neighbours), then the horizontal pass; both loops are
  // branch-free and vectorise.
  const int w = in.width, h = in.height;
  field::ScalarGrid out(w, h);
  if (in.empty()) return out;
  std::vector<float> v(static_cast<size_t>(w) + 2);
  for (int y = 0; y < h; ++y) {
    const float* up = &in.data[static_cast<size_t>(field::wrapIndex(y + 1, h)) * w];
    const float* mid = &in.data[static_cast<size_t>(y) * w];
    const float* dn = &in.data[static_cast<size_t>(field::wrapIndex(y - 1, h)) * w];
    float* vc = v.data() + 1;
    for (int x = 0; x < w; ++x) vc[x] = up[x] + 2.0f * mid[x] + dn[x];
    v[0] = vc[w - 1];
    v[w + 1] = vc[0];
    float* o = &out.data[static_cast<size_t>(y) * w];
    for (int x = 0; x < w; ++x) o[x] = (vc[x - 1] + 2.0f * vc[x] + vc[x + 1]) * (1.0f / 16.0f);
  }
  return out;
}

}  // namespace vislab::filters
