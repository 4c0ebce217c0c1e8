// libFuzzer target for the volume readers: the input is written to a file with the extension chosen at
// build time (VISLAB_FUZZ_EXT) and read with vislab::io::readVolume, the path users take.
#include <unistd.h>

#include <cstdio>
#include <string>

#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/vislab_fuzz_" + std::to_string(getpid()) + VISLAB_FUZZ_EXT;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const auto v = vislab::io::readVolume(path);
    if (v.voxelCount() != v.data.size()) __builtin_trap();  // a reader must never lie about its size
  } catch (const vislab::Error&) {
  }
  return 0;
}
