#pragma once
// One cell of marching cubes as the case inspector shows it: its eight corner values, its case, the triangles the
// case table gives and where their corners cross the iso value.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/volume/volume.h"

namespace vislab::surface {

struct CubeCell {
  glm::ivec3 cell{0};             // corner 0's voxel; corner i is cell + (i & 1, (i >> 1) & 1, (i >> 2) & 1)
  std::array<float, 8> values{};  // the corners' voxel values
  int config = 0;                 // the case: bit i set where corner i is at or above the iso value
  std::vector<std::array<uint8_t, 3>> edges;     // each triangle's edges (marching_cubes.h numbers them)
  std::vector<std::array<glm::vec3, 3>> points;  // its corners in the cell's unit cube, at the linear crossings
  int ambiguousFaces = 0;  // faces whose diagonal corners are alike and unlike the other diagonal's (decided apart)
};

// The cell of v whose corner 0 is the voxel `cell` (clamped so that the cell lies inside v), at iso value `iso`, as
// marchingCubes meshes it. False where v has fewer than 2 voxels along an axis.
bool cubeCell(const volume::Volume& v, glm::ivec3 cell, float iso, CubeCell& out);

}  // namespace vislab::surface
