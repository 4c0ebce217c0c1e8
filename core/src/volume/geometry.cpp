#include "vislab/volume/geometry.h"

#include <algorithm>
#include <cmath>

#include "vislab/util/error.h"

namespace vislab::volume {

namespace {
// The orthonormal matrix nearest to m (its polar factor) by the iteration R = (R + R^-T) / 2 (Higham 1986).
glm::dmat3 nearestRotation(glm::dmat3 r) {
  for (int i = 0; i < 30; ++i) r = 0.5 * (r + glm::transpose(glm::inverse(r)));
  return r;
}
}  // namespace

glm::dmat4 Geometry::indexToWorld() const {
  glm::dmat4 a(1.0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) a[c][r] = direction[c][r] * spacing[c];
  a[3] = glm::dvec4(origin, 1.0);
  return a;
}

glm::dmat4 Geometry::worldToIndex() const {
  return glm::inverse(indexToWorld());
}

glm::dvec3 Geometry::toWorld(glm::dvec3 index) const {
  return direction * (spacing * index) + origin;
}

glm::dvec3 Geometry::toIndex(glm::dvec3 world) const {
  return (glm::transpose(direction) * (world - origin)) / spacing;  // direction is orthonormal
}

double Geometry::minSpacing() const {
  return std::min({spacing.x, spacing.y, spacing.z});
}

bool Geometry::isIdentity() const {
  return spacing == glm::dvec3(1.0) && origin == glm::dvec3(0.0) && direction == glm::dmat3(1.0);
}

Geometry geometryFromAffine(const glm::dmat4& a, bool anatomical, const std::string& what) {
  Geometry g;
  g.anatomical = anatomical;
  for (int c = 0; c < 3; ++c) {
    const glm::dvec3 col(a[c]);
    const double len = glm::length(col);
    if (!(len > 0.0) || !std::isfinite(len))
      throw Error(what, "the index-to-world matrix has a zero or invalid column");
    g.spacing[c] = len;
    g.direction[c] = col / len;
  }
  if (std::fabs(glm::determinant(g.direction)) < 1e-6) throw Error(what, "the index-to-world matrix is singular");
  // A sheared matrix keeps its columns' lengths; its direction becomes the nearest rotation, as the lab's
  // volume axes are perpendicular.
  g.direction = nearestRotation(g.direction);
  g.origin = glm::dvec3(a[3]);
  if (!std::isfinite(g.origin.x) || !std::isfinite(g.origin.y) || !std::isfinite(g.origin.z))
    throw Error(what, "the origin is not finite");
  return g;
}

Geometry geometryFrom(glm::dvec3 spacing, const glm::dmat3& direction, glm::dvec3 origin, bool anatomical,
                      const std::string& what) {
  glm::dmat4 a(1.0);
  for (int c = 0; c < 3; ++c) a[c] = glm::dvec4(direction[c] * spacing[c], 0.0);
  a[3] = glm::dvec4(origin, 1.0);
  return geometryFromAffine(a, anatomical, what);
}

Geometry flipLpsRas(Geometry g) {
  for (int c = 0; c < 3; ++c) g.direction[c].x *= -1.0, g.direction[c].y *= -1.0;
  g.origin.x *= -1.0;
  g.origin.y *= -1.0;
  return g;
}

std::string orientationCode(const Geometry& g) {
  if (!g.anatomical) return "";
  // nibabel's io_orientation: the nearest orthonormal matrix, then per index axis in order the world axis of
  // its largest component, that world axis taken out of the later choices.
  glm::dmat3 r = nearestRotation(g.direction);
  static const char* kPos = "RAS";
  static const char* kNeg = "LPI";
  std::string code;
  for (int c = 0; c < 3; ++c) {
    int best = 0;
    for (int w = 1; w < 3; ++w)
      if (std::fabs(r[c][w]) > std::fabs(r[c][best])) best = w;
    code += r[c][best] < 0 ? kNeg[best] : kPos[best];
    for (int k = 0; k < 3; ++k) r[k][best] = 0.0;
  }
  return code;
}

}  // namespace vislab::volume
