#pragma once
#include "vislab/field/grid2d.h"

namespace vislab::filters {

// True for the bit depths the course allows: 1, 2, 4, 8.
bool isValidQuantizationBits(int bits);

// Quantization (docs/conventions.md#quantization): u = round(255 (x - min) / (max - min)) in [0, 255] (u = 0 where
// max = min), q = floor(u / 2^(8 - bits)) in [0, 2^bits - 1], returned as float. Throws vislab::Error
// for bits not in {1, 2, 4, 8}. NaN stays NaN. The colormap clamp range becomes [0, levelsMax(bits)].
field::ScalarGrid quantize(const field::ScalarGrid& in, int bits);

// L = 2^bits - 1, the largest quantized value.
inline int quantizationMax(int bits) {
  return (1 << bits) - 1;
}

}  // namespace vislab::filters
