#include "vislab/filters/pipeline.h"

#include "vislab/filters/gaussian.h"
#include "vislab/filters/quantize.h"

namespace vislab::filters {

PreprocessResult preprocess(const field::ScalarGrid& in, const PreprocessOptions& o) {
  PreprocessResult r{in, std::nullopt};
  if (o.quantize) {
    const int bits = isValidQuantizationBits(o.bits) ? o.bits : 8;
    r.field = quantize(r.field, bits);
    r.forcedRange = field::Range{0.0f, static_cast<float>(quantizationMax(bits))};
  }
  if (o.blur) r.field = gaussianBlur3x3(r.field);
  if (o.gradients) {
    r.field = sobelPart(r.field, o.gradientPart);
    r.forcedRange.reset();
  }
  return r;
}

}  // namespace vislab::filters
