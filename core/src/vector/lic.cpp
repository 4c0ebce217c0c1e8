#include "vislab/vector/lic.h"
#include "vislab/util/pixel_hash.h"

#include "vislab/util/cpu.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <vector>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#if defined(__x86_64__)
#include <immintrin.h>
#define VISLAB_LIC_AVX2 1
#else
#define VISLAB_LIC_AVX2 0
#endif

namespace vislab::vector {

field::ScalarGrid whiteNoise(int w, int h, uint32_t seed) {
  field::ScalarGrid n(w, h);
  for (int y = 0; y < h; ++y)  // the ray caster's per-pixel hash, as noise
    for (int x = 0; x < w; ++x) n.at(x, y) = util::pixelHash(x, y, static_cast<int>(seed));
  return n;
}

namespace {
// The field normalised per cell (zero where it stands still), packed as two int16 per cell (x in the low half,
// scaled by 32767): 4 bytes a cell instead of 8, so more of it stays in the cache that the lines' samples
// wait on; the directions are within 3e-5 of the float ones. Bilinear samples of it are the directions the
// lines follow (not normalised again: a step a little under o.step between cells does not show in LIC).
constexpr float kUnitScale = 1.0f / 32767.0f;

inline glm::vec2 unpack(uint32_t c) {
  return glm::vec2(static_cast<float>(static_cast<int16_t>(c & 0xffffu)),
                   static_cast<float>(static_cast<int16_t>(c >> 16)));
}

// Positions handed to it lie within one cell of [0, w) x [0, h) (the lines keep theirs wrapped), so the floor
// is a shifted truncation and the wrap a comparison: this runs twice per step of every line.
struct Directions {
  const uint32_t* unit;
  int width, height;
  bool periodic;
  glm::vec2 operator()(glm::vec2 p) const {
    const int w = width, h = height;
    if (!periodic) p = glm::clamp(p, glm::vec2(0.0f), glm::vec2(w - 1, h - 1));
    int x0 = static_cast<int>(p.x + 1.0f) - 1, y0 = static_cast<int>(p.y + 1.0f) - 1;
    const float ax = p.x - static_cast<float>(x0), ay = p.y - static_cast<float>(y0);
    x0 = x0 < 0 ? x0 + w : (x0 >= w ? x0 - w : x0);
    y0 = y0 < 0 ? y0 + h : (y0 >= h ? y0 - h : y0);
    const int x1 = x0 + 1 < w ? x0 + 1 : (periodic ? 0 : w - 1), y1 = y0 + 1 < h ? y0 + 1 : (periodic ? 0 : h - 1);
    const uint32_t* r0 = unit + static_cast<size_t>(y0) * w;
    const uint32_t* r1 = unit + static_cast<size_t>(y1) * w;
    return kUnitScale *
           glm::mix(glm::mix(unpack(r0[x0]), unpack(r0[x1]), ax), glm::mix(unpack(r1[x0]), unpack(r1[x1]), ax), ay);
  }
};

uint32_t packUnit(glm::vec2 v) {
  const float len = glm::length(v);  // a non-finite vector stands still (so positions stay finite)
  const glm::vec2 d = std::isfinite(len) && len > 1e-12f ? v / len : glm::vec2(0.0f);
  const auto q = [](float c) { return static_cast<uint32_t>(static_cast<uint16_t>(std::lround(c * 32767.0f))); };
  return q(d.x) | (q(d.y) << 16);
}

void normalise(const VectorGrid& v, std::vector<uint32_t>& u) {
  u.resize(v.data.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, v.data.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) u[i] = packUnit(v.data[i]);
  });
}

// The nearest cell of q, a position in [0, w) x [0, h) (or [0, w - 1] x [0, h - 1] when clamped).
uint32_t cellOf(int w, int h, glm::vec2 q) {
  int x = static_cast<int>(q.x + 0.5f), y = static_cast<int>(q.y + 0.5f);
  if (x >= w) x -= w;
  if (y >= h) y -= h;
  return static_cast<uint32_t>(y) * static_cast<uint32_t>(w) + static_cast<uint32_t>(x);
}

