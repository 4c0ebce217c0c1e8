#include "vislab/glsl/cubemap.h"

#include <algorithm>
#include <filesystem>

#include "vislab/util/error.h"

namespace vislab::glsl {

namespace fs = std::filesystem;

glm::mat3 cubeFaceBasis(int face) {
  // Columns: the direction's change with sc = 2s - 1, with tc = 2t - 1, and the face's axis (major axis).
  using V = glm::vec3;
  switch (face) {
    case 0:
      return {V(0, 0, -1), V(0, -1, 0), V(1, 0, 0)};  // +x: sc = -rz, tc = -ry
    case 1:
      return {V(0, 0, 1), V(0, -1, 0), V(-1, 0, 0)};  // -x: sc = rz, tc = -ry
    case 2:
      return {V(1, 0, 0), V(0, 0, 1), V(0, 1, 0)};  // +y: sc = rx, tc = rz
    case 3:
      return {V(1, 0, 0), V(0, 0, -1), V(0, -1, 0)};  // -y: sc = rx, tc = -rz
    case 4:
      return {V(1, 0, 0), V(0, -1, 0), V(0, 0, 1)};  // +z: sc = rx, tc = -ry
    default:
      return {V(-1, 0, 0), V(0, -1, 0), V(0, 0, -1)};  // -z: sc = -rx, tc = -ry
  }
}

glm::vec3 cubeFaceDirection(int face, float s, float t) {
  return cubeFaceBasis(face) * glm::vec3(2.0f * s - 1.0f, 2.0f * t - 1.0f, 1.0f);
}

namespace {
// The n x n square at (col, row) (in squares) of img, turned by 180 degrees when asked.
io::Image square(const io::Image& img, int n, int col, int row, bool turn) {
  io::Image f;
  f.width = f.height = n;
  f.rgba.resize(static_cast<size_t>(n) * n * 4);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int sx = turn ? n - 1 - x : x, sy = turn ? n - 1 - y : y;
      const size_t from = (static_cast<size_t>(row * n + sy) * img.width + col * n + sx) * 4;
      std::copy_n(&img.rgba[from], 4, &f.rgba[(static_cast<size_t>(y) * n + x) * 4]);
    }
  return f;
}
}  // namespace

CubeFaces cubeFacesOfCross(const io::Image& img, const std::string& name) {
  CubeFaces faces;
  const int w = img.width, h = img.height;
  if (w > 0 && w == h) {
    faces.fill(img);
    return faces;
  }
  // Squares (col, row) of +x, -x, +y, -y, +z, -z.
  static constexpr int kHorizontal[kCubeFaces][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  static constexpr int kVertical[kCubeFaces][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {1, 3}};
  const bool horizontal = w > 0 && w % 4 == 0 && h * 4 == w * 3, vertical = h > 0 && h % 4 == 0 && w * 4 == h * 3;
  if (!horizontal && !vertical)
    throw Error(name, std::to_string(w) + " x " + std::to_string(h) +
                          " is not a cubemap cross (4 x 3 or 3 x 4 squares) nor a square face");
  const int n = horizontal ? w / 4 : w / 3;
  for (int f = 0; f < kCubeFaces; ++f) {
    const int* at = horizontal ? kHorizontal[f] : kVertical[f];
    faces[f] = square(img, n, at[0], at[1], vertical && f == 5);
  }
  return faces;
}

namespace {
// The file of `stem` (any extension) in folder, or "".
std::string withStem(const fs::path& folder, const std::string& stem) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.is_regular_file() && e.path().stem() == stem) return e.path().string();
  return {};
}
}  // namespace

std::array<std::string, kCubeFaces> cubeFaceFiles(const std::string& path) {
  std::array<std::string, kCubeFaces> files{};
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    static constexpr const char* kStems[3][kCubeFaces] = {{"px", "nx", "py", "ny", "pz", "nz"},
                                                          {"posx", "negx", "posy", "negy", "posz", "negz"},
                                                          {"right", "left", "top", "bottom", "front", "back"}};
    for (const auto& stems : kStems) {
      for (int f = 0; f < kCubeFaces; ++f) files[f] = withStem(path, stems[f]);
      if (std::all_of(files.begin(), files.end(), [](const std::string& s) { return !s.empty(); })) return files;
    }
    throw Error(path,
                "a cubemap folder needs six pictures: px nx py ny pz nz, posx negx .., or right left top "
                "bottom front back");
  }
  const fs::path p(path);
  files[0] = path;
  for (int f = 1; f < kCubeFaces; ++f) {
    const fs::path sibling = p.parent_path() / (p.stem().string() + "_" + std::to_string(f) + p.extension().string());
    if (!fs::exists(sibling, ec)) return {};
    files[f] = sibling.string();
  }
  return files;
}

}  // namespace vislab::glsl
