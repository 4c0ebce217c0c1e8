#pragma once
// log2 and exp2 of eight floats (AVX2), for the Phong highlight x^alpha = exp2(alpha log2 x) of the ray packets.
// Relative error about 1e-7 (tests/core/test_render.cpp holds them against std::pow). Private to core/src/render.
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

namespace vislab::render::detail {

// log2 x for x > 0 (normal floats): x = m 2^e with m in [sqrt(1/2), sqrt(2)), and
// ln m = 2 atanh(s) = 2 (s + s^3/3 + s^5/5 + ...), s = (m - 1) / (m + 1), |s| < 0.172: the terms up to s^9 leave
// an error below 1e-9.
__attribute__((target("avx2"))) inline __m256 log2Approx8(__m256 x) {
  const __m256i bits = _mm256_castps_si256(x);
  __m256i e =
      _mm256_sub_epi32(_mm256_and_si256(_mm256_srli_epi32(bits, 23), _mm256_set1_epi32(0xFF)), _mm256_set1_epi32(127));
  __m256 m = _mm256_castsi256_ps(
      _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x007FFFFF)), _mm256_set1_epi32(0x3F800000)));
  const __m256 big = _mm256_cmp_ps(m, _mm256_set1_ps(1.41421356f), _CMP_GE_OQ);
  m = _mm256_blendv_ps(m, _mm256_mul_ps(m, _mm256_set1_ps(0.5f)), big);
  e = _mm256_sub_epi32(e, _mm256_castps_si256(big));  // big lanes are -1 as integers: e + 1
  const __m256 one = _mm256_set1_ps(1.0f);
  const __m256 s = _mm256_div_ps(_mm256_sub_ps(m, one), _mm256_add_ps(m, one)), s2 = _mm256_mul_ps(s, s);
  __m256 p = _mm256_set1_ps(2.0f / 9.0f);
  for (const float c : {2.0f / 7.0f, 2.0f / 5.0f, 2.0f / 3.0f, 2.0f})
    p = _mm256_add_ps(_mm256_set1_ps(c), _mm256_mul_ps(s2, p));
  const __m256 lnM = _mm256_mul_ps(s, p);
  return _mm256_add_ps(_mm256_cvtepi32_ps(e), _mm256_mul_ps(lnM, _mm256_set1_ps(1.4426950408889634f)));  // / ln 2
}

// 2^x for x in [-125, 127] (clamped there): x = i + f with i = round(x), |f| <= 1/2, and 2^f = exp(f ln 2) by its
// Taylor series up to degree 7 (the remainder (ln 2 / 2)^8 / 8! is below 3e-9); 2^i goes into the exponent bits.
__attribute__((target("avx2"))) inline __m256 exp2Approx8(__m256 x) {
  x = _mm256_min_ps(_mm256_max_ps(x, _mm256_set1_ps(-125.0f)), _mm256_set1_ps(127.0f));
  const __m256 i = _mm256_round_ps(x, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  const __m256 f = _mm256_mul_ps(_mm256_sub_ps(x, i), _mm256_set1_ps(0.69314718056f));  // f ln 2
  // Horner over 1/k!, k = 7 down to 0.
  __m256 p = _mm256_set1_ps(1.0f / 5040.0f);
  for (const float c : {1.0f / 720.0f, 1.0f / 120.0f, 1.0f / 24.0f, 1.0f / 6.0f, 0.5f, 1.0f, 1.0f})
    p = _mm256_add_ps(_mm256_set1_ps(c), _mm256_mul_ps(f, p));
  const __m256i scale = _mm256_slli_epi32(_mm256_cvtps_epi32(i), 23);
  return _mm256_castsi256_ps(_mm256_add_epi32(_mm256_castps_si256(p), scale));
}

}  // namespace vislab::render::detail
#endif
