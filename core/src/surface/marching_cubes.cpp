#include "vislab/surface/marching_cubes.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace vislab::surface {

namespace {
constexpr std::array<std::array<int, 2>, 12> kEdges = {
    {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

glm::vec3 cornerPosition(int c) {
  return {static_cast<float>(c & 1), static_cast<float>((c >> 1) & 1), static_cast<float>((c >> 2) & 1)};
}

int edgeBetween(int a, int b) {
  for (int e = 0; e < 12; ++e)
    if ((kEdges[e][0] == a && kEdges[e][1] == b) || (kEdges[e][0] == b && kEdges[e][1] == a)) return e;
  return -1;
}

// The six faces' corners in counter-clockwise order seen from outside the cube (their polygon's normal points out).
std::array<std::array<int, 4>, 6> faceCycles() {
  std::array<std::array<int, 4>, 6> faces{};
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2, side = f % 2;
    glm::vec3 n(0.0f);
    n[axis] = side ? 1.0f : -1.0f;
    std::array<int, 4> c{};
    int k = 0;
    for (int i = 0; i < 8; ++i)
      if (((i >> axis) & 1) == side) c[size_t(k++)] = i;
    const glm::vec3 centre =
        0.25f * (cornerPosition(c[0]) + cornerPosition(c[1]) + cornerPosition(c[2]) + cornerPosition(c[3]));
    glm::vec3 u(0.0f);
    u[(axis + 1) % 3] = 1.0f;
    const glm::vec3 w = glm::cross(n, u);  // u x w = n
    auto angle = [&](int i) {
      const glm::vec3 d = cornerPosition(i) - centre;
      return std::atan2(glm::dot(d, w), glm::dot(d, u));
    };
    std::sort(c.begin(), c.end(), [&](int a, int b) { return angle(a) < angle(b); });
    faces[size_t(f)] = c;
  }
  return faces;
}

// Whether edges a and b lie on one face of the cube (they share a corner, or are opposite edges of a face).
bool shareFace(int a, int b) {
  const glm::vec3 ma = 0.5f * (cornerPosition(kEdges[a][0]) + cornerPosition(kEdges[a][1]));
  const glm::vec3 mb = 0.5f * (cornerPosition(kEdges[b][0]) + cornerPosition(kEdges[b][1]));
  for (int axis = 0; axis < 3; ++axis)
    if ((ma[axis] == 0.0f || ma[axis] == 1.0f) && ma[axis] == mb[axis]) return true;
  return false;
}

// The loop vertex to fan from: one whose chords (to the vertices not next to it) leave every cube face, so that no
// triangle edge lies in a face where the neighbouring cell has its own (a loop that crosses an ambiguous face twice
// would otherwise lay a chord across it). The first such vertex; 0 where there is none.
size_t fanApex(const std::vector<int>& loop) {
  const size_t n = loop.size();
  for (size_t j = 0; j < n; ++j) {
    bool ok = true;
    for (size_t i = 2; i + 1 < n && ok; ++i) ok = !shareFace(loop[j], loop[(j + i) % n]);
    if (ok) return j;
  }
  return 0;
}

// One case: on each face, for each run of inside corners (walking counter-clockwise, an ambiguous face's two inside
// corners being two runs: kept apart), a segment from the edge where the walk leaves the run to the edge where it
// entered, the run on its left; the segments chain into loops around the cube, each fanned into triangles.
std::vector<std::array<uint8_t, 3>> buildCase(int config, const std::array<std::array<int, 4>, 6>& faces) {
  std::array<int, 12> next;
  next.fill(-1);
  for (const auto& c : faces) {
    auto in = [&](int k) { return ((config >> c[size_t((k + 4) % 4)]) & 1) != 0; };
    for (int k = 0; k < 4; ++k) {
      if (in(k) || !in(k + 1)) continue;  // the run entered on the edge (k, k + 1)
      int m = k + 1;
      while (in(m + 1)) ++m;  // the run's last corner: left on the edge (m, m + 1)
      const int entry = edgeBetween(c[size_t(k % 4)], c[size_t((k + 1) % 4)]);
      const int exit = edgeBetween(c[size_t(m % 4)], c[size_t((m + 1) % 4)]);
      next[size_t(exit)] = entry;
    }
  }
  std::vector<std::array<uint8_t, 3>> triangles;
  std::array<bool, 12> used{};
  for (int start = 0; start < 12; ++start) {
    if (next[size_t(start)] < 0 || used[size_t(start)]) continue;
    std::vector<int> loop;
    for (int e = start; !used[size_t(e)]; e = next[size_t(e)]) {
      used[size_t(e)] = true;
      loop.push_back(e);
    }
    const size_t apex = fanApex(loop);
    const size_t n = loop.size();
    for (size_t i = 1; i + 1 < n; ++i)
      triangles.push_back({uint8_t(loop[apex]), uint8_t(loop[(apex + i) % n]), uint8_t(loop[(apex + i + 1) % n])});
  }
  return triangles;
}

// The 256 cases, turned so that the single-corner case faces away from its corner (from the inside).
std::vector<std::vector<std::array<uint8_t, 3>>> buildTable() {
  const auto faces = faceCycles();
  std::vector<std::vector<std::array<uint8_t, 3>>> table(256);
  for (int c = 0; c < 256; ++c) table[size_t(c)] = buildCase(c, faces);
  auto mid = [](int e) { return 0.5f * (cornerPosition(kEdges[e][0]) + cornerPosition(kEdges[e][1])); };
  const auto& t = table[1][0];
  const glm::vec3 n = glm::cross(mid(t[1]) - mid(t[0]), mid(t[2]) - mid(t[0]));
  if (glm::dot(n, glm::vec3(1.0f)) < 0.0f)
    for (auto& cs : table)
      for (auto& tri : cs) std::swap(tri[1], tri[2]);
  return table;
}

// Voxels as floats, whichever way they are held.
struct Field {
  const volume::Volume& v;
  glm::ivec3 d;
  float at(int x, int y, int z) const { return v.at(x, y, z); }
  // Central differences in index space, one-sided at the faces.
  glm::vec3 gradient(int x, int y, int z) const {
    auto diff = [&](int axis) {
      glm::ivec3 lo(x, y, z), hi(x, y, z);
      lo[axis] = std::max(0, lo[axis] - 1);
      hi[axis] = std::min(d[axis] - 1, hi[axis] + 1);
      const float h = static_cast<float>(hi[axis] - lo[axis]);
      return h > 0.0f ? (at(hi.x, hi.y, hi.z) - at(lo.x, lo.y, lo.z)) / h : 0.0f;
    };
    return {diff(0), diff(1), diff(2)};
  }
};

// Per point of a plane: the vertex numbers of its edges along +x, +y and +z (-1: not crossed).
struct PlaneIds {
  std::vector<int64_t> x, y, z;
};

// The crossed edges that start in plane k, in their order (y, then x; at each point its x, y, z edge), numbered
// from `first`; where `mesh` is given, their vertices written there.
struct PlaneScan {
  const Field& f;
  float iso;
  bool withNormals;
  glm::dmat4 toWorld;
  glm::mat3 normalMatrix;  // index-space gradients into world directions (the inverse transpose)

  bool inside(int x, int y, int z) const { return f.at(x, y, z) >= iso; }
  // Crossings of plane k: counted, numbered into ids, and written into mesh (each as asked).
  int64_t scan(int k, int64_t first, PlaneIds* ids, Mesh* mesh) const {
    const glm::ivec3 d = f.d;
    const size_t plane = size_t(d.x) * d.y;
    if (ids) ids->x.assign(plane, -1), ids->y.assign(plane, -1), ids->z.assign(plane, -1);
    int64_t n = first;
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        const bool here = inside(x, y, k);
        const size_t p = size_t(y) * d.x + x;
        const glm::ivec3 to[3] = {{x + 1, y, k}, {x, y + 1, k}, {x, y, k + 1}};
        for (int a = 0; a < 3; ++a) {
          const glm::ivec3 b = to[a];
          if (b[a] >= d[a] || inside(b.x, b.y, b.z) == here) continue;
          if (ids) (a == 0 ? ids->x : a == 1 ? ids->y : ids->z)[p] = n;
          if (mesh) write(glm::ivec3(x, y, k), b, size_t(n), *mesh);
          ++n;
        }
      }
    return n - first;
  }
  // The vertex where the edge a-b crosses iso (linear), and its normal.
  void write(glm::ivec3 a, glm::ivec3 b, size_t i, Mesh& m) const {
    const float va = f.at(a.x, a.y, a.z), vb = f.at(b.x, b.y, b.z);
    float t = (iso - va) / (vb - va);
    if (!(t >= 0.0f && t <= 1.0f)) t = 0.5f;  // a NaN end
    const glm::dvec3 p = glm::dvec3(a) + double(t) * glm::dvec3(b - a);
    m.vertices[i] = glm::vec3(glm::dvec3(toWorld * glm::dvec4(p, 1.0)));
    if (!withNormals) return;
    const glm::vec3 g = normalMatrix * ((1.0f - t) * f.gradient(a.x, a.y, a.z) + t * f.gradient(b.x, b.y, b.z));
    const float len = glm::length(g);
    m.normals[i] = len > 0.0f ? -g / len : glm::vec3(0.0f);  // out of the inside: towards lower values
  }
};

// Edge e of the cell at (x, y) between planes k (lo) and k + 1 (hi): its vertex number.
int64_t cellEdge(int e, int x, int y, int nx, const PlaneIds& lo, const PlaneIds& hi) {
  const size_t p = size_t(y) * nx + x, py = p + size_t(nx);
  switch (e) {
    case 0:
      return lo.x[p];
    case 1:
      return lo.x[py];
    case 2:
      return hi.x[p];
    case 3:
      return hi.x[py];
    case 4:
      return lo.y[p];
    case 5:
      return lo.y[p + 1];
    case 6:
      return hi.y[p];
    case 7:
      return hi.y[p + 1];
    case 8:
      return lo.z[p];
    case 9:
      return lo.z[p + 1];
    case 10:
      return lo.z[py];
    default:
      return lo.z[py + 1];
  }
}
}  // namespace

