#include "vislab/volume/dilated_max.h"

#include <algorithm>
#include <limits>
#include <vector>

#include <tbb/parallel_for.h>

namespace vislab::volume {

namespace {
// Running maximum over windows of w = 2r + 1 along one line (van Herk 1992, Gil and Werman 1993): the line is
// padded with -inf by r on both sides and cut into blocks of w; g holds maxima from each block's start, h to
// each block's end, and the window starting at padded index i is max(h[i], g[i + w - 1]).
struct LineMax {
  int r;
  std::vector<float> pad, g, h;

  void run(float* line, int n, size_t stride) {
    const int w = 2 * r + 1, m = n + 2 * r;
    pad.assign(m, -std::numeric_limits<float>::infinity());
    for (int i = 0; i < n; ++i) pad[r + i] = line[static_cast<size_t>(i) * stride];
    g.resize(m);
    h.resize(m);
    for (int i = 0; i < m; ++i) g[i] = (i % w == 0) ? pad[i] : std::max(g[i - 1], pad[i]);
    for (int i = m - 1; i >= 0; --i) h[i] = (i == m - 1 || (i + 1) % w == 0) ? pad[i] : std::max(h[i + 1], pad[i]);
    for (int i = 0; i < n; ++i) line[static_cast<size_t>(i) * stride] = std::max(h[i], g[i + w - 1]);
  }
};
}  // namespace

Volume dilatedMax(const Volume& v, int radius) {
  Volume out = v;
  if (radius < 1 || v.empty()) return out;
  const glm::ivec3 d = v.dims;
  const size_t sx = 1, sy = static_cast<size_t>(d.x), sz = static_cast<size_t>(d.x) * d.y;
  // Lines along x, then y, then z; the lines of one pass are independent.
  auto pass = [&](int lines, int outer, int n, size_t stride, auto start) {
    tbb::parallel_for(0, lines, [&](int k) {
      LineMax lm{radius, {}, {}, {}};
      for (int q = 0; q < outer; ++q) lm.run(out.data.data() + start(k, q), n, stride);
    });
  };
  pass(d.z, d.y, d.x, sx, [&](int z, int y) { return z * sz + static_cast<size_t>(y) * sy; });
  pass(d.z, d.x, d.y, sy, [&](int z, int x) { return z * sz + static_cast<size_t>(x); });
  pass(d.y, d.x, d.z, sz, [&](int y, int x) { return static_cast<size_t>(y) * sy + static_cast<size_t>(x); });
  updateRange(out);
  return out;
}

}  // namespace vislab::volume
