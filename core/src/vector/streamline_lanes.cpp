#include "streamline_lanes.h"

#include <algorithm>
#include <cmath>

#include "vislab/util/cpu.h"

#if defined(__x86_64__)
#include <immintrin.h>
#define VISLAB_STREAM_AVX2 1
#else
#define VISLAB_STREAM_AVX2 0
#endif

namespace vislab::vector::detail {

bool floatLanesAvailable() {
  return VISLAB_STREAM_AVX2 && util::hasAvx2();
}

#if VISLAB_STREAM_AVX2
namespace {
#define AVX2 __attribute__((target("avx2")))

// The field as eight positions see it: interleaved (vx, vy) floats, the sizes, the wrap or the clamp.
struct Field8 {
  const float* data;
  const float* corners;  // cellCorners' eight floats a cell, or null: gathered from data
  __m256i w;
  __m256 wf, hf, invW, invH, wm1, hm1;
  bool periodic;
};

// i mod n for whole numbers i held as floats (exact below 2^24): i - n floor(i / n), then into [0, n).
AVX2 inline __m256 wrap8(__m256 i, __m256 n, __m256 inverse) {
  __m256 r = _mm256_sub_ps(i, _mm256_mul_ps(n, _mm256_floor_ps(_mm256_mul_ps(i, inverse))));
  r = _mm256_sub_ps(r, _mm256_and_ps(_mm256_cmp_ps(r, n, _CMP_GE_OQ), n));
  return _mm256_add_ps(r, _mm256_and_ps(_mm256_cmp_ps(r, _mm256_setzero_ps(), _CMP_LT_OQ), n));
}

AVX2 inline __m256 lerp8(__m256 a, __m256 b, __m256 t) {  // a + t (b - a)
  return _mm256_add_ps(a, _mm256_mul_ps(t, _mm256_sub_ps(b, a)));
}

// (a + 2 b + 2 c + d) / 6: RK4's weights.
AVX2 inline __m256 rk4Sum(__m256 a, __m256 b, __m256 c, __m256 d) {
  const __m256 two = _mm256_set1_ps(2.0f);
  return _mm256_mul_ps(_mm256_set1_ps(1.0f / 6.0f),
                       _mm256_add_ps(_mm256_add_ps(a, _mm256_mul_ps(two, b)), _mm256_add_ps(_mm256_mul_ps(two, c), d)));
}

// Lanes in the order 0 1 4 5 2 3 6 7 (what shuffling two vectors of pairs leaves) put back in order.
AVX2 inline __m256 inOrder(__m256 v) {
  return _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(v), 0xD8));
}

// Rows r[0..7] of eight floats turned into columns: out[k] holds element k of every row (the usual 8 x 8
// transpose: pairs, then quads, then the 128-bit halves).
AVX2 inline void transpose8(const __m256 r[8], __m256 out[8]) {
  __m256 t[8], q[8];
  for (int i = 0; i < 4; ++i) {
    t[2 * i] = _mm256_unpacklo_ps(r[2 * i], r[2 * i + 1]);
    t[2 * i + 1] = _mm256_unpackhi_ps(r[2 * i], r[2 * i + 1]);
  }
  for (int i = 0; i < 2; ++i) {
    q[4 * i] = _mm256_shuffle_ps(t[4 * i], t[4 * i + 2], 0x44);
    q[4 * i + 1] = _mm256_shuffle_ps(t[4 * i], t[4 * i + 2], 0xEE);
    q[4 * i + 2] = _mm256_shuffle_ps(t[4 * i + 1], t[4 * i + 3], 0x44);
    q[4 * i + 3] = _mm256_shuffle_ps(t[4 * i + 1], t[4 * i + 3], 0xEE);
  }
  for (int k = 0; k < 4; ++k) {
    out[k] = _mm256_permute2f128_ps(q[k], q[k + 4], 0x20);
    out[k + 4] = _mm256_permute2f128_ps(q[k], q[k + 4], 0x31);
  }
}

