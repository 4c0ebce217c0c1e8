#include "vislab/surface/cube_cell.h"

#include <algorithm>

#include "vislab/surface/marching_cubes.h"

namespace vislab::surface {

namespace {
glm::vec3 cornerAt(int c) {
  return {static_cast<float>(c & 1), static_cast<float>((c >> 1) & 1), static_cast<float>((c >> 2) & 1)};
}

// Faces with both diagonals' corners alike among themselves and unlike each other: the ambiguous face.
int ambiguousFaces(int config) {
  int n = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      std::array<bool, 4> in{};  // the face's corners in the order (0, 0), (1, 0), (0, 1), (1, 1) of its two axes
      int k = 0;
      for (int c = 0; c < 8; ++c)
        if (((c >> axis) & 1) == side) in[size_t(k++)] = (config >> c) & 1;
      n += in[0] == in[3] && in[1] == in[2] && in[0] != in[1];
    }
  return n;
}
}  // namespace

bool cubeCell(const volume::Volume& v, glm::ivec3 cell, float iso, CubeCell& out) {
  if (glm::any(glm::lessThan(v.dims, glm::ivec3(2)))) return false;
  out = CubeCell{};
  out.cell = glm::clamp(cell, glm::ivec3(0), v.dims - 2);
  for (int c = 0; c < 8; ++c) {
    const glm::ivec3 p = out.cell + glm::ivec3(cornerAt(c));
    out.values[size_t(c)] = v.at(p.x, p.y, p.z);
    if (out.values[size_t(c)] >= iso) out.config |= 1 << c;
  }
  out.edges = cubeCase(out.config);
  for (const auto& tri : out.edges) {
    std::array<glm::vec3, 3> pts{};
    for (int k = 0; k < 3; ++k) {  // the linear crossing, as marchingCubes places the vertex
      const auto [a, b] = edgeCorners(tri[size_t(k)]);
      const float va = out.values[size_t(a)], vb = out.values[size_t(b)];
      float t = (iso - va) / (vb - va);
      if (!(t >= 0.0f && t <= 1.0f)) t = 0.5f;
      pts[size_t(k)] = cornerAt(a) + t * (cornerAt(b) - cornerAt(a));
    }
    out.points.push_back(pts);
  }
  out.ambiguousFaces = ambiguousFaces(out.config);
  return true;
}

}  // namespace vislab::surface