const std::vector<std::array<uint8_t, 3>>& cubeCase(int config) {
  static const auto table = buildTable();
  return table[size_t(config & 255)];
}

std::array<int, 2> edgeCorners(int e) {
  return kEdges[size_t(std::clamp(e, 0, 11))];
}

Mesh marchingCubes(const volume::Volume& v, float iso, Normals normals) {
  Mesh mesh;
  const glm::ivec3 d = v.dims;
  if (v.empty() || d.x < 2 || d.y < 2 || d.z < 2 || !(iso >= v.minValue && iso <= v.maxValue)) return mesh;
  const Field f{v, d};
  const glm::dmat4 toWorld = v.geometry.indexToWorld();
  const PlaneScan scan{f, iso, normals == Normals::Gradient, toWorld,
                       glm::mat3(glm::transpose(glm::inverse(glm::dmat3(toWorld))))};
  // Count each plane's crossings, number them plane after plane, then write the vertices and each layer's cells.
  std::vector<int64_t> count(size_t(d.z) + 1, 0);
  tbb::parallel_for(0, d.z, [&](int k) { count[size_t(k) + 1] = scan.scan(k, 0, nullptr, nullptr); });
  std::partial_sum(count.begin(), count.end(), count.begin());
  mesh.vertices.resize(size_t(count.back()));
  if (scan.withNormals) mesh.normals.resize(mesh.vertices.size());
  std::vector<std::vector<std::array<uint32_t, 3>>> layers(size_t(d.z - 1));
  tbb::enumerable_thread_specific<std::pair<PlaneIds, PlaneIds>> planes;
  tbb::parallel_for(0, d.z - 1, [&](int k) {
    auto& [lo, hi] = planes.local();
    scan.scan(k, count[size_t(k)], &lo, &mesh);
    scan.scan(k + 1, count[size_t(k) + 1], &hi, k + 1 == d.z - 1 ? &mesh : nullptr);  // the last plane's own
    auto& out = layers[size_t(k)];
    for (int y = 0; y + 1 < d.y; ++y)
      for (int x = 0; x + 1 < d.x; ++x) {
        int config = 0;
        for (int c = 0; c < 8; ++c) config |= scan.inside(x + (c & 1), y + ((c >> 1) & 1), k + (c >> 2)) << c;
        for (const auto& t : cubeCase(config))
          out.push_back({uint32_t(cellEdge(t[0], x, y, d.x, lo, hi)), uint32_t(cellEdge(t[1], x, y, d.x, lo, hi)),
                         uint32_t(cellEdge(t[2], x, y, d.x, lo, hi))});
      }
  });
  for (auto& l : layers) mesh.triangles.insert(mesh.triangles.end(), l.begin(), l.end());
  return mesh;
}

}  // namespace vislab::surface
