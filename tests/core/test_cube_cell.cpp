// The marching cubes case inspector's cell (surface::cubeCell): corners, case, triangles and crossings by hand, and
// the same vertices as marchingCubes meshes on that cell.
#include <doctest/doctest.h>

#include <algorithm>
#include <set>
#include <tuple>

#include "vislab/surface/cube_cell.h"
#include "vislab/surface/marching_cubes.h"

namespace s = vislab::surface;
namespace vol = vislab::volume;

namespace {
// A 2 x 2 x 2 volume from its corners' values, corner i = x + 2y + 4z.
vol::Volume cube(std::array<float, 8> c) {
  return vol::makeVolume({2, 2, 2}, [&](int x, int y, int z) { return c[size_t(x + 2 * y + 4 * z)]; });
}

template <class Points>
std::set<std::tuple<float, float, float>> pointSet(const Points& ps) {
  std::set<std::tuple<float, float, float>> out;
  for (const auto& p : ps) out.insert({p.x, p.y, p.z});
  return out;
}
}  // namespace

TEST_CASE("case inspector: one corner above the value, the crossings at t = (iso - va) / (vb - va)") {
  s::CubeCell c;
  REQUIRE(s::cubeCell(cube({3, 1, 1, 1, 1, 1, 1, 1}), {0, 0, 0}, 2.5f, c));
  CHECK(c.values[0] == 3.0f);
  CHECK(c.values[7] == 1.0f);
  CHECK(c.config == 1);
  REQUIRE(c.edges.size() == 1);
  std::array<uint8_t, 3> e = c.edges[0];
  std::sort(e.begin(), e.end());
  CHECK(e == std::array<uint8_t, 3>{0, 4, 8});  // corner 0's edges along x, y and z
  // t = (2.5 - 3) / (1 - 3) = 0.25 along each.
  const std::vector<glm::vec3> pts(c.points[0].begin(), c.points[0].end());
  CHECK(pointSet(pts) == pointSet(std::vector<glm::vec3>{{0.25f, 0, 0}, {0, 0.25f, 0}, {0, 0, 0.25f}}));
  CHECK(c.ambiguousFaces == 0);
  // All below and all above: no triangle.
  REQUIRE(s::cubeCell(cube({0, 0, 0, 0, 0, 0, 0, 0}), {0, 0, 0}, 0.5f, c));
  CHECK((c.config == 0 && c.edges.empty()));
  REQUIRE(s::cubeCell(cube({1, 1, 1, 1, 1, 1, 1, 1}), {0, 0, 0}, 0.5f, c));
  CHECK((c.config == 255 && c.edges.empty()));
}

TEST_CASE("case inspector: an ambiguous face keeps its corners above the value apart") {
  // Corners 0 and 3 (the face z = 0's diagonal) above: case 9, that face ambiguous, two separate triangles.
  s::CubeCell c;
  REQUIRE(s::cubeCell(cube({1, 0, 0, 1, 0, 0, 0, 0}), {0, 0, 0}, 0.5f, c));
  CHECK(c.config == 9);
  CHECK(c.ambiguousFaces == 1);
  CHECK(c.edges.size() == 2);
  // Corners 0 and 7 (the cube's diagonal): no face ambiguous (each face holds one of them alone).
  REQUIRE(s::cubeCell(cube({1, 0, 0, 0, 0, 0, 0, 1}), {0, 0, 0}, 0.5f, c));
  CHECK(c.ambiguousFaces == 0);
  CHECK(c.edges.size() == 2);
}

TEST_CASE("case inspector: the cell's crossings are the vertices marching cubes puts there") {
  const std::array<float, 8> values = {0.9f, 0.1f, 0.7f, 0.2f, 0.3f, 0.8f, 0.05f, 0.6f};
  const vol::Volume v = cube(values);
  for (const float iso : {0.15f, 0.4f, 0.5f, 0.75f}) {
    CAPTURE(iso);
    s::CubeCell c;
    REQUIRE(s::cubeCell(v, {3, -1, 7}, iso, c));  // clamped to the one cell
    CHECK(c.cell == glm::ivec3(0));
    const s::Mesh m = s::marchingCubes(v, iso, s::Normals::None);
    CHECK(c.edges.size() == m.triangles.size());
    std::vector<glm::vec3> mine;
    for (const auto& t : c.points) mine.insert(mine.end(), t.begin(), t.end());
    const auto a = pointSet(mine), b = pointSet(m.vertices);
    REQUIRE(a.size() == b.size());
    auto it = b.begin();
    for (const auto& p : a) {  // equal within rounding of the world transform
      CHECK(std::get<0>(p) == doctest::Approx(std::get<0>(*it)).epsilon(1e-5));
      CHECK(std::get<1>(p) == doctest::Approx(std::get<1>(*it)).epsilon(1e-5));
      CHECK(std::get<2>(p) == doctest::Approx(std::get<2>(*it)).epsilon(1e-5));
      ++it;
    }
  }
  s::CubeCell c;
  CHECK_FALSE(s::cubeCell(vol::makeVolume({1, 4, 4}, [](int, int, int) { return 0.0f; }), {0, 0, 0}, 0.5f, c));
}