// One lane's line: the pixel it starts from and the cells it passes, in order.
struct Line {
  int x = 0, y = 0;
  int seedIndex = 0;  // where the pixel itself is in cells
  std::vector<uint32_t> back, cells;
};

// One RK2 (midpoint) step of `h` cells along the directions from q; false where the line stops (the field
// stands still, or a clamped line leaves the domain). Periodic positions are wrapped after the step.
inline bool stepLine(const Directions& dir, float h, glm::vec2& q) {
  const glm::vec2 d2 = dir(q + 0.5f * h * dir(q));
  if (d2 == glm::vec2(0.0f)) return false;
  q += h * d2;
  const glm::vec2 size(dir.width, dir.height);
  if (dir.periodic) {
    for (int c = 0; c < 2; ++c) q[c] = q[c] < 0.0f ? q[c] + size[c] : (q[c] >= size[c] ? q[c] - size[c] : q[c]);
    return true;
  }
  return q.x >= 0.0f && q.y >= 0.0f && q.x <= size.x - 1.0f && q.y <= size.y - 1.0f;
}

// The positions and signed step sizes of kLanes lines traced side by side; after a step, ok[j]: lane j's step
// was taken, and then cell[j] is the cell it reached and need[j] whether that cell still needs hits. A
// lane with no line has h = 0 at (0, 0), so every lane's samples stay inside the field.
constexpr int kLanes = 8;
struct Lanes {
  alignas(32) float x[kLanes], y[kLanes], h[kLanes];
  alignas(32) int ok[kLanes], cell[kLanes], need[kLanes];
};

void stepLanesScalar(const Directions& dir, const uint16_t* hits, int enough, Lanes& s) {
  for (int j = 0; j < kLanes; ++j) {
    glm::vec2 q(s.x[j], s.y[j]);
    s.ok[j] = stepLine(dir, s.h[j], q);
    s.x[j] = q.x;
    s.y[j] = q.y;
    if (!s.ok[j]) continue;
    s.cell[j] = static_cast<int>(cellOf(dir.width, dir.height, q));
    s.need[j] = hits[s.cell[j]] < enough;
  }
}

#if VISLAB_LIC_AVX2
// Directions::operator() for eight positions: the same operations in the same order, gathers for the corners.
struct Dir8 {
  const int* unit;  // the packed directions
  __m256i w, h;
  __m256 wm1, hm1;
  bool periodic;
};

__attribute__((target("avx2"))) inline __m256 lerp8(__m256 a, __m256 b, __m256 t) {  // glm::mix: a (1 - t) + b t
  return _mm256_add_ps(_mm256_mul_ps(a, _mm256_sub_ps(_mm256_set1_ps(1.0f), t)), _mm256_mul_ps(b, t));
}

// The lower corner index (wrapped into [0, n)) and the weight of a position within one cell of [0, n).
__attribute__((target("avx2"))) inline __m256i corner8(__m256 p, __m256i n, __m256& frac) {
  const __m256i one = _mm256_set1_epi32(1);
  __m256i i0 = _mm256_sub_epi32(_mm256_cvttps_epi32(_mm256_add_ps(p, _mm256_set1_ps(1.0f))), one);
  frac = _mm256_sub_ps(p, _mm256_cvtepi32_ps(i0));
  i0 = _mm256_add_epi32(i0, _mm256_and_si256(_mm256_cmpgt_epi32(_mm256_setzero_si256(), i0), n));
  return _mm256_sub_epi32(i0, _mm256_andnot_si256(_mm256_cmpgt_epi32(n, i0), n));
}

// The next index after i0 (n - 1 + 1 wraps to 0, or stays at n - 1 when clamped).
__attribute__((target("avx2"))) inline __m256i next8(__m256i i0, __m256i n, bool periodic) {
  const __m256i i1 = _mm256_add_epi32(i0, _mm256_set1_epi32(1));
  const __m256i past = _mm256_cmpeq_epi32(i1, n);
  const __m256i border = periodic ? _mm256_setzero_si256() : _mm256_sub_epi32(n, _mm256_set1_epi32(1));
  return _mm256_blendv_epi8(i1, border, past);
}

