#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <tuple>
#include <vector>

#include "vislab/heightfield/heightfield.h"
#include "vislab/render/orbit_camera.h"

namespace hf = vislab::heightfield;
using vislab::field::ScalarGrid;

TEST_CASE("heightfield: a plane's normal is constant and analytic (interior vertices)") {
  // h = 0.5 x + 0.25 y; with scale 2 the surface z = x + 0.5 y has normal (-1, -0.5, 1) / 1.5.
  ScalarGrid h(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) h.at(x, y) = 0.5f * x + 0.25f * y;
  std::vector<hf::Vertex> v;
  hf::buildVertices(h, {}, 2.0f, v);
  REQUIRE(v.size() == 64);
  const auto& c = v[3 * 8 + 4];
  CHECK(c.nx == doctest::Approx(-1.0 / 1.5));
  CHECK(c.ny == doctest::Approx(-0.5 / 1.5));
  CHECK(c.nz == doctest::Approx(1.0 / 1.5));
  CHECK(c.z == doctest::Approx(2.0 * (0.5 * 4 + 0.25 * 3)));
  CHECK(c.dx == doctest::Approx(0.5));
  CHECK(c.dy == doctest::Approx(0.25));
  CHECK(c.value == doctest::Approx(h.at(4, 3)));  // no colour field: the height colours itself
}

TEST_CASE("heightfield: a paraboloid's central-difference gradient is exact") {
  // h = x^2 + 3 y^2: central differences of a quadratic are exact: dh/dx = 2x, dh/dy = 6y.
  ScalarGrid h(10, 10);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) h.at(x, y) = static_cast<float>(x * x + 3 * y * y);
  const auto g = hf::centralGradient(h);
  for (int y = 1; y < 9; ++y)
    for (int x = 1; x < 9; ++x) {
      CHECK(g.dx.at(x, y) == doctest::Approx(2.0 * x));
      CHECK(g.dy.at(x, y) == doctest::Approx(6.0 * y));
    }
  // Periodic at the border: dh/dx at x = 0 is (h(1) - h(9)) / 2 = (1 - 81) / 2.
  CHECK(g.dx.at(0, 2) == doctest::Approx(-40.0));
  std::vector<hf::Vertex> v;
  ScalarGrid colour(10, 10, 7.0f);
  hf::buildVertices(h, colour, 1.0f, v);
  CHECK(v[55].value == 7.0f);
}

TEST_CASE("heightfield: indices and bilinear lifting") {
  const auto idx = hf::gridIndices(3, 2);
  REQUIRE(idx.size() == 12);
  CHECK(idx[0] == 0);
  CHECK(idx[2] == 4);
  ScalarGrid h(2, 2);
  h.data = {0, 1, 2, 3};
  CHECK(hf::bilinear(h, 0.5f, 0.5f) == doctest::Approx(1.5));
  CHECK(hf::bilinear(h, 9.0f, -3.0f) == doctest::Approx(1.0));  // clamped to the grid
}

TEST_CASE("heightfield: banded indices are the same triangles, in bands, with a padded stride") {
  // Every cell's two triangles exactly once, with the row-major order's winding, whatever the band.
  for (auto [w, h, band] : {std::tuple{5, 4, 2}, std::tuple{7, 3, 16}, std::tuple{2, 2, 1}, std::tuple{9, 5, 3}}) {
    const int stride = w + 3;
    const auto idx = hf::gridIndicesBanded(w, h, stride, band);
    REQUIRE(idx.size() == static_cast<size_t>((w - 1) * (h - 1) * 6));
    std::set<std::vector<unsigned>> banded, plain;
    for (size_t i = 0; i < idx.size(); i += 3) banded.insert({idx[i], idx[i + 1], idx[i + 2]});
    const auto ref = hf::gridIndices(w, h);
    auto restride = [&](unsigned k) { return k / w * stride + k % w; };
    for (size_t i = 0; i < ref.size(); i += 3)
      plain.insert({restride(ref[i]), restride(ref[i + 1]), restride(ref[i + 2])});
    CHECK(banded == plain);
  }
  // The first band is walked up all its rows before the second starts: cells (0..1, y) for every y, then x = 2.
  const auto idx = hf::gridIndicesBanded(5, 4, 5, 2);
  CHECK(idx[0] == 0);
  CHECK(idx[6] == 1);
  CHECK(idx[12] == 5);  // the next row of the band
  CHECK(idx[36] == 2);  // after 3 rows x 2 cells, the second band
  // Strides: 256 (rows meet modulo 256) and 512 are padded, 64 and 200 are not.
  CHECK(hf::cacheFriendlyStride(256, 16) == 274);
  CHECK(hf::cacheFriendlyStride(512, 16) == 530);
  CHECK(hf::cacheFriendlyStride(250, 16) == 268);
  CHECK(hf::cacheFriendlyStride(64, 16) == 64);
  CHECK(hf::cacheFriendlyStride(200, 16) == 200);
}

TEST_CASE("orbit camera: the eye is at the distance, pitch clamped, zoom multiplies") {
  vislab::render::OrbitCamera c;
  c.distance = 2.0f;
  c.pitchDeg = 0.0f;
  c.yawDeg = 0.0f;
  CHECK(glm::length(c.eye() - c.target) == doctest::Approx(2.0));
  CHECK(c.eye().y == doctest::Approx(-2.0));
  c.rotate(0.0f, 1000.0f);
  CHECK(c.pitchDeg == doctest::Approx(89.0));
  c.zoom(1.0f);
  CHECK(c.distance == doctest::Approx(1.8));
}

TEST_CASE("picking the surface: flat, oblique, sloped, a miss") {
  namespace hf = vislab::heightfield;
  vislab::field::ScalarGrid flat(10, 10, 2.0f);
  glm::vec3 hit;
  REQUIRE(hf::intersectSurface(flat, 0.5f, {3, 4, 10}, {0, 0, -1}, hit));  // z = 0.5 x 2 = 1
  CHECK(hit.x == doctest::Approx(3.0));
  CHECK(hit.y == doctest::Approx(4.0));
  CHECK(hit.z == doctest::Approx(1.0).epsilon(1e-4));
  REQUIRE(hf::intersectSurface(flat, 0.5f, {0, 5, 5}, {1, 0, -1}, hit));  // z = 5 - t meets 1 at x = 4
  CHECK(hit.x == doctest::Approx(4.0).epsilon(1e-4));
  vislab::field::ScalarGrid slope(10, 6, 0.0f);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 10; ++x) slope.at(x, y) = static_cast<float>(x);
  REQUIRE(hf::intersectSurface(slope, 1.0f, {0, 2, 6}, {1, 0, -1}, hit));  // z = 6 - t = x = t: t = 3
  CHECK(hit.x == doctest::Approx(3.0).epsilon(1e-4));
  CHECK(hit.z == doctest::Approx(3.0).epsilon(1e-4));
  CHECK_FALSE(hf::intersectSurface(flat, 0.5f, {3, 4, 10}, {0, 0, 1}, hit));     // looking up
  CHECK_FALSE(hf::intersectSurface(flat, 0.5f, {-5, 4, 10}, {-1, 0, -1}, hit));  // beside the grid
}
