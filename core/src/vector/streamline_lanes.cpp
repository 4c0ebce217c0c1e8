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
  const __m256i idx[4] = {_mm256_add_epi32(r0, ia), _mm256_add_epi32(r0, ib), _mm256_add_epi32(r1, ia),
                          _mm256_add_epi32(r1, ib)};
  __m256 cx[4], cy[4];
  for (int k = 0; k < 4; ++k) {
    const __m256i at = _mm256_slli_epi32(idx[k], 1);  // two floats a cell
    cx[k] = _mm256_i32gather_ps(f.data, at, 4);
    cy[k] = _mm256_i32gather_ps(f.data + 1, at, 4);
  }
  ux = _mm256_and_ps(lerp8(lerp8(cx[0], cx[1], ax), lerp8(cx[2], cx[3], ax), ay), valid);
  uy = _mm256_and_ps(lerp8(lerp8(cy[0], cy[1], ax), lerp8(cy[2], cy[3], ax), ay), valid);
}

// The traced lanes: positions, step signs (h, or -h backward), which lanes run, and after a step the positions
// reached and whether each step was taken (every stage's speed at least the terminal speed, inside the domain).
constexpr int kLanes = 8;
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

// One step of every lane (Euler, the midpoint rule, classical RK4 as fixedStep has them, with h folded in).
AVX2 void step8(const Field8& f, const StreamlineOptions& o, Lanes& s) {
  const Rhs8 rhs{f, _mm256_set1_ps(o.terminalSpeed), o.unit == StepUnit::Length};
  const __m256 x = _mm256_load_ps(s.x), y = _mm256_load_ps(s.y), hs = _mm256_load_ps(s.h);
  const __m256 half = _mm256_set1_ps(0.5f);
  __m256 ok = _mm256_cmp_ps(_mm256_load_ps(s.run), _mm256_setzero_ps(), _CMP_NEQ_OQ);
  __m256 k1x, k1y, nx, ny;
  rhs(x, y, hs, ok, k1x, k1y);
  if (o.integrator == Integrator::Euler) {
    nx = _mm256_add_ps(x, k1x), ny = _mm256_add_ps(y, k1y);
  } else {
    __m256 k2x, k2y;
    rhs(_mm256_add_ps(x, _mm256_mul_ps(half, k1x)), _mm256_add_ps(y, _mm256_mul_ps(half, k1y)), hs, ok, k2x, k2y);
    if (o.integrator == Integrator::RK2) {
      nx = _mm256_add_ps(x, k2x), ny = _mm256_add_ps(y, k2y);
    } else {
      __m256 k3x, k3y, k4x, k4y;
      rhs(_mm256_add_ps(x, _mm256_mul_ps(half, k2x)), _mm256_add_ps(y, _mm256_mul_ps(half, k2y)), hs, ok, k3x, k3y);
      rhs(_mm256_add_ps(x, k3x), _mm256_add_ps(y, k3y), hs, ok, k4x, k4y);
      nx = _mm256_add_ps(x, rk4Sum(k1x, k2x, k3x, k4x)), ny = _mm256_add_ps(y, rk4Sum(k1y, k2y, k3y, k4y));
    }
  }
  if (!f.periodic) {  // a clamped line stops where it leaves [0, w - 1] x [0, h - 1]
    const __m256 zero = _mm256_setzero_ps();
    ok = _mm256_and_ps(
        ok, _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(nx, zero, _CMP_GE_OQ), _mm256_cmp_ps(ny, zero, _CMP_GE_OQ)),
                          _mm256_and_ps(_mm256_cmp_ps(nx, f.wm1, _CMP_LE_OQ), _mm256_cmp_ps(ny, f.hm1, _CMP_LE_OQ))));
  }
  _mm256_store_ps(s.nx, nx);
  _mm256_store_ps(s.ny, ny);
  _mm256_store_ps(s.ok, ok);
}

// The lanes' bookkeeping: each takes the next line when its own is done.
class FloatLaneTracer {
 public:
  AVX2 FloatLaneTracer(const VectorGrid& v, const StreamlineOptions& o, std::vector<Streamline>& out)
      : v_(v), o_(o), out_(out), h_(std::clamp(o.step, 1e-6f, 1e6f)) {
    f_.data = reinterpret_cast<const float*>(v.data.data());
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
      step8(f_, o_, s_);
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

void traceFloatLanes(const VectorGrid& v, const StreamlineOptions& o, std::vector<Streamline>& out, size_t first,
                     size_t last) {
  FloatLaneTracer(v, o, out).run(first, last);
}
#else
void traceFloatLanes(const VectorGrid&, const StreamlineOptions&, std::vector<Streamline>&, size_t, size_t) {}
#endif

}  // namespace vislab::vector::detail
