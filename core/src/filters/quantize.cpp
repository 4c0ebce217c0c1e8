#include "vislab/filters/quantize.h"

#include <cmath>

#include "vislab/util/error.h"

namespace vislab::filters {

bool isValidQuantizationBits(int bits) { return bits == 1 || bits == 2 || bits == 4 || bits == 8; }

field::ScalarGrid quantize(const field::ScalarGrid& in, int bits) {
  if (!isValidQuantizationBits(bits)) throw Error("quantize", "bits must be 1, 2, 4 or 8, got " + std::to_string(bits));
  const field::Range r = field::finiteRange(in);
  const float span = r.max - r.min;
  const int shift = 8 - bits;
  field::ScalarGrid out(in.width, in.height);
  for (size_t i = 0; i < in.size(); ++i) {
    const float x = in.data[i];
    if (std::isnan(x)) {
      out.data[i] = x;
      continue;
    }
    // floor(y + 0.5) equals round-half-away-from-zero for y >= 0, and vectorises (lround does not).
    const int u = span > 0.0f ? static_cast<int>(std::floor(255.0f * (x - r.min) / span + 0.5f)) : 0;
    out.data[i] = static_cast<float>(u >> shift);
  }
  return out;
}

}  // namespace vislab::filters
