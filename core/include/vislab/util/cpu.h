#pragma once
// What the processor can do, asked once (for code with an AVX2 path and a portable one).

namespace vislab::util {

inline bool hasAvx2() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
#else
  return false;
#endif
}

inline bool hasFma() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool yes = __builtin_cpu_supports("fma");
  return yes;
#else
  return false;
#endif
}

// AVX-512 Foundation: here it stands for a core generation with a deep out-of-order window (Zen 4 and 5, Intel's
// since Ice Lake), which hides the latency of the ray casters' row loads that older cores need asked for ahead.
inline bool hasAvx512() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool yes = __builtin_cpu_supports("avx512f");
  return yes;
#else
  return false;
#endif
}

}  // namespace vislab::util
