#include "vislab/surface/mesh.h"

#include <algorithm>
#include <unordered_map>

namespace vislab::surface {

MeshStats measure(const Mesh& m) {
  MeshStats s;
  s.vertices = m.vertices.size();
  s.triangles = m.triangles.size();
  if (!m.vertices.empty()) {
    s.lo = s.hi = m.vertices[0];
    for (const auto& p : m.vertices) s.lo = glm::min(s.lo, p), s.hi = glm::max(s.hi, p);
  }
  // Directed edges a -> b as one key: each undirected edge counted once, closed where every one runs both ways once.
  std::unordered_map<uint64_t, int> directed;
  directed.reserve(m.triangles.size() * 3);
  for (const auto& t : m.triangles) {
    const glm::dvec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    s.area += 0.5 * glm::length(n);
    s.volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    for (int k = 0; k < 3; ++k) ++directed[(uint64_t(t[size_t(k)]) << 32) | t[size_t((k + 1) % 3)]];
  }
  s.closed = !m.triangles.empty();
  for (const auto& [key, n] : directed) {
    const uint64_t back = (key << 32) | (key >> 32);
    const auto it = directed.find(back);
    const int reverse = it == directed.end() ? 0 : it->second;
    if (n != 1 || reverse != 1) s.closed = false;
    if ((key >> 32) < (key & 0xffffffffu) || reverse == 0) ++s.edges;  // once per undirected edge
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
