// libFuzzer target for the volume and mesh readers: the input is written to a file with the extension the environment
// names (VISLAB_FUZZ_EXT=.nrrd: `fuzz_make_seeds --formats` lists them) and read with vislab::io::readVolume, the path
// users take, and opened as a series (io/volume_series.h) as the lab and the subcommands open every path.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <variant>

#include "vislab/io/mesh_io.h"
#include "vislab/io/volume_io.h"
#include "vislab/io/volume_series.h"
#include "vislab/util/error.h"
#include "vislab/volume/volume.h"

namespace {
std::string extension() {
  const char* e = std::getenv("VISLAB_FUZZ_EXT");
  if (!e || !*e) {
    std::fprintf(stderr, "error: VISLAB_FUZZ_EXT: not set (the extension of the format to fuzz, e.g. .nrrd)\n");
    std::exit(2);
  }
  return e;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  extension();  // refused before the first input, not reported as its crash
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/vislab_fuzz_" + std::to_string(getpid()) + extension();
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  if (vislab::io::isMeshFile(path)) {  // a mesh reader must name only vertices it has, normals one a vertex or none
    try {
      const auto m = vislab::io::readMesh(path);
      for (const auto& t : m.triangles)
        for (uint32_t i : t)
          if (i >= m.vertices.size()) __builtin_trap();
      if (!m.normals.empty() && m.normals.size() != m.vertices.size()) __builtin_trap();
    } catch (const vislab::Error&) {
    }
    return 0;
  }
  try {
    const auto v = vislab::io::readVolume(path);
    // A reader must never lie about its size: the floats, or the native voxels and their padding.
    const size_t held = std::visit(
        [&](const auto& n) -> size_t {
          if constexpr (std::is_same_v<std::decay_t<decltype(n)>, std::monostate>)
            return v.data.size();
          else
            return n.size() - vislab::volume::kNativePadding;
        },
        v.native);
    if (v.voxelCount() != held) __builtin_trap();
  } catch (const vislab::Error&) {
  }
  // As a series too (a 4D NIfTI or NRRD header's frames): its last frame, held to the first one's shape.
  try {
    const auto s = vislab::io::openSeries(path);
    if (s.size() > 1) {
      const auto first = vislab::io::readFrame(s, 0);
      vislab::io::readFrame(s, s.size() - 1, nullptr, {}, &first);
    }
  } catch (const vislab::Error&) {
  }
  return 0;
}
