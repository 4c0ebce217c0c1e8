#include "vislab/volume/dilated_max.h"

#include <algorithm>
#include <limits>
#include <vector>

#include <tbb/enumerable_thread_specific.h>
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
    pad.resize(static_cast<size_t>(m) * wd);  // the r padding rows at both ends -inf, the lines between them
    g.resize(pad.size());
    h.resize(pad.size());
    std::fill_n(pad.data(), r * wd, kLow);
    std::fill_n(pad.data() + (r + n) * wd, r * wd, kLow);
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

// The window maxima along one contiguous line (the x pass), by doubling: A_1 = the line padded with -inf by r,
// A_2p[i] = max(A_p[i], A_p[i + p]) holds the maximum of [i, i + 2p), and with p the largest power of two <= w
// the window [i, i + w) is max(A_p[i], A_p[i + w - p]) (two overlapping runs). Each pass is a plain loop over
// the line that the compiler vectorises.
struct LineMax {
  int r;
  std::vector<float> a, b;

  void run(float* line, int n) {
    const int w = 2 * r + 1, m = n + 2 * r;
    a.assign(static_cast<size_t>(m), kLow);
    b.resize(a.size());
    std::copy_n(line, n, a.data() + r);
    int p = 1, valid = m;  // A_p is defined on [0, valid)
    for (; 2 * p <= w; p *= 2) {
      valid -= p;
      const float *src = a.data(), *ahead = a.data() + p;
      float* dst = b.data();
      for (int i = 0; i < valid; ++i) dst[i] = std::max(src[i], ahead[i]);
      a.swap(b);
    }
    const float *lo = a.data(), *hi = a.data() + (w - p);
    for (int i = 0; i < n; ++i) line[i] = std::max(lo[i], hi[i]);
  }
};
}  // namespace

Volume dilatedMax(const Volume& v, int radius) {
  Volume out = withFloatVoxels(v);
  if (radius < 1 || v.empty()) return out;
  const glm::ivec3 d = v.dims;
  const size_t sy = static_cast<size_t>(d.x), sz = static_cast<size_t>(d.x) * d.y;
  float* data = out.data.data();
  // Lines along x, then y and z (rows of d.x values); the lines of one pass are independent.
  tbb::parallel_for(0, d.z, [&](int z) {
    LineMax lm{radius, {}, {}};
    for (int y = 0; y < d.y; ++y) lm.run(data + z * sz + y * sy, d.x);
  });
  // One RowMax per thread, its buffers reused from line to line: a fresh one per line took fresh pages from the
  // kernel for its 3 (n + 2r) x width floats each time, and those page faults were 70% of a 512^3 CT's bound.
  tbb::enumerable_thread_specific<RowMax> rows(RowMax{radius, {}, {}, {}});
  tbb::parallel_for(0, d.z, [&](int z) { rows.local().run(data + z * sz, d.y, sy, d.x); });
  tbb::parallel_for(0, d.y, [&](int y) { rows.local().run(data + y * sy, d.z, sz, d.x); });
  updateRange(out);
  return out;
}

}  // namespace vislab::volume
