#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/util/default_init_allocator.h"
#include "vislab/volume/geometry.h"

namespace vislab::volume {

// A scalar volume: float32 voxels at integer coordinates (x, y, z), x fastest in memory. The box is
// [0, dims - 1] in index space; `geometry` places it in the world (spacing, direction, origin).
struct Volume {
  // What the samplers read first, together (dims, voxels, range), then the rest.
  glm::ivec3 dims{0};                                          // voxels along x, y, z
  std::vector<float, util::DefaultInitAllocator<float>> data;  // dims.x * dims.y * dims.z values (resize does not zero)
  std::string type = "float32";       // the type the voxels had in their file (uint8, int16, ...)
  float minValue = 0.0f;              // smallest voxel
  float maxValue = 0.0f;              // largest voxel
  Geometry geometry;                  // index to world
  std::string arrayName;              // the file's array that was read, where the format names arrays
  std::vector<std::string> arrays;    // every scalar array of the file (to pick another: ReadOptions::array)
  std::string arrayKind = "array";    // what `arrays` lists: "array" (.vtk) or "series" (DICOM series UIDs)
  std::vector<std::string> warnings;  // what the reader changed or left out (a resampled grid, a 4D file's frame)

  size_t index(int x, int y, int z) const { return (static_cast<size_t>(z) * dims.y + y) * dims.x + x; }
  float at(int x, int y, int z) const { return data[index(x, y, z)]; }
  float& at(int x, int y, int z) { return data[index(x, y, z)]; }
  size_t voxelCount() const { return static_cast<size_t>(dims.x) * dims.y * dims.z; }
  bool empty() const { return data.empty(); }
  // Voxel value or 0 outside the volume.
  float atOrZero(int x, int y, int z) const {
    if (x < 0 || y < 0 || z < 0 || x >= dims.x || y >= dims.y || z >= dims.z) return 0.0f;
    return at(x, y, z);
  }
};

// Recomputes minValue/maxValue (NaN voxels ignored).
void updateRange(Volume& v);

// A volume of the given size filled with f(x, y, z) evaluated at every voxel.
template <typename F>
Volume makeVolume(glm::ivec3 dims, F f) {
  Volume v;
  v.dims = dims;
  v.data.resize(v.voxelCount());
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) v.at(x, y, z) = f(x, y, z);
  updateRange(v);
  return v;
}

}  // namespace vislab::volume
