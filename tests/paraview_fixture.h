#pragma once
// What the ParaView hand-off's tests share: a scratch folder, a volume whose voxel is its index, a text search.
#include <filesystem>
#include <string>

#include "vislab/volume/volume.h"

namespace vislab::test {

inline std::string tmpPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "vislab_paraview_tests";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}
// A 5 x 4 x 10 volume whose voxel is its linear index; spacing 1 x 2 x 0.5, origin (10, 20, 30).
inline vislab::volume::Volume indexVolume() {
  vislab::volume::Volume v;
  v.dims = {5, 4, 10};
  v.data.resize(200);
  for (size_t i = 0; i < v.data.size(); ++i) v.data[i] = static_cast<float>(i);
  v.geometry.spacing = {1.0, 2.0, 0.5};
  v.geometry.origin = {10.0, 20.0, 30.0};
  vislab::volume::updateRange(v);
  return v;
}
inline bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace vislab::test
