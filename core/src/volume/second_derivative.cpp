#include "vislab/volume/second_derivative.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace vislab::volume {

SecondDerivativeVolume computeSecondDerivative(const GradientVolume& g, const Geometry& geo) {
  SecondDerivativeVolume d;
  d.dims = g.dims;
  d.data.assign(g.data.size(), 0.0f);
  if (g.empty()) return d;
  const glm::ivec3 n = g.dims;
  glm::dmat3 toIndexD = glm::transpose(geo.direction);  // world vectors to index rates: S^-1 R^T
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) toIndexD[c][r] /= geo.spacing[r];
  const glm::mat3 toIndex(toIndexD);
  tbb::parallel_for(0, n.z, [&](int z) {
    for (int y = 0; y < n.y; ++y)
      for (int x = 0; x < n.x; ++x) {
        const glm::vec3 gv = g.at(x, y, z);
        const float len2 = glm::dot(gv, gv);
        if (len2 < 1e-12f) continue;
        // Column j of H: d(gradient) / dx_j by central differences over the clamped neighbours.
        auto column = [&](int k) {
          glm::ivec3 lo(x, y, z), hi(x, y, z);
          lo[k] = std::max(lo[k] - 1, 0);
          hi[k] = std::min(hi[k] + 1, n[k] - 1);
          const int span = hi[k] - lo[k];
          return span > 0 ? (g.at(hi.x, hi.y, hi.z) - g.at(lo.x, lo.y, lo.z)) / static_cast<float>(span)
                          : glm::vec3(0.0f);
        };
        const glm::vec3 q = toIndex * gv;  // the index-space rate along g
        const glm::vec3 hg = q.x * column(0) + q.y * column(1) + q.z * column(2);
        d.data[(static_cast<size_t>(z) * n.y + y) * n.x + x] = glm::dot(gv, hg) / len2;
      }
  });
  // The axis' scale: the 99th percentile of |f''| where it is not 0, so that a few noisy voxels do not squeeze
  // everything else into the middle of the axis (values beyond it count as +-1).
  std::vector<float> mags;
  mags.reserve(d.data.size());
  for (float v : d.data)
    if (v != 0.0f && std::isfinite(v)) mags.push_back(std::fabs(v));
  if (!mags.empty()) {
    const size_t k = std::min(mags.size() - 1, static_cast<size_t>(0.99 * static_cast<double>(mags.size())));
    std::nth_element(mags.begin(), mags.begin() + static_cast<std::ptrdiff_t>(k), mags.end());
    d.maxAbs = mags[k];
  }
  return d;
}

float sampleSecondDerivative(const SecondDerivativeVolume& d, glm::vec3 p) {
  if (d.empty()) return 0.0f;
  const glm::vec3 hi = glm::vec3(d.dims - 1);
  p = glm::clamp(p, glm::vec3(0.0f), hi);
  const glm::ivec3 i0 = glm::min(glm::ivec3(p), d.dims - 1), i1 = glm::min(i0 + 1, d.dims - 1);
  const glm::vec3 f = p - glm::vec3(i0);
  auto lerp = [](float a, float b, float t) { return a + t * (b - a); };
  const float c00 = lerp(d.at(i0.x, i0.y, i0.z), d.at(i1.x, i0.y, i0.z), f.x);
  const float c10 = lerp(d.at(i0.x, i1.y, i0.z), d.at(i1.x, i1.y, i0.z), f.x);
  const float c01 = lerp(d.at(i0.x, i0.y, i1.z), d.at(i1.x, i0.y, i1.z), f.x);
  const float c11 = lerp(d.at(i0.x, i1.y, i1.z), d.at(i1.x, i1.y, i1.z), f.x);
  return lerp(lerp(c00, c10, f.y), lerp(c01, c11, f.y), f.z);
}

}  // namespace vislab::volume
