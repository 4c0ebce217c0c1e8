#include "vislab/surface/mesh_filters.h"

#include <meshoptimizer.h>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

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

namespace {
// The edges (of the triangles in idx, 3 a triangle) not shared by exactly two triangles running opposite ways: 0 for
// a closed, oriented mesh; a border's edges otherwise.
size_t faultyEdges(const std::vector<unsigned>& idx) {
  std::vector<uint64_t> e(idx.size());
  for (size_t t = 0; t < idx.size(); t += 3)
    for (size_t k = 0; k < 3; ++k) e[t + k] = uint64_t{idx[t + k]} << 32 | idx[t + (k + 1) % 3];
  std::sort(e.begin(), e.end());
  std::vector<uint64_t> faulty;  // as undirected edges (lower corner first)
  for (size_t i = 0; i < e.size(); ++i) {
    const uint64_t twin = e[i] << 32 | e[i] >> 32;
    const auto [lo, hi] = std::equal_range(e.begin(), e.end(), twin);
    if ((i > 0 && e[i - 1] == e[i]) || (i + 1 < e.size() && e[i + 1] == e[i]) || hi - lo != 1)
      faulty.push_back(std::min(e[i], twin));
  }
  std::sort(faulty.begin(), faulty.end());
  return static_cast<size_t>(std::unique(faulty.begin(), faulty.end()) - faulty.begin());
}

// Drops the pairs of triangles on the same three corners (the fin an edge collapse leaves where two faces fold).
void dropFins(std::vector<unsigned>& idx) {
  std::vector<std::pair<std::array<unsigned, 3>, size_t>> keys(idx.size() / 3);
  for (size_t t = 0; t < keys.size(); ++t) {
    std::array<unsigned, 3> k = {idx[3 * t], idx[3 * t + 1], idx[3 * t + 2]};
    std::sort(k.begin(), k.end());
    keys[t] = {k, t};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<char> drop(keys.size(), 0);
  for (size_t i = 0; i + 1 < keys.size(); ++i)
    if (keys[i].first == keys[i + 1].first) drop[keys[i].second] = drop[keys[i + 1].second] = 1;
  size_t w = 0;
  for (size_t t = 0; t < keys.size(); ++t)
    if (!drop[t])
      for (size_t k = 0; k < 3; ++k) idx[w++] = idx[3 * t + k];
  idx.resize(w);
}

// The triangles idx of m's vertices as a mesh of the vertices they use, in m's order; normals the faces' mean.
Mesh compacted(const Mesh& m, const std::vector<unsigned>& idx) {
  std::vector<int64_t> index(m.vertices.size(), -1);
  for (const unsigned v : idx) index[v] = 0;
  Mesh r;
  for (size_t v = 0; v < m.vertices.size(); ++v)
    if (index[v] >= 0) {
      index[v] = static_cast<int64_t>(r.vertices.size());
      r.vertices.push_back(m.vertices[v]);
    }
  r.triangles.resize(idx.size() / 3);
  for (size_t t = 0; t < r.triangles.size(); ++t)
    for (size_t k = 0; k < 3; ++k) r.triangles[t][k] = static_cast<uint32_t>(index[idx[3 * t + k]]);
  if (!m.normals.empty()) faceWeightedNormals(r);
  return r;
}
}  // namespace

namespace {
using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// Garland and Heckbert's quadrics (OpenMesh's module), noting the largest root-mean-square distance of a collapse's
// vertex to the planes its quadric sums (its error over the count of those planes, which merge as the quadrics do).
class ModQuadricNoted : public OpenMesh::Decimater::ModQuadricT<OMesh> {
 public:
  using Base = OpenMesh::Decimater::ModQuadricT<OMesh>;
  explicit ModQuadricNoted(OMesh& m) : Base(m) { m.add_property(planes_); }
  ~ModQuadricNoted() override { Base::mesh().remove_property(planes_); }
  void initialize() override {
    Base::initialize();
    for (const auto v : Base::mesh().vertices()) Base::mesh().property(planes_, v) = Base::mesh().valence(v);
  }
  void preprocess_collapse(const CollapseInfo& ci) override {
    const double n = Base::mesh().property(planes_, ci.v0) + Base::mesh().property(planes_, ci.v1);
    worst = std::max(worst, static_cast<double>(Base::collapse_priority(ci)) / std::max(n, 1.0));  // before merging
    Base::mesh().property(planes_, ci.v1) += Base::mesh().property(planes_, ci.v0);
    Base::preprocess_collapse(ci);
  }
  double worst = 0.0;

