#pragma once
// A ray-casting scene for core tests: a volume and a finely tabled 1D TF over its range.
#include "vislab/render/raycaster.h"

namespace vislab::test {

inline render::Scene sceneOf(const volume::Volume& v, const tf::TransferFunction1D& t) {
  render::Scene s;
  s.volume = &v;
  s.tf = tf::makeTable(t, v.minValue, v.maxValue, 4096);
  return s;
}

}  // namespace vislab::test
