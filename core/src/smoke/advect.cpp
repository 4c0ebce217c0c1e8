#include "vislab/smoke/advect.h"

#include <cmath>
#include <cstddef>

#include "vislab/util/cpu.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define VISLAB_ADVECT_AVX2 1
#endif

namespace vislab::smoke {

namespace {
constexpr float kLimit = 1e6f;  // traced positions are clamped here: beyond it a float has no fraction left

// x > lo ? x : lo and x < hi ? x : hi, written as the SSE/AVX max and min compute them (NaN -> lo).
inline float clampPosition(float x) {
  x = x > -kLimit ? x : -kLimit;
  return x < kLimit ? x : kLimit;
}

// The cell index of an integral position fx, wrapped into [0, n): fx - n floor(fx / n), exact in float for
// |fx| <= 1e6; the two corrections catch the rounding of fx / n.
inline float wrapCell(float fx, float nf, float invN) {
  float r = fx - std::floor(fx * invN) * nf;
  r = r < 0.0f ? r + nf : r;
  return r >= nf ? r - nf : r;
}

struct Stencil {
  size_t a, b, c, d;  // (i0, j0), (i1, j0), (i0, j1), (i1, j1)
  float s, t;         // bilinear weights along x and y
};

inline Stencil stencil(int n, float x, float y) {
  const float nf = static_cast<float>(n), invN = 1.0f / nf;
  x = clampPosition(x);
  y = clampPosition(y);
  const float fx = std::floor(x), fy = std::floor(y);
  const int i0 = static_cast<int>(wrapCell(fx, nf, invN)), j0 = static_cast<int>(wrapCell(fy, nf, invN));
  const int i1 = i0 + 1 == n ? 0 : i0 + 1, j1 = j0 + 1 == n ? 0 : j0 + 1;
  return {static_cast<size_t>(j0 * n + i0),
          static_cast<size_t>(j0 * n + i1),
          static_cast<size_t>(j1 * n + i0),
          static_cast<size_t>(j1 * n + i1),
          x - fx,
          y - fy};
}

inline float bilinear(const float* f, const Stencil& k) {
  return (1 - k.s) * ((1 - k.t) * f[k.a] + k.t * f[k.c]) + k.s * ((1 - k.t) * f[k.b] + k.t * f[k.d]);
}

inline void advectCell(int n, int i, float jf, float back, const float* u, const float* v, const float* src0,
                       const float* src1, float* dst0, float* dst1, float scale) {
  const Stencil k = stencil(n, static_cast<float>(i) - back * u[i], jf - back * v[i]);
  dst0[i] = flushTiny(scale * bilinear(src0, k));
  if (src1) dst1[i] = flushTiny(scale * bilinear(src1, k));
}

#ifdef VISLAB_ADVECT_AVX2
__attribute__((target("avx2"))) inline __m256 flushTiny8(__m256 x) {
  const __m256 magnitude = _mm256_andnot_ps(_mm256_set1_ps(-0.0f), x);
  return _mm256_and_ps(x, _mm256_cmp_ps(magnitude, _mm256_set1_ps(kTinyValue), _CMP_GE_OQ));
}

__attribute__((target("avx2"))) inline __m256 wrapCell8(__m256 fx, __m256 nf, __m256 invN) {
  __m256 r = _mm256_sub_ps(fx, _mm256_mul_ps(_mm256_floor_ps(_mm256_mul_ps(fx, invN)), nf));
  const __m256 zero = _mm256_setzero_ps();
  r = _mm256_blendv_ps(r, _mm256_add_ps(r, nf), _mm256_cmp_ps(r, zero, _CMP_LT_OQ));
  return _mm256_blendv_ps(r, _mm256_sub_ps(r, nf), _mm256_cmp_ps(r, nf, _CMP_GE_OQ));
}

__attribute__((target("avx2"))) inline __m256 bilinear8(const float* f, __m256i a, __m256i b, __m256i c, __m256i d,
                                                        __m256 s, __m256 t) {
  const __m256 one = _mm256_set1_ps(1.0f), s1 = _mm256_sub_ps(one, s), t1 = _mm256_sub_ps(one, t);
  const __m256 fa = _mm256_i32gather_ps(f, a, 4), fb = _mm256_i32gather_ps(f, b, 4);
  const __m256 fc = _mm256_i32gather_ps(f, c, 4), fd = _mm256_i32gather_ps(f, d, 4);
  const __m256 left = _mm256_add_ps(_mm256_mul_ps(t1, fa), _mm256_mul_ps(t, fc));
  const __m256 right = _mm256_add_ps(_mm256_mul_ps(t1, fb), _mm256_mul_ps(t, fd));
  return _mm256_add_ps(_mm256_mul_ps(s1, left), _mm256_mul_ps(s, right));
}

// The same where no corner wraps (b = a + 1, d = c + 1): each 64-bit gather fetches two neighbours at once,
// half the gathered elements, and the shuffles split the pairs into the a/b and c/d vectors.
__attribute__((target("avx2"))) inline void gatherPairs8(const float* f, __m256i a, __m256& left, __m256& right) {
  // The masked form with an all-ones mask: the plain intrinsic's undefined source upsets GCC 12's
  // -Wmaybe-uninitialized in unoptimised builds.
  const auto* base = reinterpret_cast<const double*>(f);
  const __m256d zero = _mm256_setzero_pd(), all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  const __m256 lo = _mm256_castpd_ps(_mm256_mask_i32gather_pd(zero, base, _mm256_castsi256_si128(a), all, 4));
  const __m256 hi = _mm256_castpd_ps(_mm256_mask_i32gather_pd(zero, base, _mm256_extracti128_si256(a, 1), all, 4));
  // lo = a0 b0 a1 b1 | a2 b2 a3 b3, hi = a4 b4 a5 b5 | a6 b6 a7 b7
  left = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(lo, hi, 0x88)), 0xD8));
  right = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(lo, hi, 0xDD)), 0xD8));
}

