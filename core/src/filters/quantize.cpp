#include "vislab/filters/quantize.h"

#include <algorithm>
#include <cmath>

#include "vislab/util/error.h"

namespace vislab::filters {

bool isValidQuantizationBits(int bits) {
  return bits == 1 || bits == 2 || bits == 4 || bits == 8;
}

field::ScalarGrid quantize(const field::ScalarGrid& in, int bits) {
  if (!isValidQuantizationBits(bits)) throw Error("quantize", "bits must be 1, 2, 4 or 8, got " + std::to_string(bits));
  const field::Range r = field::finiteRange(in);
  const float span = r.max - r.min;
  const int shift = 8 - bits;
  field::ScalarGrid out(in.width, in.height);
  const float scale = span > 0.0f ? 255.0f / span : 0.0f;
  for (size_t i = 0; i < in.size(); ++i) {
    const float x = in.data[i];
    // u = round(255 (x - min) / span) for x - min >= 0: truncating y + 0.5 is round-half-up and, unlike
    // lround or floor without SSE4.1, vectorises. NaN (x != x) stays NaN.
    const float y = std::max(0.0f, (x - r.min) * scale);
    const int u = static_cast<int>(std::min(y, 255.0f) + 0.5f);
    out.data[i] = x != x ? x : static_cast<float>(u >> shift);
  }
  return out;
}

}  // namespace vislab::filters