__attribute__((target("avx2"))) inline void dir8(const Dir8& d, __m256 px, __m256 py, __m256& ox, __m256& oy) {
  if (!d.periodic) {
    px = _mm256_min_ps(_mm256_max_ps(px, _mm256_setzero_ps()), d.wm1);
    py = _mm256_min_ps(_mm256_max_ps(py, _mm256_setzero_ps()), d.hm1);
  }
  __m256 ax, ay;
  const __m256i x0 = corner8(px, d.w, ax), y0 = corner8(py, d.h, ay);
  const __m256i x1 = next8(x0, d.w, d.periodic), y1 = next8(y0, d.h, d.periodic);
  const __m256i r0 = _mm256_mullo_epi32(y0, d.w), r1 = _mm256_mullo_epi32(y1, d.w);
  const __m256i idx[4] = {_mm256_add_epi32(r0, x0), _mm256_add_epi32(r0, x1), _mm256_add_epi32(r1, x0),
                          _mm256_add_epi32(r1, x1)};
  __m256 c[2][4];
  for (int k = 0; k < 4; ++k) {
    const __m256i packed = _mm256_i32gather_epi32(d.unit, idx[k], 4);
    c[0][k] = _mm256_cvtepi32_ps(_mm256_srai_epi32(_mm256_slli_epi32(packed, 16), 16));
    c[1][k] = _mm256_cvtepi32_ps(_mm256_srai_epi32(packed, 16));
  }
  const __m256 scale = _mm256_set1_ps(kUnitScale);
  ox = _mm256_mul_ps(scale, lerp8(lerp8(c[0][0], c[0][1], ax), lerp8(c[0][2], c[0][3], ax), ay));
  oy = _mm256_mul_ps(scale, lerp8(lerp8(c[1][0], c[1][1], ax), lerp8(c[1][2], c[1][3], ax), ay));
}

// cellOf's index along one axis: the nearest of a position in [0, n) (or [0, n - 1]), n wrapping to 0.
__attribute__((target("avx2"))) inline __m256i cellIndex8(__m256 q, __m256i n) {
  const __m256i i = _mm256_cvttps_epi32(_mm256_add_ps(q, _mm256_set1_ps(0.5f)));
  return _mm256_sub_epi32(i, _mm256_andnot_si256(_mm256_cmpgt_epi32(n, i), n));
}

// A position within one period of [0, size) wrapped into it.
__attribute__((target("avx2"))) inline __m256 wrap8(__m256 q, __m256 size) {
  q = _mm256_add_ps(q, _mm256_and_ps(_mm256_cmp_ps(q, _mm256_setzero_ps(), _CMP_LT_OQ), size));
  return _mm256_sub_ps(q, _mm256_and_ps(_mm256_cmp_ps(q, size, _CMP_GE_OQ), size));
}

