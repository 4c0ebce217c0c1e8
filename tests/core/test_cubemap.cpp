// ShaderToy's cube maps: face directions against shadertoy.com's corner table and OpenGL's face selection, the
// cross layouts split into their faces, and the six files found.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "vislab/glsl/cubemap.h"
#include "vislab/util/error.h"

namespace g = vislab::glsl;

namespace {
void checkVec(glm::vec3 a, glm::vec3 b) {
  CHECK(a.x == doctest::Approx(b.x));
  CHECK(a.y == doctest::Approx(b.y));
  CHECK(a.z == doctest::Approx(b.z));
}

// OpenGL's face selection for a direction (the specification's table, written out): the face and its (s, t).
int selectFace(glm::vec3 r, float& s, float& t) {
  const glm::vec3 a = glm::abs(r);
  float sc = 0, tc = 0, ma = 0;
  int face = 0;
  if (a.x >= a.y && a.x >= a.z) {
    face = r.x > 0 ? 0 : 1, sc = r.x > 0 ? -r.z : r.z, tc = -r.y, ma = a.x;
  } else if (a.y >= a.z) {
    face = r.y > 0 ? 2 : 3, sc = r.x, tc = r.y > 0 ? r.z : -r.z, ma = a.y;
  } else {
    face = r.z > 0 ? 4 : 5, sc = r.z > 0 ? r.x : -r.x, tc = -r.y, ma = a.z;
  }
  s = 0.5f * (sc / ma + 1.0f);
  t = 0.5f * (tc / ma + 1.0f);
  return face;
}
}  // namespace

TEST_CASE("cube face directions: shadertoy.com's corners (first texel, end of the first row, last row)") {
  // shadertoy.com draws face f with rd = mix(mix(A, B, u), mix(D, C, u), v) from these corners (+x .. -z).
  const glm::vec3 corners[6][4] = {
      {{1, 1, 1}, {1, 1, -1}, {1, -1, -1}, {1, -1, 1}}, {{-1, 1, -1}, {-1, 1, 1}, {-1, -1, 1}, {-1, -1, -1}},
      {{-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}}, {{-1, -1, 1}, {1, -1, 1}, {1, -1, -1}, {-1, -1, -1}},
      {{-1, 1, 1}, {1, 1, 1}, {1, -1, 1}, {-1, -1, 1}}, {{1, 1, -1}, {-1, 1, -1}, {-1, -1, -1}, {1, -1, -1}}};
  for (int f = 0; f < 6; ++f) {
    CAPTURE(f);
    checkVec(g::cubeFaceDirection(f, 0, 0), corners[f][0]);
    checkVec(g::cubeFaceDirection(f, 1, 0), corners[f][1]);
    checkVec(g::cubeFaceDirection(f, 1, 1), corners[f][2]);
    checkVec(g::cubeFaceDirection(f, 0, 1), corners[f][3]);
    checkVec(g::cubeFaceDirection(f, 0.5f, 0.5f), glm::vec3(g::cubeFaceBasis(f)[2]));
  }
  checkVec(g::cubeFaceDirection(0, 0.5f, 0.5f), {1, 0, 0});
  checkVec(g::cubeFaceDirection(5, 0.5f, 0.5f), {0, 0, -1});
}

TEST_CASE("cube face directions: a lookup along the direction of a texel finds that texel") {
  for (int f = 0; f < 6; ++f)
    for (float s : {0.1f, 0.37f, 0.5f, 0.9f})
      for (float t : {0.05f, 0.5f, 0.77f}) {
        float s2 = 0, t2 = 0;
        CHECK(selectFace(g::cubeFaceDirection(f, s, t), s2, t2) == f);
        CHECK(s2 == doctest::Approx(s));
        CHECK(t2 == doctest::Approx(t));
      }
}

namespace {
// A picture of w x h squares of n pixels, each square filled with 10 * col + row (red) and the pixel's place in
// it (green: x, blue: y), so every face's place and turn can be read back.
vislab::io::Image grid(int cols, int rows, int n) {
  vislab::io::Image img;
  img.width = cols * n;
  img.height = rows * n;
  img.rgba.resize(static_cast<size_t>(img.width) * img.height * 4);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      uint8_t* p = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
      p[0] = static_cast<uint8_t>(10 * (x / n) + y / n), p[1] = static_cast<uint8_t>(x % n);
      p[2] = static_cast<uint8_t>(y % n), p[3] = 255;
    }
  return img;
}
const uint8_t* at(const vislab::io::Image& f, int x, int y) {
  return &f.rgba[(static_cast<size_t>(y) * f.width + x) * 4];
}
}  // namespace

TEST_CASE("cubemap crosses: horizontal and vertical layouts give each face from its square") {
  const auto h = g::cubeFacesOfCross(grid(4, 3, 4), "h.png");
  // +x at (2, 1), -x (0, 1), +y (1, 0), -y (1, 2), +z (1, 1), -z (3, 1).
  const int hx[6] = {21, 1, 10, 12, 11, 31};
  for (int f = 0; f < 6; ++f) {
    CAPTURE(f);
    REQUIRE(h[f].width == 4);
    CHECK(at(h[f], 0, 0)[0] == hx[f]);
    CHECK(at(h[f], 3, 1)[1] == 3);  // not turned: x and y as in the file
    CHECK(at(h[f], 3, 1)[2] == 1);
  }
  const auto v = g::cubeFacesOfCross(grid(3, 4, 4), "v.png");
  const int vx[6] = {21, 1, 10, 12, 11, 13};
  for (int f = 0; f < 6; ++f) CHECK(at(v[f], 1, 1)[0] == vx[f]);
  // The vertical cross's -z is upside down (its first texel is the square's last pixel).
  CHECK(at(v[5], 0, 0)[1] == 3);
  CHECK(at(v[5], 0, 0)[2] == 3);
  CHECK(at(v[4], 0, 0)[1] == 0);
  // A square picture is every face; other shapes are refused with the size.
  const auto sq = g::cubeFacesOfCross(grid(1, 1, 8), "s.png");
  CHECK(sq[5].width == 8);
  CHECK_THROWS_WITH_AS(g::cubeFacesOfCross(grid(2, 1, 8), "x.png"), doctest::Contains("16 x 8 is not a cubemap cross"),
                       vislab::Error);
}

TEST_CASE("cubemap files: shadertoy.com's name_1 .. name_5, folders of px .. nz, else one picture") {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / "vislab_cubemap_files";
  fs::remove_all(d);
  fs::create_directories(d / "sky");
  auto touch = [](const fs::path& p) { std::ofstream(p) << "x"; };
  touch(d / "cube.jpg");
  for (int i = 1; i < 6; ++i) touch(d / ("cube_" + std::to_string(i) + ".jpg"));
  const auto six = g::cubeFaceFiles((d / "cube.jpg").string());
  CHECK(six[0] == (d / "cube.jpg").string());
  CHECK(six[5] == (d / "cube_5.jpg").string());
  touch(d / "cross.png");
  CHECK(g::cubeFaceFiles((d / "cross.png").string())[0].empty());
  for (const char* n : {"posx", "negx", "posy", "negy", "posz"}) touch(d / "sky" / (std::string(n) + ".png"));
  CHECK_THROWS_WITH_AS(g::cubeFaceFiles((d / "sky").string()), doctest::Contains("needs six pictures"), vislab::Error);
  touch(d / "sky" / "negz.png");
  const auto folder = g::cubeFaceFiles((d / "sky").string());
  CHECK(folder[1] == (d / "sky" / "negx.png").string());
  CHECK(folder[5] == (d / "sky" / "negz.png").string());
  fs::remove_all(d);
}
