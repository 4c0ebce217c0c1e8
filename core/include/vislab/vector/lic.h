#pragma once
// Line integral convolution (Cabral and Leedom 1993): white noise averaged along each pixel's streamline, so
// the picture shows the flow's direction everywhere. Each pixel follows the normalised field v / |v| forward
// and backward for `length` cells in RK2 steps of `step` cells and averages the noise it passes (a box kernel),
// with the fast-LIC reuse of Stalling and Hege 1995 (one line serves every pixel along it), eight lines traced
// at once with AVX2 where the processor has it. A rippled kernel (LicOptions::ripple) keeps the reuse: its
// cosine is the real part of a complex exponential, whose running sum slides along the line as the box's does.
#include <cstdint>
#include <vector>

#include "vislab/field/grid2d.h"
#include "vislab/vector/vector_field.h"

namespace vislab::vector {

struct LicOptions {
  float length = 20.0f;    // kernel half-length in cells, each way (0..256)
  float step = 1.0f;       // cells per sample along the line (0.05..1): one cell, as the noise has one value a cell
  uint32_t seed = 1;       // the white noise's seed (the same seed, the same picture)
  bool periodic = true;    // the smoke's domain wraps; otherwise lines stop at the border
  bool vectorised = true;  // trace eight lines at once with AVX2 where the processor has it (false: one by one)
  // A periodic ripple on the kernel for animation (Cabral and Leedom 1993, section 5; Forssell 1994): the sample
  // m cells downstream of the pixel weighs 1 + cos(2 pi m / ripple + phase), so raising the phase by
  // 2 pi d / ripple moves the picture d cells downstream: frames over one period of the phase loop the flow's
  // motion. 0: the box kernel (no ripple, the phase unused).
  float ripple = 0.0f;  // wavelength in cells (2..256, or 0)
  float phase = 0.0f;   // radians
};

// The rows are split into this many bands traced in parallel, each with its own hit counts: a fixed number,
// so a seed gives the same picture on every machine.
constexpr int kLicBands = 2;

// The sums and hits that one band's lines leave in every cell (merged after the bands have run).
struct Deposits {
  std::vector<float> sum;
  std::vector<uint16_t> hits;  // 2 bytes a cell (cache); a cell stops counting at 65535
};

// What a caller that computes LIC again and again (the lab every frame, `vislab lic --repeat`) keeps between
// calls: the noise for its size and seed, the normalised field and the bands' deposits, so the megabytes are
// not allocated (and faulted in) anew each time.
struct LicWorkspace {
  field::ScalarGrid noise;
  uint32_t noiseSeed = 0;
  std::vector<uint32_t> unit;  // the normalised field, two int16 per cell
  std::vector<Deposits> bands;
};

// White noise in [0, 1) per cell: util::pixelHash of (x, y, seed).
field::ScalarGrid whiteNoise(int w, int h, uint32_t seed);
// The LIC of v over white noise of the same size: values in [0, 1] (the noise's mean along each line).
field::ScalarGrid lineIntegralConvolution(const VectorGrid& v, const LicOptions& o);
// The same into out, reusing ws's buffers.
void lineIntegralConvolution(const VectorGrid& v, const LicOptions& o, LicWorkspace& ws, field::ScalarGrid& out);

}  // namespace vislab::vector