// stepLanesScalar for the eight lanes at once.
__attribute__((target("avx2"))) void stepLanesAvx2(const Directions& dir, const uint16_t* hits, int enough, Lanes& s) {
  const int w = dir.width, h = dir.height;
  const Dir8 d{reinterpret_cast<const int*>(dir.unit),
               _mm256_set1_epi32(w),
               _mm256_set1_epi32(h),
               _mm256_set1_ps(static_cast<float>(w - 1)),
               _mm256_set1_ps(static_cast<float>(h - 1)),
               dir.periodic};
  const __m256 zero = _mm256_setzero_ps(), hv = _mm256_load_ps(s.h), half = _mm256_mul_ps(_mm256_set1_ps(0.5f), hv);
  __m256 qx = _mm256_load_ps(s.x), qy = _mm256_load_ps(s.y), d1x, d1y, d2x, d2y;
  dir8(d, qx, qy, d1x, d1y);
  dir8(d, _mm256_add_ps(qx, _mm256_mul_ps(half, d1x)), _mm256_add_ps(qy, _mm256_mul_ps(half, d1y)), d2x, d2y);
  const __m256 still = _mm256_and_ps(_mm256_cmp_ps(d2x, zero, _CMP_EQ_OQ), _mm256_cmp_ps(d2y, zero, _CMP_EQ_OQ));
  qx = _mm256_add_ps(qx, _mm256_mul_ps(hv, d2x));
  qy = _mm256_add_ps(qy, _mm256_mul_ps(hv, d2y));
  const __m256 sx = _mm256_set1_ps(static_cast<float>(w)), sy = _mm256_set1_ps(static_cast<float>(h));
  __m256 ok = _mm256_xor_ps(still, _mm256_castsi256_ps(_mm256_set1_epi32(-1)));
  if (dir.periodic) {
    qx = wrap8(qx, sx);
    qy = wrap8(qy, sy);
  } else {
    const __m256 inside =
        _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(qx, zero, _CMP_GE_OQ), _mm256_cmp_ps(qy, zero, _CMP_GE_OQ)),
                      _mm256_and_ps(_mm256_cmp_ps(qx, d.wm1, _CMP_LE_OQ), _mm256_cmp_ps(qy, d.hm1, _CMP_LE_OQ)));
    ok = _mm256_and_ps(ok, inside);
  }
  _mm256_store_ps(s.x, qx);
  _mm256_store_ps(s.y, qy);
  const __m256i okMask = _mm256_castps_si256(ok);
  _mm256_store_si256(reinterpret_cast<__m256i*>(s.ok), okMask);
  // cellOf and the hit count there (two bytes read as four at byte 2 cell: the hits have one entry of padding).
  const __m256i cell = _mm256_add_epi32(_mm256_mullo_epi32(cellIndex8(qy, d.h), d.w), cellIndex8(qx, d.w));
  _mm256_store_si256(reinterpret_cast<__m256i*>(s.cell), cell);
  const __m256i got =
      _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), reinterpret_cast<const int*>(hits), cell, okMask, 2);
  const __m256i count = _mm256_and_si256(got, _mm256_set1_epi32(0xffff));
  _mm256_store_si256(reinterpret_cast<__m256i*>(s.need),
                     _mm256_and_si256(_mm256_cmpgt_epi32(_mm256_set1_epi32(enough), count), _mm256_set1_epi32(1)));
}
#endif

// The kernel of 2k + 1 samples slid along one line with running sums; each sample's convolution is added to the
// cell it lies in. Only the pixel's own sample takes a kernel truncated at the line's ends. The ripple's weight
// 1 + cos(w (j - i) + phase) at sample j of a kernel centred on i is 1 + Re(e^{i (phase - w i)} e^{i w j}): the
// running sums of n_j e^{i w j} and of e^{i w j} give the weighted sum and the weights' sum at every i.
struct Kernel {
  int k = 0;
  double omega = 0.0, phase = 0.0;  // radians per sample and the phase; omega 0: the box
};