 private:
  OpenMesh::VPropHandleT<double> planes_;
};

// m as OpenMesh's half-edge mesh, vertex i as m's vertex i; the triangles it cannot hold as a manifold (an edge of
// more than two, a vertex of two fans) are left out and their corners locked: they come back unchanged.
OMesh toOpenMesh(const Mesh& m, std::vector<std::array<uint32_t, 3>>& refused) {
  OMesh om;
  om.request_vertex_status(), om.request_edge_status(), om.request_face_status();
  om.request_face_normals();  // what the normal-flipping module compares
  for (const auto& p : m.vertices) om.add_vertex(OMesh::Point(p.x, p.y, p.z));
  for (const auto& t : m.triangles) {
    const OMesh::VertexHandle a(static_cast<int>(t[0])), b(static_cast<int>(t[1])), c(static_cast<int>(t[2]));
    if (!om.add_face(a, b, c).is_valid()) refused.push_back(t);
  }
  for (const auto& t : refused)
    for (const uint32_t v : t) om.status(OMesh::VertexHandle(static_cast<int>(v))).set_locked(true);
  om.update_face_normals();
  return om;
}

// OpenMesh's collapses down to `goal` triangles of m (whose faulty edges number `faults`): the triangles left on m's
// vertices moved (OpenMesh keeps the vertex handles until its garbage collection); error as decimate's.
std::vector<unsigned> linkedCollapses(const Mesh& m, size_t goal, size_t faults, Mesh& moved, double& error) {
  std::vector<std::array<uint32_t, 3>> refused;
  OMesh om = toOpenMesh(m, refused);
  if (faults > 0)  // a border stays where it is
    for (const auto v : om.vertices())
      if (om.is_boundary(v)) om.status(v).set_locked(true);
  // Edge collapses in the order of the quadric error they add, each one only where OpenMesh's is_collapse_ok allows it
  // (the link condition: the surface stays a closed manifold) and no face flips over, until `keep` of the triangles
  // are left (fewer collapses where none is allowed).
  OpenMesh::Decimater::DecimaterT<OMesh> dec(om);
  OpenMesh::Decimater::ModHandleT<ModQuadricNoted> quadric;
  OpenMesh::Decimater::ModNormalFlippingT<OMesh>::Handle flipping;
  dec.add(quadric);
  dec.add(flipping);
  dec.initialize();
  dec.decimate_to_faces(0, goal > refused.size() ? goal - refused.size() : 1);
  error = std::sqrt(dec.module(quadric).worst);
  std::vector<unsigned> out;
  out.reserve(3 * om.n_faces());
  for (const auto f : om.faces())
    if (!om.status(f).deleted())
      for (const auto v : om.fv_range(f)) out.push_back(static_cast<unsigned>(v.idx()));
  for (const auto& t : refused) out.insert(out.end(), t.begin(), t.end());
  moved = m;
  for (const auto v : om.vertices()) {
    const auto& p = om.point(v);
    moved.vertices[static_cast<size_t>(v.idx())] = {p[0], p[1], p[2]};
  }
  return out;
}
}  // namespace

Mesh decimate(const Mesh& m, double keep, double* error, size_t* opened) {
  if (error) *error = 0.0;
  if (opened) *opened = 0;
  if (keep >= 1.0 || m.triangles.empty()) return m;
  std::vector<unsigned> in(3 * m.triangles.size());
  for (size_t t = 0; t < m.triangles.size(); ++t)
    for (size_t k = 0; k < 3; ++k) in[3 * t + k] = m.triangles[t][k];
  const size_t goal = std::max<size_t>(1, static_cast<size_t>(std::llround(keep * double(m.triangles.size()))));
  const size_t faults = faultyEdges(in);
  // First meshoptimizer's collapses (fast; they keep the topology of most collapses but check no link condition), a
  // target error of 1 (the mesh's whole extent: the count decides where it stops), a border locked.
  std::vector<unsigned> out(in.size());
  float relative = 0.0f;
  out.resize(meshopt_simplify(out.data(), in.data(), in.size(), &m.vertices[0].x, m.vertices.size(), sizeof(glm::vec3),
                              3 * goal, 1.0f, faults > 0 ? meshopt_SimplifyLockBorder : 0, &relative));
  dropFins(out);
  size_t now = faultyEdges(out);
  if (now <= faults) {
    if (error) *error = relative * meshopt_simplifyScale(&m.vertices[0].x, m.vertices.size(), sizeof(glm::vec3));
    return compacted(m, out);
  }
  // Where they opened the surface (a thin part folded), OpenMesh's, each collapse under the link condition.
  Mesh moved;
  double e = 0.0;
  out = linkedCollapses(m, goal, faults, moved, e);
  if (error) *error = e;
  now = faultyEdges(out);
  if (opened) *opened = now > faults ? now - faults : 0;
  return compacted(moved, out);
}

std::string decimateProblem(double keep) {
  return keep > 0.0 && keep <= 1.0 ? "" : "the fraction of triangles to keep must be in (0, 1], e.g. 0.1";
}

}  // namespace vislab::surface
