#pragma once
// Line integral convolution (Cabral and Leedom 1993): white noise averaged along each pixel's streamline, so
// the picture shows the flow's direction everywhere. Each pixel follows the normalised field v / |v| forward
// and backward for `length` cells in half-cell RK2 steps and averages the noise it passes (a box kernel),
// with the fast-LIC reuse of Stalling and Hege 1995 (one line serves every pixel along it).
#include <cstdint>

#include "vislab/field/grid2d.h"
#include "vislab/vector/vector_field.h"

namespace vislab::vector {

struct LicOptions {
  float length = 20.0f;  // kernel half-length in cells, each way (0..256)
  float step = 0.5f;     // cells per sample along the line
  uint32_t seed = 1;     // the white noise's seed (the same seed, the same picture)
  bool periodic = true;  // the smoke's domain wraps; otherwise lines stop at the border
};

// White noise in [0, 1) per cell: render::jitterOffset, the hash of (x, y, seed).
field::ScalarGrid whiteNoise(int w, int h, uint32_t seed);
// The LIC of v over white noise of the same size: values in [0, 1] (the noise's mean along each line).
field::ScalarGrid lineIntegralConvolution(const VectorGrid& v, const LicOptions& o);

}  // namespace vislab::vector