// Bilinear samples from the corner table: one 32-byte row a lane (its cell's four corners), turned into columns.
AVX2 inline void sampleCorners8(const float* corners, __m256i cell, __m256 ax, __m256 ay, __m256 valid, __m256& ux,
                                __m256& uy) {
  alignas(32) int at[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(at), cell);
  __m256 r[8], c[8];
  for (int j = 0; j < 8; ++j) r[j] = _mm256_loadu_ps(corners + 8 * static_cast<size_t>(at[j]));
  transpose8(r, c);  // c: x00, y00, x10, y10, x01, y01, x11, y11
  ux = _mm256_and_ps(lerp8(lerp8(c[0], c[2], ax), lerp8(c[4], c[6], ax), ay), valid);
  uy = _mm256_and_ps(lerp8(lerp8(c[1], c[3], ax), lerp8(c[5], c[7], ax), ay), valid);
}

// sampleBilinear at eight positions; lanes off `valid` (NaN, far away) read nothing and give 0.
AVX2 inline void sample8(const Field8& f, __m256 px, __m256 py, __m256 valid, __m256& ux, __m256& uy) {
  if (!f.periodic) {
    px = _mm256_min_ps(_mm256_max_ps(px, _mm256_setzero_ps()), f.wm1);
    py = _mm256_min_ps(_mm256_max_ps(py, _mm256_setzero_ps()), f.hm1);
  }
  const __m256 fx = _mm256_floor_ps(px), fy = _mm256_floor_ps(py);
  const __m256 ax = _mm256_sub_ps(px, fx), ay = _mm256_sub_ps(py, fy);
  const __m256 one = _mm256_set1_ps(1.0f);
  __m256 xa = fx, ya = fy, xb, yb;
  if (f.periodic) {
    xa = wrap8(fx, f.wf, f.invW), ya = wrap8(fy, f.hf, f.invH);
    xb = _mm256_add_ps(xa, one), yb = _mm256_add_ps(ya, one);
    xb = _mm256_andnot_ps(_mm256_cmp_ps(xb, f.wf, _CMP_GE_OQ), xb);  // n wraps to 0
    yb = _mm256_andnot_ps(_mm256_cmp_ps(yb, f.hf, _CMP_GE_OQ), yb);
  } else {
    xb = _mm256_min_ps(_mm256_add_ps(xa, one), f.wm1), yb = _mm256_min_ps(_mm256_add_ps(ya, one), f.hm1);
  }
  xa = _mm256_and_ps(xa, valid), xb = _mm256_and_ps(xb, valid), ya = _mm256_and_ps(ya, valid);
  yb = _mm256_and_ps(yb, valid);
  const __m256i r0 = _mm256_mullo_epi32(_mm256_cvttps_epi32(ya), f.w),
                r1 = _mm256_mullo_epi32(_mm256_cvttps_epi32(yb), f.w);
  const __m256i ia = _mm256_cvttps_epi32(xa), ib = _mm256_cvttps_epi32(xb);
  if (f.corners) {
    sampleCorners8(f.corners, _mm256_add_epi32(r0, ia), ax, ay, valid, ux, uy);
    return;
  }
  const __m256i idx[4] = {_mm256_add_epi32(r0, ia), _mm256_add_epi32(r0, ib), _mm256_add_epi32(r1, ia),
                          _mm256_add_epi32(r1, ib)};
  // Each corner's (vx, vy) pairs as 64-bit gathers (four lanes each: half the elements of gathering vx and vy
  // apart), interpolated as pairs with the weights doubled up, then split into vx and vy.
  const __m256i lowPairs = _mm256_setr_epi32(0, 0, 1, 1, 2, 2, 3, 3),
                highPairs = _mm256_setr_epi32(4, 4, 5, 5, 6, 6, 7, 7);
  const auto* cells = reinterpret_cast<const double*>(f.data);
  const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  __m256 half[2];
  for (int part = 0; part < 2; ++part) {
    const __m256i pick = part == 0 ? lowPairs : highPairs;
    const __m256 wx = _mm256_permutevar8x32_ps(ax, pick), wy = _mm256_permutevar8x32_ps(ay, pick);
    __m256 c[4];
    for (int k = 0; k < 4; ++k) {
      const __m128i at = part == 0 ? _mm256_castsi256_si128(idx[k]) : _mm256_extracti128_si256(idx[k], 1);
      // The masked form with a zero source: the plain one's undefined source draws a false GCC 12 warning.
      c[k] = _mm256_castpd_ps(_mm256_mask_i32gather_pd(_mm256_setzero_pd(), cells, at, all, 8));
    }
    half[part] = lerp8(lerp8(c[0], c[1], wx), lerp8(c[2], c[3], wx), wy);  // (x, y) of lanes 4 part .. 4 part + 3
  }
  ux = _mm256_and_ps(inOrder(_mm256_shuffle_ps(half[0], half[1], 0x88)), valid);
  uy = _mm256_and_ps(inOrder(_mm256_shuffle_ps(half[0], half[1], 0xDD)), valid);
}

