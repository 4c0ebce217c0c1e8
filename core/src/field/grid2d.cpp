#include "vislab/field/grid2d.h"

#include <cmath>
#include <limits>

namespace vislab::field {

Range finiteRange(const ScalarGrid& g) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (float v : g.data) {
    if (!std::isfinite(v)) continue;
    lo = v < lo ? v : lo;
    hi = v > hi ? v : hi;
  }
  if (lo > hi) return {};
  return {lo, hi};
}

}  // namespace vislab::field
