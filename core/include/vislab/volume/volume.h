#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/util/default_init_allocator.h"
#include "vislab/volume/geometry.h"

namespace vislab::volume {

template <typename T>
using VoxelVector = std::vector<T, util::DefaultInitAllocator<T>>;  // resize does not zero
// Voxels held in their file's 8- or 16-bit integer type: voxelCount values, then kNativePadding zeros, so that a
// 32-bit gather at the last voxel stays inside (the CPU ray packets read a voxel and its +x neighbour at once).
using NativeVoxels = std::variant<std::monostate, VoxelVector<uint8_t>, VoxelVector<int8_t>, VoxelVector<uint16_t>,
                                  VoxelVector<int16_t>>;
constexpr size_t kNativePadding = 4;

// A scalar volume: voxels at integer coordinates (x, y, z), x fastest in memory, as float32 (`data`) or in their
// file's 8- or 16-bit integer type (`native`, half or a quarter of the bytes; values() reads either as float). The
// box is [0, dims - 1] in index space; `geometry` places it in the world (spacing, direction, origin).
struct Volume {
  // What the samplers read first, together (dims, voxels, range), then the rest.
  glm::ivec3 dims{0};               // voxels along x, y, z
  VoxelVector<float> data;          // float32 voxels, dims.x * dims.y * dims.z values; empty where `native` holds them
  NativeVoxels native;              // or the voxels in their file's integer type (std::monostate: they are in `data`)
  std::string type = "float32";     // the type the voxels had in their file (uint8, int16, ...)
  float minValue = 0.0f;            // smallest voxel
  float maxValue = 0.0f;            // largest voxel
  Geometry geometry;                // index to world
  std::string arrayName;            // the file's array that was read, where the format names arrays
  std::vector<std::string> arrays;  // every scalar array of the file (to pick another: ReadOptions::array)
  std::string arrayKind = "array";  // what `arrays` lists: "array" (.vtk) or "series" (DICOM series UIDs)
  std::vector<std::string> warnings;  // what the reader changed or left out (a resampled grid, a 4D file's frame)

  size_t index(int x, int y, int z) const { return (static_cast<size_t>(z) * dims.y + y) * dims.x + x; }
  bool isNative() const { return native.index() != 0; }
  // Voxel i as float, whichever way it is held (visitVoxels, below).
  float value(size_t i) const;
  float at(int x, int y, int z) const { return value(index(x, y, z)); }
  // Writes a float32 volume's voxel (readers and generators: native voxels are not written in place).
  float& set(int x, int y, int z) { return data[index(x, y, z)]; }
  size_t voxelCount() const { return static_cast<size_t>(dims.x) * dims.y * dims.z; }
  bool empty() const { return data.empty() && !isNative(); }
  size_t bytesPerVoxel() const;  // 4 for float32, else the native type's size
  uint64_t voxelBytes() const;   // the bytes the voxels take as held, padding included
};

// Recomputes minValue/maxValue (NaN voxels ignored).
void updateRange(Volume& v);

// f(const T* voxels) with the voxels' own type (float, uint8_t, int8_t, uint16_t or int16_t): for loops over every
// voxel, which then read them without a switch per voxel.
template <typename F>
decltype(auto) visitVoxels(const Volume& v, F&& f) {
  switch (v.native.index()) {
    case 1:
      return f(std::get<1>(v.native).data());
    case 2:
      return f(std::get<2>(v.native).data());
    case 3:
      return f(std::get<3>(v.native).data());
    case 4:
      return f(std::get<4>(v.native).data());
  }
  return f(v.data.data());
}

inline float Volume::value(size_t i) const {
  return visitVoxels(*this, [i](const auto* d) { return static_cast<float>(d[i]); });
}

// The voxels as float32 (a copy; native voxels converted exactly), for what reads floats only (writers, the GPU
// texture, the GPU's skip bound).
VoxelVector<float> floatVoxels(const Volume& v);
// v with float32 voxels: v itself where they are, else a copy of everything else with the voxels converted.
Volume withFloatVoxels(const Volume& v);
// Turns native voxels into float32 ones in place (a reader's rescale slope, say); float32 volumes stay as they are.
void toFloatStorage(Volume& v);
// Volumes of fewer voxels are rendered from float32 voxels: at most 64 MiB, and castRay's scalar modes (iso-surfaces,
// MIDA, the slicer, the 2D TF) read floats a fifth to a quarter faster than 8-bit integers (the MRI head's
// iso-surface 90 against 115 ms). Larger volumes keep their type: there memory is what counts, and the ray packets
// gather 16-bit voxels as fast as floats.
constexpr size_t kFloatBelowVoxels = size_t{1} << 24;
// toFloatStorage where v has fewer than kFloatBelowVoxels voxels (the CLI's render and the lab, after reading).
void floatWhereSmall(Volume& v);
// Whether floatWhereSmall turns v's voxels into float32 (native voxels, fewer than kFloatBelowVoxels): the rule a
// caller that keeps v as it is (the Python module's array) and renders a float copy follows too.
bool floatsWhenSmall(const Volume& v);

// A volume of the given size filled with f(x, y, z) evaluated at every voxel.
template <typename F>
Volume makeVolume(glm::ivec3 dims, F f) {
  Volume v;
  v.dims = dims;
  v.data.resize(v.voxelCount());
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) v.set(x, y, z) = f(x, y, z);
  updateRange(v);
  return v;
}

}  // namespace vislab::volume