__attribute__((target("avx2"))) inline __m256 bilinearPairs8(const float* f, __m256i a, __m256i c, __m256 s, __m256 t) {
  const __m256 one = _mm256_set1_ps(1.0f), s1 = _mm256_sub_ps(one, s), t1 = _mm256_sub_ps(one, t);
  __m256 fa, fb, fc, fd;
  gatherPairs8(f, a, fa, fb);
  gatherPairs8(f, c, fc, fd);
  const __m256 left = _mm256_add_ps(_mm256_mul_ps(t1, fa), _mm256_mul_ps(t, fc));
  const __m256 right = _mm256_add_ps(_mm256_mul_ps(t1, fb), _mm256_mul_ps(t, fd));
  return _mm256_add_ps(_mm256_mul_ps(s1, left), _mm256_mul_ps(s, right));
}

// Eight cells at a time; the gathers fetch the four corners. Indices fit int32 (n <= 512, and any n^2 < 2^31).
__attribute__((target("avx2"))) void advectRowAvx2(int n, int j, float back, const float* u, const float* v,
                                                   const float* src0, const float* src1, float* dst0, float* dst1,
                                                   float scale) {
  const float nScalar = static_cast<float>(n);
  const __m256 backV = _mm256_set1_ps(back), jf = _mm256_set1_ps(static_cast<float>(j));
  const __m256 lo = _mm256_set1_ps(-kLimit), hi = _mm256_set1_ps(kLimit);
  const __m256 nf = _mm256_set1_ps(nScalar), invN = _mm256_set1_ps(1.0f / nScalar);
  const __m256 zero = _mm256_setzero_ps(), last = _mm256_set1_ps(nScalar - 1.0f);
  const __m256i nI = _mm256_set1_epi32(n), oneI = _mm256_set1_epi32(1);
  const __m256 lane = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7), scaleV = _mm256_set1_ps(scale);
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 iv = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(i)), lane);
    __m256 x = _mm256_sub_ps(iv, _mm256_mul_ps(backV, _mm256_loadu_ps(u + i)));
    __m256 y = _mm256_sub_ps(jf, _mm256_mul_ps(backV, _mm256_loadu_ps(v + i)));
    // Fast path: all eight positions inside [0, n - 1)^2 (NaN fails the test), where no corner wraps. It gives
    // what the general path below gives there: its clamp and wrap leave such positions unchanged.
    const __m256 inside =
        _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(x, zero, _CMP_GE_OQ), _mm256_cmp_ps(x, last, _CMP_LT_OQ)),
                      _mm256_and_ps(_mm256_cmp_ps(y, zero, _CMP_GE_OQ), _mm256_cmp_ps(y, last, _CMP_LT_OQ)));
    if (_mm256_movemask_ps(inside) == 0xFF) {
      const __m256 fx = _mm256_floor_ps(x), fy = _mm256_floor_ps(y);
      // j0 n + i0 is an integer below 2^24: exact in float.
      const __m256i a = _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(fy, nf), fx));
      const __m256i c = _mm256_add_epi32(a, nI);
      const __m256 s = _mm256_sub_ps(x, fx), t = _mm256_sub_ps(y, fy);
      _mm256_storeu_ps(dst0 + i, flushTiny8(_mm256_mul_ps(scaleV, bilinearPairs8(src0, a, c, s, t))));
      if (src1) _mm256_storeu_ps(dst1 + i, flushTiny8(_mm256_mul_ps(scaleV, bilinearPairs8(src1, a, c, s, t))));
      continue;
    }
    x = _mm256_min_ps(_mm256_max_ps(x, lo), hi);
    y = _mm256_min_ps(_mm256_max_ps(y, lo), hi);
    const __m256 fx = _mm256_floor_ps(x), fy = _mm256_floor_ps(y);
    const __m256i i0 = _mm256_cvttps_epi32(wrapCell8(fx, nf, invN));
    const __m256i j0 = _mm256_cvttps_epi32(wrapCell8(fy, nf, invN));
    __m256i i1 = _mm256_add_epi32(i0, oneI), j1 = _mm256_add_epi32(j0, oneI);
    i1 = _mm256_andnot_si256(_mm256_cmpeq_epi32(i1, nI), i1);
    j1 = _mm256_andnot_si256(_mm256_cmpeq_epi32(j1, nI), j1);
    const __m256i row0 = _mm256_mullo_epi32(j0, nI), row1 = _mm256_mullo_epi32(j1, nI);
    const __m256i a = _mm256_add_epi32(row0, i0), b = _mm256_add_epi32(row0, i1);
    const __m256i c = _mm256_add_epi32(row1, i0), d = _mm256_add_epi32(row1, i1);
    const __m256 s = _mm256_sub_ps(x, fx), t = _mm256_sub_ps(y, fy);
    _mm256_storeu_ps(dst0 + i, flushTiny8(_mm256_mul_ps(scaleV, bilinear8(src0, a, b, c, d, s, t))));
    if (src1) _mm256_storeu_ps(dst1 + i, flushTiny8(_mm256_mul_ps(scaleV, bilinear8(src1, a, b, c, d, s, t))));
  }
  for (; i < n; ++i) advectCell(n, i, static_cast<float>(j), back, u, v, src0, src1, dst0, dst1, scale);
}
#endif
}  // namespace

void advectRowScalar(int n, int j, float back, const float* u, const float* v, const float* src0, const float* src1,
                     float* dst0, float* dst1, float scale) {
  const float jf = static_cast<float>(j);
  for (int i = 0; i < n; ++i) advectCell(n, i, jf, back, u, v, src0, src1, dst0, dst1, scale);
}

void advectRow(int n, int j, float back, const float* u, const float* v, const float* src0, const float* src1,
               float* dst0, float* dst1, float scale) {
#ifdef VISLAB_ADVECT_AVX2
  if (util::hasAvx2()) return advectRowAvx2(n, j, back, u, v, src0, src1, dst0, dst1, scale);
#endif
  advectRowScalar(n, j, back, u, v, src0, src1, dst0, dst1, scale);
}

}  // namespace vislab::smoke
