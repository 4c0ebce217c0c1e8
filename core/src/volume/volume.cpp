#include "vislab/volume/volume.h"

#include <cmath>
#include <limits>

namespace vislab::volume {

void updateRange(Volume& v) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (float x : v.data) {
    if (std::isnan(x)) continue;
    lo = x < lo ? x : lo;
    hi = x > hi ? x : hi;
  }
  v.minValue = lo <= hi ? lo : 0.0f;
  v.maxValue = lo <= hi ? hi : 0.0f;
}

}  // namespace vislab::volume