void deposit(const Line& l, const field::ScalarGrid& noise, const Kernel& kernel, std::vector<float>& values,
             Deposits& d) {
  const int m = static_cast<int>(l.cells.size()), k = kernel.k;
  values.resize(l.cells.size());
  for (int i = 0; i < m; ++i) values[i] = noise.data[l.cells[i]];
  const bool ripple = kernel.omega != 0.0;
  const std::complex<double> turn = std::polar(1.0, kernel.omega);  // e^{i w}: the exponentials by recurrence
  std::complex<double> eHi = std::polar(1.0, -kernel.omega), eLo(1.0, 0.0), eAt = std::polar(1.0, kernel.phase);
  std::complex<double> noiseSum, weightSum;  // sums of n_j e^{i w j} and e^{i w j} over the window
  double run = 0.0;
  const double inverse = 1.0 / (2 * k + 1);
  int lo = 0, hi = -1;
  for (int i = 0; i < m; ++i, eAt *= std::conj(turn)) {  // eAt = e^{i (phase - w i)}
    while (hi < std::min(m - 1, i + k)) {
      run += values[++hi];
      if (ripple) {
        eHi *= turn;
        noiseSum += static_cast<double>(values[hi]) * eHi;
        weightSum += eHi;
      }
    }
    while (lo < i - k) {
      run -= values[lo];
      if (ripple) {
        noiseSum -= static_cast<double>(values[lo]) * eLo;
        weightSum -= eLo;
        eLo *= turn;
      }
      ++lo;
    }
    const bool whole = i - k >= 0 && i + k < m;
    if (!whole && i != l.seedIndex) continue;
    const uint32_t c = l.cells[i];
    if (d.hits[c] == std::numeric_limits<uint16_t>::max()) continue;  // enough: the mean of these stands
    double value = whole ? run * inverse : run / (hi - lo + 1);
    if (ripple) {
      const double weights = (hi - lo + 1) + (eAt * weightSum).real();
      if (weights > 1e-9) value = (run + (eAt * noiseSum).real()) / weights;
    }
    d.sum[c] += static_cast<float>(value);
    ++d.hits[c];
  }
}

// One band's lines in kLanes lanes; each lane takes its pixels from its own stretch of the band (so one
// lane's line seldom covers another's pixel), traces the line backward, then forward, deposits it and takes
// the next pixel that one line's worth of hits has not reached yet. A line runs at most `reach` steps each way, and
// ends early once it has run k steps past the last cell that still needs hits: beyond, its samples would only serve
// cells that already have enough (in a converging flow most lines soon run along others).
class BandTracer {
 public:
  BandTracer(const Directions& dir, const field::ScalarGrid& noise, float step, Kernel kernel, int y0, int y1,
             Deposits& d)
      : dir_(dir),
        noise_(noise),
        step_(step),
        kernel_(kernel),
        k_(kernel.k),
        reach_(3 * kernel.k + 8),
        enough_(std::max(1, static_cast<int>(std::lround(1.0f / step)))),
        d_(d) {
    const size_t first = static_cast<size_t>(y0) * noise.width, count = static_cast<size_t>(y1 - y0) * noise.width;
    for (int j = 0; j < kLanes; ++j) {
      cursor_[j] = first + count * j / kLanes;
      end_[j] = first + count * (j + 1) / kLanes;
    }
  }

  void run(bool simd) {
    int busy = 0;
    for (int j = 0; j < kLanes; ++j) busy += start(j);
    while (busy > 0) {
#if VISLAB_LIC_AVX2
      simd ? stepLanesAvx2(dir_, d_.hits.data(), enough_, s_) : stepLanesScalar(dir_, d_.hits.data(), enough_, s_);
#else
      (void)simd;
      stepLanesScalar(dir_, d_.hits.data(), enough_, s_);
#endif
      for (int j = 0; j < kLanes; ++j)
        if (s_.h[j] != 0.0f && !advance(j)) busy -= start(j) ? 0 : 1;
    }
  }

 private:
  // Lane j's next pixel, or false (and the lane idle) when its stretch is done.
  bool start(int j) {
    while (cursor_[j] < end_[j] && d_.hits[cursor_[j]] >= enough_) ++cursor_[j];
    if (cursor_[j] == end_[j]) {
      s_.x[j] = s_.y[j] = s_.h[j] = 0.0f;
      return false;
    }
    Line& l = lines_[j];
    l.x = static_cast<int>(cursor_[j] % noise_.width);
    l.y = static_cast<int>(cursor_[j] / noise_.width);
    ++cursor_[j];
    l.back.clear();
    begin(j, -step_);
    return true;
  }

  void begin(int j, float h) {
    s_.x[j] = static_cast<float>(lines_[j].x);
    s_.y[j] = static_cast<float>(lines_[j].y);
    s_.h[j] = h;
    steps_[j] = lastNeed_[j] = 0;
  }

