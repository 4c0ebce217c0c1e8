// libFuzzer target for the volume readers: the input is written to a file with the extension the environment names
// (VISLAB_FUZZ_EXT=.nrrd: `fuzz_make_seeds --formats` lists them) and read with vislab::io::readVolume, the path
// users take.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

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
  try {
    const auto v = vislab::io::readVolume(path);
    if (v.voxelCount() != v.data.size()) __builtin_trap();  // a reader must never lie about its size
  } catch (const vislab::Error&) {
  }
  return 0;
}
