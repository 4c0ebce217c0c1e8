#include "vislab/volume/dilated_max.h"

#include <algorithm>
#include <limits>
#include <vector>

#include <tbb/parallel_for.h>

namespace vislab::volume {

namespace {
constexpr float kLow = -std::numeric_limits<float>::infinity();

// Running maximum over windows of w = 2r + 1 (van Herk 1992, Gil and Werman 1993), on `width` lines at once: n
// rows of `width` contiguous values, row i at base + i * stride. The lines are padded with -inf by r on both
// sides and cut into blocks of w; g holds maxima from each block's start, h to each block's end, and the window
// starting at padded row i is max(h[i], g[i + w - 1]). Rows of many lines keep the y and z passes contiguous
// in memory and let the compiler vectorise along x.
struct RowMax {
  int r;
  std::vector<float> pad, g, h;

  void run(float* base, int n, size_t stride, int width) {
    const int w = 2 * r + 1, m = n + 2 * r;
    const size_t wd = static_cast<size_t>(width);
    pad.assign(static_cast<size_t>(m) * wd, kLow);
    g.resize(pad.size());
    h.resize(pad.size());
    for (int i = 0; i < n; ++i) std::copy_n(base + i * stride, wd, pad.data() + (r + i) * wd);
    for (int i = 0, k = 0; i < m; ++i, k = k + 1 == w ? 0 : k + 1) {  // k = i mod w
      float* gi = g.data() + i * wd;
      const float* pi = pad.data() + i * wd;
      if (k == 0)
        std::copy_n(pi, wd, gi);
      else
        for (size_t x = 0; x < wd; ++x) gi[x] = std::max(gi[x - wd], pi[x]);
    }
    for (int i = m - 1; i >= 0; --i) {
      float* hi = h.data() + i * wd;
      const float* pi = pad.data() + i * wd;
      if (i == m - 1 || (i + 1) % w == 0)
        std::copy_n(pi, wd, hi);
      else
        for (size_t x = 0; x < wd; ++x) hi[x] = std::max(hi[x + wd], pi[x]);
    }
    for (int i = 0; i < n; ++i) {
      const float *hi = h.data() + i * wd, *gi = g.data() + (i + w - 1) * wd;
      float* out = base + i * stride;
      for (size_t x = 0; x < wd; ++x) out[x] = std::max(hi[x], gi[x]);
    }
  }
};
}  // namespace

Volume dilatedMax(const Volume& v, int radius) {
  Volume out = v;
  if (radius < 1 || v.empty()) return out;
  const glm::ivec3 d = v.dims;
  const size_t sy = static_cast<size_t>(d.x), sz = static_cast<size_t>(d.x) * d.y;
  float* data = out.data.data();
  // Lines along x (each a row of one value, stride 1), then y and z (rows of d.x values); the lines of one pass
  // are independent.
  tbb::parallel_for(0, d.z, [&](int z) {
    RowMax rm{radius, {}, {}, {}};
    for (int y = 0; y < d.y; ++y) rm.run(data + z * sz + y * sy, d.x, 1, 1);
  });
  tbb::parallel_for(0, d.z, [&](int z) { RowMax{radius, {}, {}, {}}.run(data + z * sz, d.y, sy, d.x); });
  tbb::parallel_for(0, d.y, [&](int y) { RowMax{radius, {}, {}, {}}.run(data + y * sy, d.z, sz, d.x); });
  updateRange(out);
  return out;
}

}  // namespace vislab::volume