// The traced lanes: positions, step signs (h, or -h backward), which lanes run, and after a step the positions
// reached and whether each step was taken (every stage's speed at least the terminal speed, inside the domain).
// Two groups of eight: a step is a chain of dependent samples, and two independent chains keep the core busy
// while each waits on its loads and square roots.
constexpr int kGroups = 2, kLanes = 8 * kGroups;
struct Lanes {
  alignas(32) float x[kLanes], y[kLanes], h[kLanes], run[kLanes];
  alignas(32) float nx[kLanes], ny[kLanes], ok[kLanes];
};

struct Rhs8 {
  const Field8& f;
  __m256 terminal;
  bool length;
  // The integrated field at (px, py) times the signed step; `ok` loses the lanes where the line stops.
  AVX2 inline void operator()(__m256 px, __m256 py, __m256 hs, __m256& ok, __m256& kx, __m256& ky) const {
    const __m256 far = _mm256_set1_ps(1e7f);
    const __m256 absMask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
    const __m256 valid = _mm256_and_ps(_mm256_cmp_ps(_mm256_and_ps(px, absMask), far, _CMP_LT_OQ),
                                       _mm256_cmp_ps(_mm256_and_ps(py, absMask), far, _CMP_LT_OQ));
    __m256 ux, uy;
    sample8(f, px, py, valid, ux, uy);
    const __m256 speed = _mm256_sqrt_ps(_mm256_add_ps(_mm256_mul_ps(ux, ux), _mm256_mul_ps(uy, uy)));
    const __m256 moving = _mm256_and_ps(_mm256_cmp_ps(speed, terminal, _CMP_GE_OQ),
                                        _mm256_cmp_ps(speed, _mm256_setzero_ps(), _CMP_NEQ_OQ));
    ok = _mm256_and_ps(ok, _mm256_and_ps(valid, moving));
    const __m256 scale = length ? _mm256_div_ps(hs, speed) : hs;
    kx = _mm256_and_ps(_mm256_mul_ps(ux, scale), ok);  // h k, zero where stopped
    ky = _mm256_and_ps(_mm256_mul_ps(uy, scale), ok);
  }
};

