#include "vislab/surface/mesh_filters.h"

#include <algorithm>
#include <numeric>

#include <tbb/parallel_for.h>

namespace vislab::surface {

namespace {
// Each vertex's neighbours (the other ends of its edges, once each) as compressed rows.
struct Neighbours {
  std::vector<uint32_t> start, list;
};

Neighbours neighboursOf(const Mesh& m) {
  std::vector<std::vector<uint32_t>> adj(m.vertices.size());
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      adj[t[size_t(k)]].push_back(t[size_t((k + 1) % 3)]), adj[t[size_t((k + 1) % 3)]].push_back(t[size_t(k)]);
  Neighbours n;
  n.start.assign(m.vertices.size() + 1, 0);
  for (size_t i = 0; i < adj.size(); ++i) {
    std::sort(adj[i].begin(), adj[i].end());
    adj[i].erase(std::unique(adj[i].begin(), adj[i].end()), adj[i].end());
    n.start[i + 1] = n.start[i] + static_cast<uint32_t>(adj[i].size());
  }
  n.list.reserve(n.start.back());
  for (const auto& a : adj) n.list.insert(n.list.end(), a.begin(), a.end());
  return n;
}

// One step of p_i += f (mean of the neighbours - p_i), from `in` into `out`.
void step(const Neighbours& n, const MeshArray<glm::vec3>& in, MeshArray<glm::vec3>& out, float f) {
  tbb::parallel_for(size_t{0}, in.size(), [&](size_t i) {
    const uint32_t b = n.start[i], e = n.start[i + 1];
    if (b == e) {
      out[i] = in[i];
      return;
    }
    glm::vec3 mean(0.0f);
    for (uint32_t k = b; k < e; ++k) mean += in[n.list[k]];
    mean /= static_cast<float>(e - b);
    out[i] = in[i] + f * (mean - in[i]);
  });
}
}  // namespace

void faceWeightedNormals(Mesh& m) {
  m.normals.assign(m.vertices.size(), glm::vec3(0.0f));
  for (const auto& t : m.triangles) {
    const glm::vec3 n = glm::cross(m.vertices[t[1]] - m.vertices[t[0]], m.vertices[t[2]] - m.vertices[t[0]]);
    for (uint32_t v : t) m.normals[v] += n;  // |n| is twice the area: area-weighted
  }
  for (auto& n : m.normals) {
    const float len = glm::length(n);
    n = len > 0.0f ? n / len : glm::vec3(0.0f);
  }
}

Mesh taubinSmooth(const Mesh& m, int iterations, float lambda, float mu) {
  Mesh out = m;
  if (iterations <= 0 || m.triangles.empty()) return out;
  const Neighbours n = neighboursOf(m);
  MeshArray<glm::vec3> other(m.vertices.size());
  for (int i = 0; i < iterations; ++i) {
    step(n, out.vertices, other, lambda);
    step(n, other, out.vertices, mu);
  }
  if (!m.normals.empty()) faceWeightedNormals(out);
  return out;
}

Mesh largestComponent(const Mesh& m) {
  // Union-find over the vertices, each triangle joining its three.
  std::vector<uint32_t> parent(m.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& t : m.triangles) {
    const uint32_t a = find(t[0]), b = find(t[1]), c = find(t[2]);
    parent[b] = a;
    parent[find(c)] = a;
  }
  std::vector<size_t> count(m.vertices.size(), 0);
  for (const auto& t : m.triangles) ++count[find(t[0])];
  if (m.triangles.empty()) return m;
  const auto best = static_cast<uint32_t>(std::max_element(count.begin(), count.end()) - count.begin());
  Mesh out;
  std::vector<int64_t> index(m.vertices.size(), -1);
  for (size_t v = 0; v < m.vertices.size(); ++v)
    if (find(static_cast<uint32_t>(v)) == best) {
      index[v] = static_cast<int64_t>(out.vertices.size());
      out.vertices.push_back(m.vertices[v]);
      if (!m.normals.empty()) out.normals.push_back(m.normals[v]);
    }
  for (const auto& t : m.triangles)
    if (find(t[0]) == best)
      out.triangles.push_back({uint32_t(index[t[0]]), uint32_t(index[t[1]]), uint32_t(index[t[2]])});
  return out;
}

}  // namespace vislab::surface
