#pragma once
#include <optional>

#include "vislab/field/grid2d.h"
#include "vislab/filters/sobel.h"

namespace vislab::filters {

// The preprocessing chain of the course, each step on or off; applied in the order quantize, blur, gradients.
struct PreprocessOptions {
  bool quantize = false;                                // quantization on/off
  int bits = 8;                                         // 1, 2, 4 or 8 (anything else is treated as 8)
  bool blur = false;                                    // 3x3 Gaussian on/off
  bool gradients = false;                               // Sobel on/off
  GradientPart gradientPart = GradientPart::Magnitude;  // what of the gradient is shown
};

// The processed field, and the clamp range quantization imposes ([0, L]) when it was the last value step.
struct PreprocessResult {
  field::ScalarGrid field;                  // processed values
  std::optional<field::Range> forcedRange;  // [0, 2^bits - 1] after quantization without gradients
};

// Runs the chain on a copy of in.
PreprocessResult preprocess(const field::ScalarGrid& in, const PreprocessOptions& options);

}  // namespace vislab::filters
