#pragma once
// A triangle mesh in world coordinates (an iso-surface, a mesh file): welded vertices, optional per-vertex normals,
// counter-clockwise triangles seen from outside; and what is measured on it.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/util/default_init_allocator.h"

namespace vislab::surface {

// Arrays that resize without zeroing (the extraction writes every element).
template <typename T>
using MeshArray = std::vector<T, util::DefaultInitAllocator<T>>;

struct Mesh {
  MeshArray<glm::vec3> vertices;
  MeshArray<glm::vec3> normals;  // one per vertex, unit, pointing out; empty: none
  MeshArray<std::array<uint32_t, 3>> triangles;

  bool empty() const { return triangles.empty(); }
};

// What a mesh measures: the area (sum of |e1 x e2| / 2), the enclosed volume (divergence theorem, sum of
// p0 . (p1 x p2) / 6: positive where the triangles face out), V - E + F, and whether it is closed (every edge in
// exactly two triangles, once in each direction: watertight and consistently oriented).
struct MeshStats {
  size_t vertices = 0, edges = 0, triangles = 0;
  double area = 0.0, volume = 0.0;
  long long euler = 0;
  bool closed = false;
  glm::vec3 lo{0.0f}, hi{0.0f};  // the bounding box
};
MeshStats measure(const Mesh& m);

// Per-face normals instead of the vertices': every triangle gets its own three vertices (flat shading, STL).
Mesh withFaceNormals(const Mesh& m);

}  // namespace vislab::surface