  // Takes lane j's step into its line; false when the line is done (deposited) and the lane needs a pixel.
  bool advance(int j) {
    Line& l = lines_[j];
    const bool backward = s_.h[j] < 0.0f;
    if (s_.ok[j] && steps_[j] - lastNeed_[j] <= k_) {
      if (s_.need[j]) lastNeed_[j] = steps_[j];
      (backward ? l.back : l.cells).push_back(static_cast<uint32_t>(s_.cell[j]));
      if (++steps_[j] < reach_) return true;
    }
    if (backward) {  // the backward part reversed, then the pixel; the forward part follows
      l.cells.assign(l.back.rbegin(), l.back.rend());
      l.seedIndex = static_cast<int>(l.cells.size());
      l.cells.push_back(static_cast<uint32_t>(l.y) * static_cast<uint32_t>(noise_.width) + static_cast<uint32_t>(l.x));
      begin(j, step_);
      return true;
    }
    deposit(l, noise_, kernel_, values_, d_);
    return false;
  }

  const Directions& dir_;
  const field::ScalarGrid& noise_;
  float step_;
  Kernel kernel_;
  int k_, reach_;
  int enough_;  // the hits one line leaves in a cell it crosses (about 1 / step): a pixel with these is done
  Deposits& d_;
  Lanes s_{};
  Line lines_[kLanes];
  size_t cursor_[kLanes], end_[kLanes];
  int steps_[kLanes], lastNeed_[kLanes];
  std::vector<float> values_;
};
}  // namespace

// Fast LIC (Stalling and Hege 1995): one long line serves every pixel it passes; pixels that lines have
// already crossed start no line of their own, and every pixel's own line makes it hit at least once.
void lineIntegralConvolution(const VectorGrid& v, const LicOptions& o, LicWorkspace& ws, field::ScalarGrid& out) {
  if (ws.noise.width != v.width || ws.noise.height != v.height || ws.noiseSeed != o.seed) {
    ws.noise = whiteNoise(v.width, v.height, o.seed);
    ws.noiseSeed = o.seed;
  }
  const size_t n = ws.noise.data.size();
  LicOptions walk = o;
  walk.step = std::clamp(o.step, 0.05f, 1.0f);  // a step of at most one cell keeps positions within a wrap
  Kernel kernel;
  kernel.k = static_cast<int>(std::ceil(std::clamp(o.length, 0.0f, 256.0f) / walk.step));
  if (o.ripple > 0.0f) {  // radians per sample of walk.step cells
    kernel.omega = 2.0 * std::numbers::pi * walk.step / std::clamp(o.ripple, 2.0f * walk.step, 256.0f);
    kernel.phase = o.phase;
  }
  normalise(v, ws.unit);
  const Directions dir{ws.unit.data(), v.width, v.height, o.periodic};
  const bool simd = o.vectorised && util::hasAvx2();
  const int bands = std::max(1, std::min(v.height, kLicBands));
  ws.bands.resize(static_cast<size_t>(bands));
  tbb::parallel_for(0, bands, [&](int b) {
    Deposits& d = ws.bands[static_cast<size_t>(b)];
    d.sum.assign(n, 0.0f);
    d.hits.assign(n + 1, 0);  // one of padding: the lanes read the counts two bytes at a time as four
    BandTracer(dir, ws.noise, walk.step, kernel, b * v.height / bands, (b + 1) * v.height / bands, d).run(simd);
  });
  out.width = v.width;
  out.height = v.height;
  out.data.resize(n);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) {
      float sum = 0.0f;
      int hits = 0;
      for (const auto& band : ws.bands) {
        sum += band.sum[i];
        hits += band.hits[i];
      }
      out.data[i] = hits > 0 ? sum / static_cast<float>(hits) : ws.noise.data[i];
    }
  });
}

field::ScalarGrid lineIntegralConvolution(const VectorGrid& v, const LicOptions& o) {
  LicWorkspace ws;
  field::ScalarGrid out;
  lineIntegralConvolution(v, o, ws, out);
  return out;
}

}  // namespace vislab::vector