// One step of every lane (Euler, the midpoint rule, classical RK4 as fixedStep has them, with h folded in), each
// stage for both groups before the next.
AVX2 void stepLanes(const Field8& f, const StreamlineOptions& o, Lanes& s) {
  const Rhs8 rhs{f, _mm256_set1_ps(o.terminalSpeed), o.unit == StepUnit::Length};
  const __m256 half = _mm256_set1_ps(0.5f);
  __m256 x[kGroups], y[kGroups], hs[kGroups], ok[kGroups], nx[kGroups], ny[kGroups];
  __m256 k1x[kGroups], k1y[kGroups], k2x[kGroups], k2y[kGroups], k3x[kGroups], k3y[kGroups], k4x, k4y;
  for (int g = 0; g < kGroups; ++g) {
    x[g] = _mm256_load_ps(s.x + 8 * g), y[g] = _mm256_load_ps(s.y + 8 * g), hs[g] = _mm256_load_ps(s.h + 8 * g);
    ok[g] = _mm256_cmp_ps(_mm256_load_ps(s.run + 8 * g), _mm256_setzero_ps(), _CMP_NEQ_OQ);
  }
  for (int g = 0; g < kGroups; ++g) rhs(x[g], y[g], hs[g], ok[g], k1x[g], k1y[g]);
  if (o.integrator == Integrator::Euler) {
    for (int g = 0; g < kGroups; ++g) nx[g] = _mm256_add_ps(x[g], k1x[g]), ny[g] = _mm256_add_ps(y[g], k1y[g]);
  } else {
    for (int g = 0; g < kGroups; ++g)
      rhs(_mm256_add_ps(x[g], _mm256_mul_ps(half, k1x[g])), _mm256_add_ps(y[g], _mm256_mul_ps(half, k1y[g])), hs[g],
          ok[g], k2x[g], k2y[g]);
    if (o.integrator == Integrator::RK2) {
      for (int g = 0; g < kGroups; ++g) nx[g] = _mm256_add_ps(x[g], k2x[g]), ny[g] = _mm256_add_ps(y[g], k2y[g]);
    } else {
      for (int g = 0; g < kGroups; ++g)
        rhs(_mm256_add_ps(x[g], _mm256_mul_ps(half, k2x[g])), _mm256_add_ps(y[g], _mm256_mul_ps(half, k2y[g])), hs[g],
            ok[g], k3x[g], k3y[g]);
      for (int g = 0; g < kGroups; ++g) {
        rhs(_mm256_add_ps(x[g], k3x[g]), _mm256_add_ps(y[g], k3y[g]), hs[g], ok[g], k4x, k4y);
        nx[g] = _mm256_add_ps(x[g], rk4Sum(k1x[g], k2x[g], k3x[g], k4x));
        ny[g] = _mm256_add_ps(y[g], rk4Sum(k1y[g], k2y[g], k3y[g], k4y));
      }
    }
  }
  for (int g = 0; g < kGroups; ++g) {
    if (!f.periodic) {  // a clamped line stops where it leaves [0, w - 1] x [0, h - 1]
      const __m256 zero = _mm256_setzero_ps();
      const __m256 inside = _mm256_and_ps(
          _mm256_and_ps(_mm256_cmp_ps(nx[g], zero, _CMP_GE_OQ), _mm256_cmp_ps(ny[g], zero, _CMP_GE_OQ)),
          _mm256_and_ps(_mm256_cmp_ps(nx[g], f.wm1, _CMP_LE_OQ), _mm256_cmp_ps(ny[g], f.hm1, _CMP_LE_OQ)));
      ok[g] = _mm256_and_ps(ok[g], inside);
    }
    _mm256_store_ps(s.nx + 8 * g, nx[g]);
    _mm256_store_ps(s.ny + 8 * g, ny[g]);
    _mm256_store_ps(s.ok + 8 * g, ok[g]);
  }
}

// The lanes' bookkeeping: each takes the next line when its own is done.
class FloatLaneTracer {
 public:
  AVX2 FloatLaneTracer(const VectorGrid& v, const float* corners, const StreamlineOptions& o,
                       std::vector<Streamline>& out)
      : v_(v), o_(o), out_(out), h_(std::clamp(o.step, 1e-6f, 1e6f)) {
    f_.data = reinterpret_cast<const float*>(v.data.data());
    f_.corners = corners;
    f_.w = _mm256_set1_epi32(v.width);
    f_.wf = _mm256_set1_ps(static_cast<float>(v.width));
    f_.hf = _mm256_set1_ps(static_cast<float>(v.height));
    f_.invW = _mm256_set1_ps(1.0f / static_cast<float>(v.width));
    f_.invH = _mm256_set1_ps(1.0f / static_cast<float>(v.height));
    f_.wm1 = _mm256_set1_ps(static_cast<float>(v.width - 1));
    f_.hm1 = _mm256_set1_ps(static_cast<float>(v.height - 1));
    f_.periodic = o.periodic;
  }

