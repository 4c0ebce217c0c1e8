#include "vislab/surface/mesh.h"

#include <algorithm>
#include <vector>

#include <tbb/parallel_sort.h>

namespace vislab::surface {

MeshStats measure(const Mesh& m) {
  MeshStats s;
  s.vertices = m.vertices.size();
  s.triangles = m.triangles.size();
  if (!m.vertices.empty()) {
    s.lo = s.hi = m.vertices[0];
    for (const auto& p : m.vertices) s.lo = glm::min(s.lo, p), s.hi = glm::max(s.hi, p);
  }
  // Each triangle side as its undirected edge (the smaller vertex first) and its direction, sorted: an edge is a
  // run of equal keys, closed where every run is one side each way.
  std::vector<uint64_t> sides;
  sides.reserve(m.triangles.size() * 3);
  for (const auto& t : m.triangles) {
    const glm::dvec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    s.area += 0.5 * glm::length(glm::cross(b - a, c - a));
    s.volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    for (int k = 0; k < 3; ++k) {
      const uint64_t u = t[size_t(k)], w = t[size_t((k + 1) % 3)];
      sides.push_back((std::min(u, w) << 33) | (std::max(u, w) << 1) | (u < w ? 1u : 0u));
    }
  }
  tbb::parallel_sort(sides.begin(), sides.end());
  s.closed = !m.triangles.empty();
  for (size_t i = 0; i < sides.size();) {
    size_t j = i + 1;
    while (j < sides.size() && (sides[j] >> 1) == (sides[i] >> 1)) ++j;
    if (j - i != 2 || (sides[i] & 1) == (sides[i + 1] & 1)) s.closed = false;
    ++s.edges;
    i = j;
  }
  s.euler = static_cast<long long>(s.vertices) - static_cast<long long>(s.edges) + static_cast<long long>(s.triangles);
  return s;
}

Mesh withFaceNormals(const Mesh& m) {
  Mesh out;
  out.vertices.reserve(m.triangles.size() * 3);
  out.normals.reserve(m.triangles.size() * 3);
  out.triangles.reserve(m.triangles.size());
  for (const auto& t : m.triangles) {
    const glm::vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    const auto i = static_cast<uint32_t>(out.vertices.size());
    for (const auto& p : {a, b, c}) {
      out.vertices.push_back(p);
      out.normals.push_back(len > 0.0f ? n / len : glm::vec3(0.0f));
    }
    out.triangles.push_back({i, i + 1, i + 2});
  }
  return out;
}

}  // namespace vislab::surface
