#include "vislab/volume/gradient.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>

namespace vislab::volume {

const fields::EnumNames& gradientSchemeNames() {
  static constexpr const char* kNames[] = {"central", "intermediate"};
  static_assert(std::size(kNames) == static_cast<size_t>(GradientScheme::Intermediate) + 1,
                "a name per value, in order");
  static constexpr const char* kLabels[] = {"central differences", "intermediate differences"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}

VoxelGradients::VoxelGradients(const Volume& v, GradientScheme scheme) : v_(&v), scheme_(scheme) {
  const Geometry& geo = v.geometry;
  world_ = geo.spacing != glm::dvec3(1.0) || geo.direction != glm::dmat3(1.0);
  glm::dmat3 toWorldD = geo.direction;
  for (int c = 0; c < 3; ++c) toWorldD[c] /= geo.spacing[c];
  toWorld_ = glm::mat3(toWorldD);
}

glm::vec3 VoxelGradients::at(int x, int y, int z) const {
  const Volume& v = *v_;
  const glm::ivec3 d = v.dims;
  const int xm = std::max(x - 1, 0), xp = std::min(x + 1, d.x - 1);
  const int ym = std::max(y - 1, 0), yp = std::min(y + 1, d.y - 1);
  const int zm = std::max(z - 1, 0), zp = std::min(z + 1, d.z - 1);
  glm::vec3 grad;
  if (scheme_ == GradientScheme::Central) {
    grad = 0.5f *
           glm::vec3(v.at(xp, y, z) - v.at(xm, y, z), v.at(x, yp, z) - v.at(x, ym, z), v.at(x, y, zp) - v.at(x, y, zm));
  } else {
    const float f = v.at(x, y, z);
    grad = glm::vec3(v.at(xp, y, z) - f, v.at(x, yp, z) - f, v.at(x, y, zp) - f);
  }
  return world_ ? toWorld_ * grad : grad;
}

glm::vec3 VoxelGradients::sample(glm::vec3 p) const {
  const glm::ivec3 d = v_->dims;
  if (v_->empty() || !(p.x >= 0 && p.y >= 0 && p.z >= 0 && p.x <= d.x - 1 && p.y <= d.y - 1 && p.z <= d.z - 1))
    return glm::vec3(0.0f);
  const int x0 = static_cast<int>(p.x), y0 = static_cast<int>(p.y), z0 = static_cast<int>(p.z);
  const int x1 = std::min(x0 + 1, d.x - 1), y1 = std::min(y0 + 1, d.y - 1), z1 = std::min(z0 + 1, d.z - 1);
  const float fx = p.x - x0, fy = p.y - y0, fz = p.z - z0;
  auto xy = [&](int z) {
    const glm::vec3 a = glm::mix(at(x0, y0, z), at(x1, y0, z), fx);
    const glm::vec3 b = glm::mix(at(x0, y1, z), at(x1, y1, z), fx);
    return glm::mix(a, b, fy);
  };
  return glm::mix(xy(z0), xy(z1), fz);
}

GradientVolume computeGradients(const Volume& v, GradientScheme scheme) {
  GradientVolume g;
  g.dims = v.dims;
  g.scheme = scheme;
  g.data.resize(v.voxelCount());
  if (v.empty()) return g;
  const glm::ivec3 d = v.dims;
  const VoxelGradients voxels(v, scheme);
  std::vector<float> sliceMax(static_cast<size_t>(d.z), 0.0f);
  tbb::parallel_for(0, d.z, [&](int z) {
    float mx = 0.0f;
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        const glm::vec3 grad = voxels.at(x, y, z);
        g.data[v.index(x, y, z)] = grad;
        mx = std::max(mx, glm::length(grad));
      }
    sliceMax[static_cast<size_t>(z)] = mx;
  });
  g.maxMagnitude = *std::max_element(sliceMax.begin(), sliceMax.end());
  return g;
}

glm::vec3 sampleGradient(const GradientVolume& g, glm::vec3 p) {
  if (g.empty() ||
      !(p.x >= 0 && p.y >= 0 && p.z >= 0 && p.x <= g.dims.x - 1 && p.y <= g.dims.y - 1 && p.z <= g.dims.z - 1))
    return glm::vec3(0.0f);
  const int x0 = static_cast<int>(p.x), y0 = static_cast<int>(p.y), z0 = static_cast<int>(p.z);
  const int x1 = std::min(x0 + 1, g.dims.x - 1), y1 = std::min(y0 + 1, g.dims.y - 1),
            z1 = std::min(z0 + 1, g.dims.z - 1);
  const float fx = p.x - x0, fy = p.y - y0, fz = p.z - z0;
  auto xy = [&](int z) {
    const glm::vec3 a = glm::mix(g.at(x0, y0, z), g.at(x1, y0, z), fx);
    const glm::vec3 b = glm::mix(g.at(x0, y1, z), g.at(x1, y1, z), fx);
    return glm::mix(a, b, fy);
  };
  return glm::mix(xy(z0), xy(z1), fz);
}

}  // namespace vislab::volume