  AVX2 void run(size_t first, size_t last) {
    next_ = first;
    last_ = last;
    int busy = 0;
    for (int j = 0; j < kLanes; ++j) busy += start(j);
    while (busy > 0) {
      stepLanes(f_, o_, s_);
      for (int j = 0; j < kLanes; ++j)
        if (line_[j] && !advance(j)) busy -= start(j) ? 0 : 1;
    }
  }

 private:
  bool start(int j) {
    line_[j] = nullptr;
    s_.run[j] = 0.0f;
    s_.x[j] = s_.y[j] = s_.h[j] = 0.0f;
    while (next_ < last_) {
      Streamline& l = out_[next_++];
      l.points.assign(1, glm::dvec2(l.seed));
      if (!(o_.maxSteps > 0 && o_.maxLength > 0.0f)) continue;
      line_[j] = &l;
      s_.x[j] = l.seed.x, s_.y[j] = l.seed.y, s_.h[j] = l.backward ? -h_ : h_, s_.run[j] = 1.0f;
      length_[j] = 0.0;
      steps_[j] = 0;
      l.points.reserve(static_cast<size_t>(std::min(o_.maxSteps, 4096)) + 1);
      return true;
    }
    return false;
  }

  bool advance(int j) {
    if (s_.ok[j] == 0.0f) return false;
    const glm::vec2 from(s_.x[j], s_.y[j]), to(s_.nx[j], s_.ny[j]);
    length_[j] += glm::length(to - from);
    s_.x[j] = to.x, s_.y[j] = to.y;
    line_[j]->points.push_back(glm::dvec2(to));
    return ++steps_[j] < o_.maxSteps && length_[j] < o_.maxLength;
  }

  const VectorGrid& v_;
  const StreamlineOptions& o_;
  std::vector<Streamline>& out_;
  float h_;
  Field8 f_;
  Lanes s_{};
  Streamline* line_[kLanes] = {};
  double length_[kLanes] = {};
  int steps_[kLanes] = {};
  size_t next_ = 0, last_ = 0;
};
#undef AVX2
}  // namespace

void traceFloatLanes(const VectorGrid& v, const std::vector<float>& corners, const StreamlineOptions& o,
                     std::vector<Streamline>& out, size_t first, size_t last) {
  FloatLaneTracer(v, corners.empty() ? nullptr : corners.data(), o, out).run(first, last);
}
#else
void traceFloatLanes(const VectorGrid&, const std::vector<float>&, const StreamlineOptions&, std::vector<Streamline>&,
                     size_t, size_t) {}
#endif

std::vector<float> cellCorners(const VectorGrid& v, bool periodic) {
  std::vector<float> out(static_cast<size_t>(v.width) * v.height * 8);
  for (int j = 0; j < v.height; ++j) {
    const int j1 = periodic ? (j + 1) % v.height : std::min(j + 1, v.height - 1);
    for (int i = 0; i < v.width; ++i) {
      const int i1 = periodic ? (i + 1) % v.width : std::min(i + 1, v.width - 1);
      const glm::vec2 c[4] = {v.at(i, j), v.at(i1, j), v.at(i, j1), v.at(i1, j1)};
      float* row = out.data() + 8 * (static_cast<size_t>(j) * v.width + i);
      for (int k = 0; k < 4; ++k) row[2 * k] = c[k].x, row[2 * k + 1] = c[k].y;
    }
  }
  return out;
}

}  // namespace vislab::vector::detail
