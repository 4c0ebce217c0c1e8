#include "vislab/surface/marching_cubes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>
#include <type_traits>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <atomic>

#include "vislab/util/error.h"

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

// A case's triangles in a fixed array (at most 12 vertices in loops: at most 10 triangles), for the cell loop.
struct FlatCase {
  int count = 0;
  std::array<std::array<uint8_t, 3>, 10> t{};
};
const FlatCase& flatCase(int config);

// Per point of a plane: whether it is inside (value >= iso), and the vertex numbers of its edges along +x, +y, +z
// (valid where that edge is crossed).
struct Flags {
  std::vector<uint8_t> in;
  std::vector<uint8_t> rows;  // per row: 0 all outside, 1 all inside, 2 both (uniform rows are skipped)
};
struct Plane {
  Flags f;
  std::vector<uint32_t> x, y, z;
};

// The extraction over voxels of type T (the file's own, or float).
template <typename T>
struct Extraction {
  const T* d;
  glm::ivec3 n;
  float iso;
  bool withNormals;
  glm::mat4 toWorld;
  glm::mat3 normalMatrix;  // index-space gradients into world directions (the inverse transpose)
  bool mirrored;           // the affine's determinant is negative (a flipped axis, as LPS files read as RAS)
  const std::atomic<bool>* cancel = nullptr;  // set: the tasks stop, the extraction throws "cancelled"

  bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
  void throwIfCancelled() const {
    if (cancelled()) throw Error("iso-surface", "cancelled");
  }

