#pragma once
// Semi-Lagrangian advection of one grid row (Stam 2001): the smoke solver's inner loop.
#include <cmath>

namespace vislab::smoke {

// Smoke values below this in magnitude are stored as 0: decaying fields would otherwise end in denormal
// floats, which cost a hundred cycles per operation in every later step.
constexpr float kTinyValue = 1e-30f;
inline float flushTiny(float x) {
  return std::fabs(x) < kTinyValue ? 0.0f : x;
}

// Row j of an n x n periodic grid: each cell centre i is traced back to (i - back u[i], j - back v[i]) and the
// sources are sampled bilinearly there, with wrap-around; dst = scale x the sample. src1/dst1 may be null. Traced
// positions are clamped to +-1e6 cells (NaN goes to -1e6), so runaway velocities still give finite samples.
// Results below 1e-30 in magnitude are stored as 0 (no denormal floats: they would slow every later step).
// Uses AVX2 where the processor has it (eight cells at a time, the corners fetched by gathers); the scalar
// path does the same arithmetic in the same order.
void advectRow(int n, int j, float back, const float* u, const float* v, const float* src0, const float* src1,
               float* dst0, float* dst1, float scale = 1.0f);

// The scalar path alone (tests compare the two).
void advectRowScalar(int n, int j, float back, const float* u, const float* v, const float* src0, const float* src1,
                     float* dst0, float* dst1, float scale = 1.0f);

}  // namespace vislab::smoke
