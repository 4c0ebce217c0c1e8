#pragma once
// Paths the user gives on the command line or in a file field are relative to the working directory; the lab's own
// files (shaders/...) are found under its source folder. One rule for both, in one place.
#include <filesystem>
#include <string>

namespace vislab::app {

// p made absolute where it names something in the working directory; otherwise as it is (an absolute path, or one
// of the lab's own files such as shaders/shadertoy/lighting.glsl, resolved against the lab's folder later).
inline std::string userPath(const std::string& p) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (p.empty() || fs::path(p).is_absolute() || !fs::exists(p, ec)) return p;
  const fs::path abs = fs::absolute(p, ec);
  return ec ? p : abs.lexically_normal().string();
}

}  // namespace vislab::app