  size_t plane() const { return size_t(n.x) * n.y; }
  float at(int x, int y, int z) const { return static_cast<float>(d[(size_t(z) * n.y + y) * n.x + x]); }
  // Plane k's inside flags and row states, a row at a time (v >= iso; integers as v >= ceil(iso), in T's lanes).
  void flags(int k, Flags& f) const {
    f.in.resize(plane());
    f.rows.resize(size_t(n.y));
    for (int y = 0; y < n.y; ++y) {
      const T* p = d + size_t(k) * plane() + size_t(y) * n.x;
      uint8_t* r = f.in.data() + size_t(y) * n.x;
      const int nx = n.x;  // locals: the byte stores could alias the members, and keep them from the registers
      if constexpr (std::is_integral_v<T>) {
        const T thr = threshold();
        for (int x = 0; x < nx; ++x) r[x] = p[x] >= thr;
      } else {
        const float level = iso;
        for (int x = 0; x < nx; ++x) r[x] = p[x] >= level;
      }
      uint8_t any = 0, all = 1;
      for (int x = 0; x < nx; ++x) any |= r[x], all &= r[x];
      f.rows[size_t(y)] = all ? 1 : any ? 2 : 0;
    }
  }
  // The smallest integer at or above iso, within T (above T's range: no voxel is inside, so the largest + 1 would
  // be wanted: iso is within the volume's range here, so ceil(iso) <= its maximum).
  T threshold() const {
    const double t = std::ceil(double(iso));
    return T(std::clamp(t, double(std::numeric_limits<T>::lowest()), double(std::numeric_limits<T>::max())));
  }
  // Row y's edges that start in plane `in` cannot be crossed: it, the next row and the row above are alike.
  bool quietRow(const Flags& in, const Flags* up, int y) const {
    const uint8_t s = in.rows[size_t(y)];
    return s != 2 && (y + 1 == n.y || in.rows[size_t(y) + 1] == s) && (!up || up->rows[size_t(y)] == s);
  }
  // How many edges that start in a plane (flags `in`, the next plane's `up`; null for the last) are crossed: what
  // edges() numbers, counted without a branch.
  uint64_t crossings(const Flags& f, const Flags* upFlags) const {
    uint64_t c = 0;
    const size_t nx = size_t(n.x);
    const std::vector<uint8_t>* up = upFlags ? &upFlags->in : nullptr;
    for (int y = 0; y < n.y; ++y) {
      if (quietRow(f, upFlags, y)) continue;
      const uint8_t* r = f.in.data() + size_t(y) * nx;
      unsigned row = 0;
      for (size_t i = 0; i + 1 < nx; ++i) row += r[i] ^ r[i + 1];
      if (y + 1 < n.y)
        for (size_t i = 0; i < nx; ++i) row += r[i] ^ r[i + nx];
      if (up)
        for (size_t i = 0, o = size_t(y) * nx; i < nx; ++i) row += r[i] ^ (*up)[o + i];
      c += row;
    }
    return c;
  }
  // The crossed edges that start in plane k (flags `in`, the next plane's `up`; null for the last), in their order:
  // y, then x, and at each point its x, y, z edge. Numbered from `first` into ids and written into mesh where given.
  uint32_t edges(int k, const Flags& f, const Flags* upFlags, uint64_t first, Plane* ids, Mesh* mesh) const {
    auto c = static_cast<uint32_t>(first);
    const std::vector<uint8_t>& in = f.in;
    const std::vector<uint8_t>* up = upFlags ? &upFlags->in : nullptr;
    for (int y = 0; y < n.y; ++y) {
      if (quietRow(f, upFlags, y)) continue;
      for (int x = 0; x < n.x; ++x) {
        const size_t p = size_t(y) * n.x + x;
        const uint8_t f = in[p];
        if (x + 1 < n.x && in[p + 1] != f) mark(ids ? &ids->x[p] : nullptr, mesh, {x, y, k}, {x + 1, y, k}, c++);
        if (y + 1 < n.y && in[p + size_t(n.x)] != f)
          mark(ids ? &ids->y[p] : nullptr, mesh, {x, y, k}, {x, y + 1, k}, c++);
        if (up && (*up)[p] != f) mark(ids ? &ids->z[p] : nullptr, mesh, {x, y, k}, {x, y, k + 1}, c++);
      }
    }
    return c - static_cast<uint32_t>(first);
  }
  void mark(uint32_t* id, Mesh* mesh, glm::ivec3 a, glm::ivec3 b, uint32_t i) const {
    if (id) *id = i;
    if (mesh) write(a, b, i, *mesh);
  }
  // Central differences in index space, one-sided at the faces.
  glm::vec3 gradient(glm::ivec3 q) const {
    glm::vec3 g;
    for (int axis = 0; axis < 3; ++axis) {
      glm::ivec3 lo = q, hi = q;
      lo[axis] = std::max(0, lo[axis] - 1);
      hi[axis] = std::min(n[axis] - 1, hi[axis] + 1);
      g[axis] = (at(hi.x, hi.y, hi.z) - at(lo.x, lo.y, lo.z)) / static_cast<float>(std::max(1, hi[axis] - lo[axis]));
    }
    return g;
  }
  // The vertex where the edge a-b crosses iso (linear), and its normal.
  void write(glm::ivec3 a, glm::ivec3 b, uint32_t i, Mesh& m) const {
    const float va = at(a.x, a.y, a.z), vb = at(b.x, b.y, b.z);
    float t = (iso - va) / (vb - va);
    if (!(t >= 0.0f && t <= 1.0f)) t = 0.5f;  // a NaN end
    const glm::vec3 p = glm::vec3(a) + t * glm::vec3(b - a);
    m.vertices[i] = glm::vec3(toWorld * glm::vec4(p, 1.0f));
    if (!withNormals) return;
    const glm::vec3 g = normalMatrix * ((1.0f - t) * gradient(a) + t * gradient(b));
    const float len = glm::length(g);
    m.normals[i] = len > 0.0f ? -g / len : glm::vec3(0.0f);  // out of the inside: towards lower values
  }
  // The triangles of layer k's cells (between planes lo and hi).
  void cells(const Plane& lo, const Plane& hi, std::vector<std::array<uint32_t, 3>>& out) const {
    const size_t nx = size_t(n.x);
    for (int y = 0; y + 1 < n.y; ++y) {
      const uint8_t r = lo.f.rows[size_t(y)];
      if (r != 2 && lo.f.rows[size_t(y) + 1] == r && hi.f.rows[size_t(y)] == r && hi.f.rows[size_t(y) + 1] == r)
        continue;
      for (int x = 0; x + 1 < n.x; ++x) {
        const size_t p = size_t(y) * nx + x, q = p + nx;
        const int config = lo.f.in[p] | lo.f.in[p + 1] << 1 | lo.f.in[q] << 2 | lo.f.in[q + 1] << 3 | hi.f.in[p] << 4 |
                           hi.f.in[p + 1] << 5 | hi.f.in[q] << 6 | hi.f.in[q + 1] << 7;
        if (config == 0 || config == 255) continue;
        const std::array<uint32_t, 12> e = {lo.x[p], lo.x[q],     hi.x[p], hi.x[q],     lo.y[p], lo.y[p + 1],
                                            hi.y[p], hi.y[p + 1], lo.z[p], lo.z[p + 1], lo.z[q], lo.z[q + 1]};
        const FlatCase& c = flatCase(config);
        const int b = mirrored ? 2 : 1;  // a mirroring affine turns the winding over: turn it back
        for (int i = 0; i < c.count; ++i) out.push_back({e[c.t[i][0]], e[c.t[i][b]], e[c.t[i][3 - b]]});
      }
    }
  }
};

// Layers per task: each task carries its planes from one layer to the next (the numbers come from the counts, so the
// split changes nothing in the mesh).
constexpr int kLayersPerTask = 8;

template <typename T>
Mesh extract(const Extraction<T>& x) {
  Mesh mesh;
  const int nz = x.n.z;
  // Count each plane's crossings, number them plane after plane, then write the vertices and each layer's cells.
  std::vector<uint64_t> count(size_t(nz) + 1, 0);
  const int planeTasks = (nz + kLayersPerTask - 1) / kLayersPerTask;
  tbb::enumerable_thread_specific<std::pair<Flags, Flags>> countFlags;
  tbb::parallel_for(0, planeTasks, [&](int task) {
    if (x.cancelled()) return;
    auto& [in, up] = countFlags.local();  // kept from task to task: no fresh pages to clear
    const int k0 = task * kLayersPerTask, k1 = std::min(nz, k0 + kLayersPerTask);
    x.flags(k0, in);
    for (int k = k0; k < k1; ++k) {
      if (k + 1 < nz) x.flags(k + 1, up);
      count[size_t(k) + 1] = x.crossings(in, k + 1 < nz ? &up : nullptr);
      std::swap(in, up);
    }
  });
  x.throwIfCancelled();
  std::partial_sum(count.begin(), count.end(), count.begin());
  if (count.back() >= (uint64_t{1} << 31))
    throw Error("iso-surface", std::to_string(count.back()) + " vertices: more than a mesh holds (2^31)");
  mesh.vertices.resize(count.back());
  if (x.withNormals) mesh.normals.resize(mesh.vertices.size());
  const int tasks = (nz - 1 + kLayersPerTask - 1) / kLayersPerTask;
  std::vector<std::vector<std::array<uint32_t, 3>>> parts(static_cast<size_t>(tasks));
  tbb::enumerable_thread_specific<std::tuple<Plane, Plane, Flags>> planes;
  tbb::parallel_for(0, tasks, [&](int task) {
    if (x.cancelled()) return;
    const int k0 = task * kLayersPerTask, k1 = std::min(nz - 1, k0 + kLayersPerTask);
    auto& [lo, hi, above] = planes.local();                        // kept from task to task
    auto ready = [&](Plane& pl, int k, Flags* next, bool write) {  // ids (and vertices) of plane k
      pl.x.resize(x.plane()), pl.y.resize(x.plane()), pl.z.resize(x.plane());
      if (next && k + 1 < nz) x.flags(k + 1, *next);
      x.edges(k, pl.f, k + 1 < nz ? next : nullptr, count[size_t(k)], &pl, write ? &mesh : nullptr);
    };
    x.flags(k0, lo.f);
    ready(lo, k0, &hi.f, true);
    for (int k = k0; k < k1; ++k) {
      ready(hi, k + 1, &above, k + 1 < k1 || k + 1 == nz - 1);  // the next task writes plane k1 (but the last)
      x.cells(lo, hi, parts[size_t(task)]);
      std::swap(lo, hi);
      std::swap(hi.f, above);  // plane k + 2's flags, for the next layer's upper plane
    }
  });
  x.throwIfCancelled();
  // The tasks' triangles in task order, copied in parallel to their offsets.
  std::vector<size_t> at(parts.size() + 1, 0);
  for (size_t i = 0; i < parts.size(); ++i) at[i + 1] = at[i] + parts[i].size();
  mesh.triangles.resize(at.back());
  tbb::parallel_for(size_t{0}, parts.size(), [&](size_t i) {
    std::copy(parts[i].begin(), parts[i].end(), mesh.triangles.begin() + static_cast<std::ptrdiff_t>(at[i]));
  });
  return mesh;
}
}  // namespace

namespace {
const FlatCase& flatCase(int config) {
  static const std::array<FlatCase, 256> flat = [] {
    std::array<FlatCase, 256> f{};
    for (int c = 0; c < 256; ++c) {
      const auto& tris = cubeCase(c);
      f[size_t(c)].count = static_cast<int>(std::min(tris.size(), f[size_t(c)].t.size()));  // at most 10, tested
      std::copy_n(tris.begin(), f[size_t(c)].count, f[size_t(c)].t.begin());
    }
    return f;
  }();
  return flat[size_t(config)];
}
}  // namespace

const std::vector<std::array<uint8_t, 3>>& cubeCase(int config) {
  static const auto table = buildTable();
  return table[size_t(config & 255)];
}

std::array<int, 2> edgeCorners(int e) {
  return kEdges[size_t(std::clamp(e, 0, 11))];
}

Mesh marchingCubes(const volume::Volume& v, float iso, Normals normals, const std::atomic<bool>* cancel) {
  const glm::ivec3 d = v.dims;
  if (v.empty() || d.x < 2 || d.y < 2 || d.z < 2 || !(iso >= v.minValue && iso <= v.maxValue)) return {};
  const glm::dmat4 toWorld = v.geometry.indexToWorld();
  const auto normalMatrix = glm::mat3(glm::transpose(glm::inverse(glm::dmat3(toWorld))));
  return volume::visitVoxels(v, [&](const auto* voxels) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(voxels)>>;
    return extract(Extraction<T>{voxels, d, iso, normals == Normals::Gradient, glm::mat4(toWorld), normalMatrix,
                                 glm::determinant(glm::dmat3(toWorld)) < 0.0, cancel});
  });
}

}  // namespace vislab::surface
