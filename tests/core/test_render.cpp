#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "render/ray_packets.h"  // white-box: the packets' power
#include "render_scene.h"
#include "vislab/render/march_plan.h"
#include "vislab/render/raycaster.h"
#include "vislab/util/cpu.h"
#include "vislab/util/error.h"
#include "vislab/util/pixel_hash.h"
#include "vislab/volume/bound_grid.h"
#include "vislab/volume/builtin.h"
#include "vislab/volume/half_resolution.h"

namespace r = vislab::render;
namespace vol = vislab::volume;
namespace tf = vislab::tf;

using vislab::test::sceneOf;

TEST_CASE("orthographic MIP along +z equals the maximum along the axis over the volume's range") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0, 10);
  const auto v = vol::makeVolume({6, 5, 4}, [&](int, int, int) { return u(rng); });
  r::RenderSettings s;
  s.mode = r::Mode::Mip;
  const auto cam = r::cameraFromView(v.dims, "+z", 1.0f, true, 6, 5);
  r::Image img;
  const auto sc = sceneOf(v, tf::TransferFunction1D::courseDefault(v.minValue, v.maxValue));
  REQUIRE(r::renderImage(sc, s, cam, 6, 5, img));
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 6; ++x) {
      float m = 0;
      for (int z = 0; z < 4; ++z) m = std::max(m, v.at(x, y, z));
      INFO("pixel " << x << "," << y);
      // Row y is voxel row y; the values lie in (0, 10): grey over [min, max].
      CHECK(img.at(x, y).x == doctest::Approx((m - v.minValue) / (v.maxValue - v.minValue)).epsilon(1e-5));
    }
}

TEST_CASE("MIP and average over the volume's range: all-negative, all-positive, spanning 0, constant") {
  // The grey mapping by hand: [lo, max] with lo the minimum, or 0 where the range spans 0.
  CHECK(r::greyMapping(-2.0f, -1.0f).lo == -2.0f);
  CHECK(r::greyMapping(-2.0f, -1.0f).scale == 1.0f);
  CHECK(r::greyMapping(1.0f, 2.0f).lo == 1.0f);
  CHECK(r::greyMapping(-1000.0f, 3000.0f).lo == 0.0f);
  CHECK(r::greyMapping(-1000.0f, 3000.0f).scale == doctest::Approx(1.0 / 3000.0));
  CHECK(r::greyMapping(1.0f, 1.0f).lo == 0.0f);     // constant: white
  CHECK(r::greyMapping(-3.0f, -3.0f).lo == -4.0f);  // constant below 0: white too
  // A float volume in [-2, -1] (z = 0 at -2 up to z = 3 at -1): each column's MIP is -1 (white), its average -1.5
  // (mid grey); the old mapping over [0, max] drew both black. A [1, 2] volume's background stays black.
  const auto neg = vol::makeVolume({3, 3, 4}, [](int, int, int z) { return -2.0f + static_cast<float>(z) / 3.0f; });
  const auto pos = vol::makeVolume({3, 3, 4}, [](int, int, int z) { return 1.0f + static_cast<float>(z) / 3.0f; });
  const auto cam = r::cameraFromView(neg.dims, "+z", 1.0f, true, 3, 3);
  r::RenderSettings s;
  r::Image img;
  for (const auto* v : {&neg, &pos}) {
    const auto sc = sceneOf(*v, tf::TransferFunction1D::courseDefault(v->minValue, v->maxValue));
    s.mode = r::Mode::Mip;
    REQUIRE(r::renderImage(sc, s, cam, 3, 3, img));
    CHECK(img.at(1, 1).x == doctest::Approx(1.0));
    s.mode = r::Mode::Average;
    REQUIRE(r::renderImage(sc, s, cam, 3, 3, img));
    CHECK(img.at(1, 1).x == doctest::Approx(0.5).epsilon(1e-4));
  }
  // The course TF of an all-negative volume ramps over its range (not a white box from points 0, -0.7, -1).
  const auto tfn = tf::TransferFunction1D::courseDefault(-2.0f, -1.0f);
  CHECK(tfn.evaluate(-2.0f).w == 0.0f);
  CHECK(tfn.evaluate(-1.3f).w == doctest::Approx(0.03f));
  CHECK(tfn.evaluate(-1.0f).w == 1.0f);
}

TEST_CASE("MIP over a CT's air (values near -1000) skips it and still equals the maximum along the axis") {
  // Air at -1000 with noise, a positive blob in some columns, negative everywhere else: each pixel is
  // max(0, max_z v) / max (grey() shows every negative maximum as black), through the bound's jumps and the packets.
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> noise(-30, 30);
  const auto v = vol::makeVolume({40, 36, 30}, [&](int x, int y, int z) {
    const float r2 = static_cast<float>((x - 25) * (x - 25) + (y - 12) * (y - 12) + (z - 15) * (z - 15));
    return r2 < 40.0f ? 800.0f - 10.0f * r2 : -1000.0f + noise(rng);
  });
  const auto bound = vol::boundGrid(v);
  auto sc = sceneOf(v, tf::TransferFunction1D::courseDefault(v.minValue, v.maxValue));
  sc.skipBound = &bound;
  r::RenderSettings s;
  s.mode = r::Mode::Mip;
  const auto cam = r::cameraFromView(v.dims, "+z", 1.0f, true, 40, 36);
  r::Image img;
  REQUIRE(r::renderImage(sc, s, cam, 40, 36, img));
  int lit = 0;
  for (int y = 0; y < 36; ++y)
    for (int x = 0; x < 40; ++x) {
      float m = -1e30f;
      for (int z = 0; z < 30; ++z) m = std::max(m, v.at(x, y, z));
      const float expect = std::clamp(m / v.maxValue, 0.0f, 1.0f);
      lit += expect > 0.0f;
      INFO("pixel " << x << "," << y);
      CHECK(img.at(x, y).x == doctest::Approx(expect).epsilon(1e-5));
    }
  CHECK(lit > 20);  // the blob shows
}

TEST_CASE("a half-resolution preview draws the volume's picture: the same world camera and opacity per distance") {
  // The lab marches volume::halfResolution while a drag cannot keep up: the volume's camera, its TF range and its
  // opacity unit distance (one full spacing), on an anisotropic, oblique volume.
  auto v = vol::makeBuiltin("ct-phantom", 96);
  v.geometry = vol::geometryFrom({0.7, 0.7, 1.2}, glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0, 0, 1))),
                                 {5.0, -3.0, 1.0}, false, "test");
  const auto h = vol::halfResolution(v);
  const auto tf1 = tf::TransferFunction1D::courseDefault(v.minValue, v.maxValue);
  const auto full = sceneOf(v, tf1);
  auto half = sceneOf(h, tf1);
  half.tf = full.tf;  // the volume's TF range, not the preview's own
  // Zoom 1.7: the volume fills the 48 x 48 view (the fitted camera leaves room around its bounding sphere).
  const auto cam = r::cameraFromAngles(v.geometry, v.dims, 30, 20, 1.7f, false, 48, 48);
  for (r::Mode mode : {r::Mode::Mip, r::Mode::Composite}) {
    r::RenderSettings s;
    s.mode = mode;
    r::Image a, b;
    REQUIRE(r::renderImage(full, s, cam, 48, 48, a));
    s.opacityUnitDistance = static_cast<float>(v.geometry.minSpacing());
    REQUIRE(r::renderImage(half, s, cam, 48, 48, b));
    double diff = 0, lit = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) {
      diff += std::fabs(a.pixels[i].x - b.pixels[i].x) + std::fabs(a.pixels[i].w - b.pixels[i].w);
      lit += a.pixels[i].x;
    }
    const double n = static_cast<double>(a.pixels.size());
    INFO("mode " << std::string(r::modeName(mode)) << ": mean difference " << diff / n << ", mean grey " << lit / n);
    CHECK(lit / n > 0.05);  // a picture, not the background
    // Within 20% of the picture's mean (measured: MIP 15%, the block means lower thin maxima; compositing 11%).
    // Without the unit distance compositing is off by 166%: the preview's samples lie twice as far apart.
    CHECK(diff / n < 0.2 * lit / n);
  }
}

TEST_CASE("compositing of two known samples, front to back") {
  // Slices z = 0 (value 0) and z = 1 (value 1). TF: value 0 -> red, alpha 0.5; value 1 -> blue, alpha 0.25.
  const auto v = vol::makeVolume({3, 3, 2}, [](int, int, int z) { return static_cast<float>(z); });
  const tf::TransferFunction1D t({{0.0f, {1, 0, 0, 0.5f}}, {1.0f, {0, 0, 1, 0.25f}}});
  r::RenderSettings s;
  s.mode = r::Mode::Composite;
  s.emptySpaceSkipping = false;
  const auto cam = r::cameraFromView(v.dims, "+z", 1.0f, true, 3, 3);
  const r::Ray ray = cam.ray(1, 1, 3, 3);
  const glm::vec4 c = r::castRay(sceneOf(v, t), s, ray, 0.0f);
  // C = a0 c0 + (1 - a0) a1 c1 = 0.5 red + 0.5 * 0.25 blue; A = 0.5 + 0.5 * 0.25.
  CHECK(c.x == doctest::Approx(0.5));
  CHECK(c.z == doctest::Approx(0.125));
  CHECK(c.w == doctest::Approx(0.625));
}

TEST_CASE("opacity correction: halving the step keeps a uniform medium's opacity") {
  const auto v = vol::makeVolume({4, 4, 21}, [](int, int, int) { return 1.0f; });
  const tf::TransferFunction1D t({{0.0f, {1, 1, 1, 0.1f}}, {2.0f, {1, 1, 1, 0.1f}}});
  r::RenderSettings s;
  s.earlyTermination = 1.0f;
  const r::Ray ray{{1.5f, 1.5f, -5.0f}, {0, 0, 1}};
  auto sc = sceneOf(v, t);
  s.step = 1.0f;
  const float a1 = r::castRay(sc, s, ray, 0.0f).w;  // 21 samples at step 1
  s.step = 0.5f;
  const float a2 = r::castRay(sc, s, ray, 0.0f).w;  // 41 samples at step 0.5
  CHECK(a1 == doctest::Approx(1 - std::pow(0.9, 21)));
  CHECK(a2 == doctest::Approx(1 - std::pow(0.9, 20.5)).epsilon(1e-4));
  CHECK(r::correctOpacity(0.3f, 1.0f) == doctest::Approx(0.3));
  CHECK(r::correctOpacity(0.5f, 0.5f) == doctest::Approx(1 - std::sqrt(0.5)));
}

TEST_CASE("iso hit depth of a plane with and without bisection") {
  // f = z; iso 2.3: the first sample at or above is z = 3; bisection finds 2.3 within 0.01.
  const auto v = vol::makeVolume({4, 4, 8}, [](int, int, int z) { return static_cast<float>(z); });
  r::RenderSettings s;
  s.mode = r::Mode::Iso;
  s.isoValue = 2.3f;
  const r::Ray ray{{1.5f, 1.5f, -1.0f}, {0, 0, 1}};  // enters at z = 0 (t = 1)
  auto sc = sceneOf(v, tf::TransferFunction1D::courseDefault(0.0f, 7));
  float t, val;
  s.bisection = false;
  REQUIRE(r::firstHit(sc, s, ray, t, val));
  CHECK(t - 1.0f == doctest::Approx(3.0));
  s.bisection = true;
  REQUIRE(r::firstHit(sc, s, ray, t, val));
  CHECK(std::fabs((t - 1.0f) - 2.3f) < 0.01f);
  CHECK(std::fabs(val - 2.3f) < 0.01f);
  // The rendered colour is the iso colour (unshaded).
  const glm::vec4 c = r::castRay(sc, s, ray, 0.0f);
  CHECK(c.x == doctest::Approx(0.8));
  CHECK(c.z == doctest::Approx(0.2));
  // The slicer's probe: the plane through the box's centre z = 3.5 across the ray, t = 4.5 from z = -1, value 3.5.
  s.mode = r::Mode::Slicer;
  REQUIRE(r::firstHit(sc, s, ray, t, val));
  CHECK(t == doctest::Approx(4.5f));
  CHECK(val == doctest::Approx(3.5f));
  CHECK_FALSE(r::firstHit(sc, s, r::Ray{{9.5f, 1.5f, -1.0f}, {0, 0, 1}}, t, val));  // beside the box
}

TEST_CASE("Phong at a known normal, light and view") {
  const glm::vec4 m(0.1f, 0.7f, 0.2f, 100.0f);
  // Light and eye along the normal: ambient + diffuse = 0.8 of the colour, full highlight 0.2 white.
  glm::vec3 c = r::shadePhong({1, 0, 0}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, m);
  CHECK(c.x == doctest::Approx(1.0));
  CHECK(c.y == doctest::Approx(0.2));
  // Light at 60 degrees, eye along the normal: diffuse cos 60 = 0.5; the highlight direction is off by
  // 120 degrees... r . v = cos 120 < 0: no highlight.
  const glm::vec3 l(std::sin(1.0471976f), 0, std::cos(1.0471976f));
  c = r::shadePhong({1, 0, 0}, {0, 0, 1}, l, {0, 0, 1}, m);
  CHECK(c.x == doctest::Approx(0.1 + 0.7 * 0.5));
  CHECK(c.y == doctest::Approx(0.0));
  // Two-sided: a normal facing away is flipped towards the eye.
  CHECK(r::shadePhong({1, 0, 0}, {0, 0, -1}, {0, 0, 1}, {0, 0, 1}, m).x == doctest::Approx(1.0));
}

TEST_CASE("Kniss triangle opacity at the apex, the border and outside; the course defaults") {
  const auto tf2 = tf::courseDefault2D();
  REQUIRE(tf2.widgets.size() == 1);
  const auto& w = tf2.widgets[0];
  CHECK(w.intensity == 68.0f);
  CHECK(w.radius == 38.0f);
  const float maxG = 100.0f;
  // On the vertical line through the apex: the full opacity 0.3 at any gradient magnitude > 0.
  CHECK(tf::widgetOpacity(w, 68.0f, 50.0f, maxG) == doctest::Approx(0.3));
  // At g = 50 the half-width is 38 * 0.5 = 19: halfway out (9.5) gives 0.15, the border 0.
  CHECK(tf::widgetOpacity(w, 68.0f + 9.5f, 50.0f, maxG) == doctest::Approx(0.15));
  CHECK(tf::widgetOpacity(w, 68.0f - 19.0f, 50.0f, maxG) == doctest::Approx(0.0));
  CHECK(tf::widgetOpacity(w, 68.0f + 30.0f, 50.0f, maxG) == 0.0f);  // outside
  CHECK(tf::widgetOpacity(w, 70.0f, 0.0f, maxG) == 0.0f);           // apex row: zero width
  tf::Widget2D zero = w;
  zero.radius = 0.0f;  // documented: only exactly on the apex line
  CHECK(tf::widgetOpacity(zero, 68.0f, 10.0f, maxG) == doctest::Approx(0.3));
  CHECK(tf::widgetOpacity(zero, 68.5f, 10.0f, maxG) == 0.0f);
  const glm::vec4 c = tf2.evaluate(68.0f, 50.0f, maxG);
  CHECK(c.y == doctest::Approx(0.8));
  CHECK(c.w == doctest::Approx(0.3));
}

TEST_CASE("1D TF: unsorted and duplicate points, clamped opacity, JSON round trip and errors") {
  const tf::TransferFunction1D t(
      {{10, {1, 1, 1, 2.0f}}, {0, {0, 0, 0, 0}}, {5, {1, 0, 0, 0.5f}}, {5, {0, 1, 0, 0.7f}}});
  CHECK(t.points().front().value == 0.0f);
  CHECK(t.evaluate(2.5f).x == doctest::Approx(0.5));  // halfway to the first point at 5 (red)
  CHECK(t.evaluate(7.5f).x == doctest::Approx(0.5));  // from the second point at 5 (green) to white
  CHECK(t.evaluate(7.5f).z == doctest::Approx(0.5));
  CHECK(t.evaluate(20.0f).w == doctest::Approx(1.0));  // clamped to 1, constant beyond the end
  const auto back = tf::parseTf(tf::tfToJson(t), "mem");
  CHECK(back.points().size() == 4);
  CHECK(back.evaluate(7.5f).x == doctest::Approx(0.5));
  CHECK_THROWS_AS(tf::parseTf("{\"points\": []}", "empty"), vislab::Error);
  CHECK_THROWS_AS(tf::parseTf("{\"points\": [[1, 2]]}", "short"), vislab::Error);
  CHECK_THROWS_AS(tf::parseTf("nope", "bad"), vislab::Error);
  const auto d = tf::TransferFunction1D::courseDefault(0.0f, 200.0f);
  CHECK(d.evaluate(140.0f).w == doctest::Approx(0.03));
  CHECK(d.evaluate(140.0f).x == doctest::Approx(0.7));
  const auto w2 = tf::parseTf2d(R"({"widgets": [{"intensity": 5, "radius": -3, "color": [1, 0, 0, 0.5]}]})", "mem");
  CHECK(w2.widgets[0].radius == 0.0f);  // a negative radius is treated as 0
  CHECK_THROWS_AS(tf::parseTf2d(R"({"widgets": [{"intensity": 5}]})", "bad"), vislab::Error);
}

TEST_CASE("camera conventions and bad parameters") {
  const auto cam = r::cameraFromView({10, 8, 6}, "+z", 1.0f, true, 10, 8);
  const r::Ray ray = cam.ray(3, 2, 10, 8);
  float t0, t1;
  REQUIRE(r::intersectBox(ray, glm::vec3(0), glm::vec3(9, 7, 5), t0, t1));
  const glm::vec3 entry = ray.origin + t0 * ray.direction;
  CHECK(entry.x == doctest::Approx(3.0));
  CHECK(entry.y == doctest::Approx(2.0));
  CHECK(entry.z == doctest::Approx(0.0).epsilon(1e-4));
  CHECK_THROWS_AS(r::cameraFromView({4, 4, 4}, "+w", 1.0f, false, 4, 4), vislab::Error);
  CHECK_THROWS_AS(r::modeFromName("xray"), vislab::Error);
  // A step of 0 or less renders with step 1 rather than looping forever; an empty volume is background.
  const auto v = vol::makeVolume({3, 3, 3}, [](int, int, int) { return 1.0f; });
  r::RenderSettings s;
  s.step = 0.0f;
  r::Image img;
  CHECK(r::renderImage(sceneOf(v, tf::TransferFunction1D::courseDefault(0.0f, 1)), s, cam, 4, 4, img));
  vol::Volume empty;
  r::Scene es;
  es.volume = &empty;
  CHECK(r::renderImage(es, s, cam, 4, 4, img));
  CHECK(img.at(0, 0).w == 0.0f);
}

TEST_CASE("crop box and clipping plane cut the volume open") {
  // 9 x 4 x 4 voxels of value 1: an orthographic MIP along +z sees 1 everywhere...
  const auto v = vol::makeVolume({9, 4, 4}, [](int, int, int) { return 1.0f; });
  r::RenderSettings s;
  s.mode = r::Mode::Mip;
  const auto cam = r::cameraFromView(v.dims, "+z", 1.0f, true, 9, 4);
  const auto sc = sceneOf(v, tf::TransferFunction1D::courseDefault(0.0f, 1));
  r::Image img;
  // ...until the crop box keeps x in [0, 0.5 * 8] = [0, 4]: columns 0..4 stay, 5..8 are background.
  s.cropMax.x = 0.5f;
  r::renderImage(sc, s, cam, 9, 4, img);
  CHECK(img.at(4, 1).x == doctest::Approx(1.0));
  CHECK(img.at(5, 1).w == 0.0f);
  // A clipping plane with normal +x through x = 4 + 2 = 6 removes x > 6.
  s.cropMax.x = 1.0f;
  s.clip = true;
  s.clipNormal = {1, 0, 0};
  s.clipOffset = 2.0f;
  r::renderImage(sc, s, cam, 9, 4, img);
  CHECK(img.at(6, 2).x == doctest::Approx(1.0));
  CHECK(img.at(7, 2).w == 0.0f);
  // Normal -x keeps the right side instead.
  s.clipNormal = {-1, 0, 0};
  s.clipOffset = 0.0f;
  r::renderImage(sc, s, cam, 9, 4, img);
  CHECK(img.at(3, 2).w == 0.0f);
  CHECK(img.at(5, 2).x == doctest::Approx(1.0));
}

TEST_CASE("volume illustration factors against hand values (Rheingans and Ebert 2001)") {
  r::RenderSettings s;
  // Off by default: factor 1, colour unchanged.
  CHECK(r::illustrationOpacityFactor(s, 5.0f, 10.0f, 0.3f) == doctest::Approx(1.0));
  // Boundary enhancement is 1 where the gradient is 0, and 1 + k_gs (g / max)^k_ge elsewhere.
  s.boundaryK = 3.0f;
  s.boundaryExp = 2.0f;
  CHECK(r::illustrationOpacityFactor(s, 0.0f, 10.0f, 1.0f) == doctest::Approx(1.0));
  CHECK(r::illustrationOpacityFactor(s, 5.0f, 10.0f, 1.0f) == doctest::Approx(1.0 + 3.0 * 0.25));
  // Silhouette: 1 facing the viewer (|N . V| = 1), 1 + k_ss edge-on.
  s.boundaryK = 0.0f;
  s.silhouetteK = 2.0f;
  s.silhouetteExp = 1.0f;
  CHECK(r::illustrationOpacityFactor(s, 5.0f, 10.0f, -1.0f) == doctest::Approx(1.0));
  CHECK(r::illustrationOpacityFactor(s, 5.0f, 10.0f, 0.0f) == doctest::Approx(3.0));
  CHECK(r::illustrationOpacityFactor(s, 5.0f, 10.0f, 0.5f) == doctest::Approx(2.0));
  // Depth cue: k_ds depth^k_de towards the background.
  s.depthCueK = 0.5f;
  s.background = {1, 1, 1};
  const glm::vec3 c = r::depthCue(s, {0, 0, 0}, 1.0f);
  CHECK(c.x == doctest::Approx(0.5));
  CHECK(r::depthCue(s, {0, 0, 0}, 0.0f).x == doctest::Approx(0.0));
}

TEST_CASE("bricks are empty exactly where the TF's largest opacity over their range is 0") {
  namespace tf = vislab::tf;
  // A TF with two opaque bands, (100, 150) and (220, 240), transparent between: 61 entries over [0, 300] (spacing 5).
  const tf::TransferFunction1D f({{0, {0, 0, 0, 0}},
                                  {100, {1, 1, 1, 0}},
                                  {125, {1, 1, 1, 0.5f}},
                                  {150, {1, 1, 1, 0}},
                                  {220, {1, 1, 1, 0}},
                                  {230, {1, 1, 1, 1}},
                                  {240, {1, 1, 1, 0}},
                                  {300, {1, 1, 1, 0}}});
  const auto t = tf::makeTable(f, 0.0f, 300.0f, 61);
  r::BrickGrid b;
  // Hand cases: inside the gap, touching a band's zero end, straddling a band, beyond the range, a point in a band.
  const std::vector<std::pair<float, float>> ranges = {{0, 90},    {155, 215}, {150, 150}, {140, 160}, {60, 260},
                                                       {-50, -10}, {310, 400}, {125, 125}, {239, 300}, {241, 300}};
  for (auto [lo, hi] : ranges) b.minV.push_back(lo), b.maxV.push_back(hi);
  // And a sweep of ranges whose ends step by 2.5 (half an entry) over the whole table and past it.
  for (float lo = -10; lo <= 310; lo += 2.5f)
    for (float hi = lo; hi <= 310; hi += 7.5f) b.minV.push_back(lo), b.maxV.push_back(hi);
  r::classifyBricks(b, t);
  REQUIRE(b.empty.size() == b.minV.size());
  const std::vector<uint8_t> hand = {1, 1, 1, 0, 0, 1, 1, 0, 0, 1};
  for (size_t i = 0; i < hand.size(); ++i) CHECK(b.empty[i] == hand[i]);
  for (size_t i = 0; i < b.minV.size(); ++i) CHECK(b.empty[i] == (t.maxOpacity(b.minV[i], b.maxV[i]) <= 0.0f ? 1 : 0));
}

TEST_CASE("TF table: the leading transparent run ends at the last zero entry") {
  namespace tf = vislab::tf;
  // Opacity 0 up to 100, rising to 0.5 at 200; 11 entries over [0, 300]: spacing 30, entries 0..3 (0, 30, 60,
  // 90) are 0, entry 4 (120) is 0.1.
  const tf::TransferFunction1D f({{0, {0, 0, 0, 0}}, {100, {1, 1, 1, 0}}, {200, {1, 1, 1, 0.5f}}, {300, {1, 1, 1, 1}}});
  const auto t = tf::makeTable(f, 0.0f, 300.0f, 11);
  CHECK(t.transparentBelow() == doctest::Approx(90.0f));
  CHECK(t.maxOpacity(-50.0f, t.transparentBelow()) == 0.0f);
  CHECK(t.lookup(90.0f).w == 0.0f);
  CHECK(t.lookup(91.0f).w > 0.0f);
  // Opaque from the start, and transparent everywhere.
  const auto opaque =
      tf::makeTable(tf::TransferFunction1D({{0, {1, 1, 1, 0.2f}}, {1, {1, 1, 1, 0.2f}}}), 0.0f, 1.0f, 8);
  CHECK(opaque.transparentBelow() == std::numeric_limits<float>::lowest());
  const auto clear = tf::makeTable(tf::TransferFunction1D({{0, {1, 1, 1, 0}}, {1, {1, 1, 1, 0}}}), 0.0f, 1.0f, 8);
  CHECK(clear.transparentBelow() == std::numeric_limits<float>::max());
}

TEST_CASE("skipping with the bound volume: MIP and compositing as if every sample were taken") {
  // A dark volume with a few bright blobs: most of each ray is skipped, and the maximum must still be found.
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(0, 1);
  auto v = vol::makeVolume({40, 36, 30}, [&](int x, int y, int z) {
    const float blob = std::exp(-0.05f * ((x - 12) * (x - 12) + (y - 20) * (y - 20) + (z - 9) * (z - 9)));
    const float blob2 = std::exp(-0.2f * ((x - 30) * (x - 30) + (y - 8) * (y - 8) + (z - 22) * (z - 22)));
    return 10.0f * blob + 6.0f * blob2 + u(rng);
  });
  const auto bound = vol::boundGrid(v);
  const auto cam = r::cameraFromAngles(v.dims, 35, 25, 1.0f, false, 48, 40);
  // The largest difference per channel between rendering every sample and skipping with the bound, and the
  // largest alpha of the unskipped image.
  auto compare = [&](r::Scene sc, r::RenderSettings s, float& lit) {
    r::Image all, skipped;
    s.emptySpaceSkipping = false;
    REQUIRE(r::renderImage(sc, s, cam, 48, 40, all));
    s.emptySpaceSkipping = true;
    sc.skipBound = &bound;
    REQUIRE(r::renderImage(sc, s, cam, 48, 40, skipped));
    float most = 0;
    lit = 0;
    for (size_t i = 0; i < all.pixels.size(); ++i) {
      lit = std::max(lit, all.pixels[i].w);
      for (int k = 0; k < 4; ++k) most = std::max(most, std::fabs(all.pixels[i][k] - skipped.pixels[i][k]));
    }
    return most;
  };
  r::RenderSettings s;
  s.mode = r::Mode::Mip;
  float lit = 0;
  for (float step : {1.0f, 0.5f, 3.0f}) {
    s.step = step;
    INFO("step " << step);
    CHECK(compare(sceneOf(v, tf::TransferFunction1D::courseDefault(v.minValue, v.maxValue)), s, lit) < 1e-4f);
  }
  // Compositing with a TF transparent up to 2 (the noise): the bound skips it, the blobs are composited alike.
  // Steps up to 4 skip the bound after an opaque-valued sample; 5 reads it at every sample.
  s.mode = r::Mode::Composite;
  const auto sc = sceneOf(v, tf::TransferFunction1D({{0, {0, 0, 0, 0}}, {2, {1, 0.5f, 0, 0}}, {12, {1, 1, 1, 0.6f}}}));
  REQUIRE(sc.tf.transparentBelow() > 1.9f);
  for (float step : {1.0f, 0.5f, 2.5f, 4.0f, 5.0f}) {
    s.step = step;
    INFO("compositing, step " << step);
    CHECK(compare(sc, s, lit) < 1e-4f);
    CHECK(lit > 0.3f);  // the blobs show
  }
}

namespace {
// Renders sc with s at 37 x 19 (tiles with a tail of 5 pixels: the spare lanes repeat the last pixel) and compares
// every pixel with castRay.
struct CastRayDiff {
  int mismatches = 0, background = 0;    // pixels not equal to castRay's; castRay's background pixels
  float worst = 0, lit = 0, spread = 0;  // largest difference per channel; castRay's largest alpha; red range
};
CastRayDiff compareWithCastRay(const r::Scene& sc, const r::RenderSettings& s, const r::Scene* reference = nullptr) {
  const int w = 37, h = 19;
  const auto cam = r::cameraFromAngles(sc.volume->geometry, sc.volume->dims, 50, -30, 1.3f, false, w, h);
  r::Image img;
  REQUIRE(r::renderImage(sc, s, cam, w, h, img));
  CastRayDiff d;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::vec4 ref =
          r::castRay(reference ? *reference : sc, s, cam.ray(static_cast<float>(x), static_cast<float>(y), w, h),
                     vislab::util::pixelHash(x, y, s.jitterSeed));
      d.mismatches += ref != img.at(x, y);
      d.background += ref.w == 0.0f;
      for (int k = 0; k < 4; ++k) d.worst = std::max(d.worst, std::fabs(ref[k] - img.at(x, y)[k]));
      d.lit = std::max(d.lit, ref.w);
      d.spread = std::max(d.spread, std::fabs(ref.x - img.at(0, 0).x));
    }
  return d;
}

// Renders MIP (steps 1 and 0.7) and compositing with a glowing TF over [0, top] (transparent below 0.3 top, so
// the bound jumps) and compares every pixel with castRay: MIP packets must give castRay's colours exactly, the
// compositing ones within rounding (their multiplies and adds are fused: one rounding where castRay rounds twice).
constexpr float kFusedRounding = 1e-6f;
void checkPacketsEqualCastRay(r::Scene sc, float top) {
  r::RenderSettings s;
  s.jitter = true;
  s.cropMin = {0.1f, 0.0f, 0.0f};  // some rays miss the cropped box: background
  s.cropMax = {0.8f, 1.0f, 0.9f};
  const auto& v = *sc.volume;
  const auto glow =
      tf::makeTable(tf::TransferFunction1D(
                        {{0, {0, 0, 0, 0}}, {0.3f * top, {0.2f, 0.4f, 1, 0}}, {0.8f * top, {1, 0.8f, 0.2f, 0.9f}}}),
                    v.minValue, v.maxValue, 256);
  for (auto [mode, step] :
       {std::pair{r::Mode::Mip, 1.0f}, std::pair{r::Mode::Mip, 0.7f}, std::pair{r::Mode::Composite, 1.0f}}) {
    s.mode = mode;
    s.step = step;
    if (mode == r::Mode::Composite) sc.tf = glow;
    const CastRayDiff d = compareWithCastRay(sc, s);
    INFO("mode " << std::string(r::modeName(mode)) << ", step " << step << ", worst " << d.worst);
    if (mode == r::Mode::Mip)
      CHECK(d.mismatches == 0);
    else
      CHECK(d.worst <= kFusedRounding);
    CHECK(d.background > 0);
  }
}

// A bright blob over noise in [0, 1), times `scale`, rounded when `integers`.
vol::Volume blobOverNoise(float scale, bool integers) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(0, 1);
  return vol::makeVolume({33, 27, 20}, [&](int x, int y, int z) {
    const float f =
        scale * (5.0f * std::exp(-0.08f * ((x - 20) * (x - 20) + (y - 9) * (y - 9) + (z - 12) * (z - 12))) + u(rng));
    return integers ? std::round(f) : f;
  });
}
}  // namespace

TEST_CASE("MIP packets equal castRay pixel by pixel, compositing packets within rounding") {
  const auto v = blobOverNoise(1.0f, false);
  const auto bound = vol::boundGrid(v);
  auto sc = sceneOf(v, tf::TransferFunction1D::courseDefault(v.minValue, v.maxValue));
  sc.skipBound = &bound;
  REQUIRE(vol::compactVolume(v).empty());  // fractional voxels: the float volume is gathered
  checkPacketsEqualCastRay(sc, 5.0f);
}

TEST_CASE("the same on 16-bit integer voxels, gathered from the compact volume") {
  const auto v = blobOverNoise(40.0f, true);  // integers 0..240, as an 8-bit scan
  const auto bound = vol::boundGrid(v);
  const auto compact = vol::compactVolume(v);
  REQUIRE_FALSE(compact.empty());
  auto sc = sceneOf(v, tf::TransferFunction1D::courseDefault(v.minValue, v.maxValue));
  sc.skipBound = &bound;
  sc.compact = &compact;
  checkPacketsEqualCastRay(sc, 200.0f);
}

namespace {
// f's voxels (integers that T holds) held natively as T, as a reader keeps a 16- or 8-bit file's.
template <typename T>
vol::Volume nativeOf(const vol::Volume& f) {
  vol::Volume n;
  n.dims = f.dims;
  n.geometry = f.geometry;
  auto& d = n.native.emplace<vol::VoxelVector<T>>(f.voxelCount() + vol::kNativePadding, T{0});
  for (size_t i = 0; i < f.voxelCount(); ++i) d[i] = static_cast<T>(f.data[i]);
  vol::updateRange(n);
  return n;
}
}  // namespace

TEST_CASE("native 16- and 8-bit voxels render as castRay does on the same values held as float32") {
  // Signed voxels -100..140 (a CT's air is negative), unsigned 0..240; castRay reads the float copy as reference.
  for (float offset : {-100.0f, 0.0f}) {
    auto f = blobOverNoise(40.0f, true);
    for (float& x : f.data) x += offset;
    vol::updateRange(f);
    const auto fBound = vol::boundGrid(f);
    const vol::Volume n = offset < 0 ? nativeOf<int16_t>(f) : nativeOf<uint16_t>(f);
    REQUIRE(n.minValue == f.minValue);
    REQUIRE(n.maxValue == f.maxValue);
    const auto bound = vol::boundGrid(n);
    CHECK(bound.max == fBound.max);
    CHECK(vol::compactVolume(n).empty());  // 16 bits already: no copy
    const float top = f.maxValue;
    const tf::TransferFunction1D glow({{f.minValue, {0, 0, 0, 0}},
                                       {f.minValue + 0.3f * (top - f.minValue), {0.2f, 0.4f, 1, 0}},
                                       {f.minValue + 0.8f * (top - f.minValue), {1, 0.8f, 0.2f, 0.9f}}});
    auto sc = sceneOf(n, glow);
    auto ref = sceneOf(f, glow);
    sc.skipBound = &bound;
    ref.skipBound = &fBound;
    r::RenderSettings s;
    s.jitter = true;
    for (r::Mode mode : {r::Mode::Mip, r::Mode::Composite}) {
      s.mode = mode;
      INFO("offset " << offset << ", mode " << std::string(r::modeName(mode)));
      CHECK(r::planMarch(sc, s).mipPackets == (mode == r::Mode::Mip && vislab::util::hasAvx2()));
      const CastRayDiff d = compareWithCastRay(sc, s, &ref);
      if (mode == r::Mode::Mip)
        CHECK(d.mismatches == 0);
      else
        CHECK(d.worst <= kFusedRounding);
      CHECK(d.lit > 0.1f);
    }
    // Phong from the voxels' differences, against castRay on the floats' stored gradients.
    const auto grads = vol::computeGradients(f);
    ref.gradients = &grads;
    sc.gradientsFromVoxels = true;
    s.shading = r::Shading::Phong;
    s.material = {0.1f, 0.6f, 0.8f, 30.0f};
    const CastRayDiff d = compareWithCastRay(sc, s, &ref);
    INFO("offset " << offset << ", Phong");
    CHECK(d.worst < 2e-5f);
    CHECK(d.spread > 0.1f);
  }
  // 8-bit voxels: gathered from their 16-bit copy, or without it read by castRay alone; the same picture.
  const auto f = blobOverNoise(40.0f, true);
  const vol::Volume n = nativeOf<uint8_t>(f);
  const auto bound = vol::boundGrid(n);
  const auto compact = vol::compactVolume(n);
  REQUIRE_FALSE(compact.empty());
  CHECK_FALSE(compact.isSigned);
  auto sc = sceneOf(n, tf::TransferFunction1D::courseDefault(n.minValue, n.maxValue));
  auto ref = sceneOf(f, tf::TransferFunction1D::courseDefault(f.minValue, f.maxValue));
  sc.skipBound = ref.skipBound = &bound;
  r::RenderSettings s;
  s.mode = r::Mode::Mip;
  s.jitter = true;                              // as compareWithCastRay's castRay
  CHECK_FALSE(r::planMarch(sc, s).mipPackets);  // no lanes to gather 8 bits from
  CHECK(compareWithCastRay(sc, s, &ref).mismatches == 0);
  sc.compact = &compact;
  CHECK(compareWithCastRay(sc, s, &ref).mismatches == 0);
}

TEST_CASE("the compact copy: signed where voxels are negative integers, none where they are fractional") {
  auto f = blobOverNoise(40.0f, true);
  f.data[5] = -1000.0f;  // a CT's air
  vol::updateRange(f);
  const auto c = vol::compactVolume(f);
  REQUIRE_FALSE(c.empty());
  CHECK(c.isSigned);
  CHECK(static_cast<int16_t>(c.value[5]) == -1000);
  CHECK(static_cast<int16_t>(c.value[6]) == static_cast<int16_t>(f.data[6]));
  f.data[5] = -40000.0f;  // past int16
  vol::updateRange(f);
  CHECK(vol::compactVolume(f).empty());
}

TEST_CASE("Phong-shaded compositing in packets agrees with castRay (the highlight's power approximated)") {
  for (bool integers : {false, true}) {
    const auto v = blobOverNoise(integers ? 40.0f : 1.0f, integers);
    const float top = integers ? 200.0f : 5.0f;
    const auto bound = vol::boundGrid(v);
    const auto compact = vol::compactVolume(v);
    const auto grads = vol::computeGradients(v);
    const auto grads16 = vol::compactGradients(grads, v);  // with the values (the packets' joint reads)
    REQUIRE(grads16.empty() == !integers);  // central differences of integers are halves: exact in 16 bits
    REQUIRE(grads16.holdsValues == integers);
    auto sc =
        sceneOf(v, tf::TransferFunction1D(
                       {{0, {0, 0, 0, 0}}, {0.3f * top, {0.2f, 0.4f, 1, 0}}, {0.8f * top, {1, 0.8f, 0.2f, 0.5f}}}));
    sc.skipBound = &bound;
    sc.compact = integers ? &compact : nullptr;
    sc.gradients = &grads;
    sc.compactGradients = integers ? &grads16 : nullptr;
    r::RenderSettings s;
    s.mode = r::Mode::Composite;
    s.shading = r::Shading::Phong;
    s.jitter = true;
    s.cropMin = {0.1f, 0.0f, 0.0f};
    s.cropMax = {0.8f, 1.0f, 0.9f};
    for (auto [atEye, alpha] : {std::pair{true, 100.0f}, std::pair{false, 7.5f}, std::pair{true, 1.0f}}) {
      s.lightAtEye = atEye;
      s.material = {0.1f, 0.6f, 0.8f, alpha};  // a strong highlight, so its power matters
      const CastRayDiff d = compareWithCastRay(sc, s);
      INFO("integers " << integers << ", light at eye " << atEye << ", alpha " << alpha);
      CHECK(d.worst < 2e-5f);
      CHECK(d.spread > 0.1f);  // the image is not flat
    }
  }
}

TEST_CASE("compositing packets at other steps agree with castRay (the opacity correction approximated)") {
  const auto v = blobOverNoise(40.0f, true);
  const auto bound = vol::boundGrid(v);
  const auto compact = vol::compactVolume(v);
  const auto grads = vol::computeGradients(v);
  auto sc =
      sceneOf(v, tf::TransferFunction1D({{0, {0, 0, 0, 0}}, {60, {0.2f, 0.4f, 1, 0}}, {160, {1, 0.8f, 0.2f, 0.9f}}}));
  sc.skipBound = &bound;
  sc.compact = &compact;
  sc.gradients = &grads;
  r::RenderSettings s;
  s.mode = r::Mode::Composite;
  s.jitter = true;
  for (auto [step, shading] : {std::pair{0.5f, r::Shading::None}, std::pair{0.7f, r::Shading::Phong},
                               std::pair{2.0f, r::Shading::None}, std::pair{1.5f, r::Shading::Phong}}) {
    s.step = step;
    s.shading = shading;
    const CastRayDiff d = compareWithCastRay(sc, s);
    INFO("step " << step << ", shading " << static_cast<int>(shading));
    CHECK(d.worst < 2e-5f);
    CHECK(d.lit > 0.5f);
  }
  // An opacity unit distance other than the smallest spacing: the exponent step x spacing / distance, as castRay.
  for (auto [step, unit] : {std::pair{1.0f, 0.5f}, std::pair{0.7f, 2.0f}, std::pair{1.0f, 1.0f}}) {
    s.step = step;
    s.shading = r::Shading::Phong;
    s.opacityUnitDistance = unit;
    REQUIRE(r::detail::compositePacketApplies(sc, s) == (vislab::util::hasAvx2() && vislab::util::hasFma()));
    const CastRayDiff d = compareWithCastRay(sc, s);
    INFO("step " << step << ", opacity unit distance " << unit);
    CHECK(d.worst < 2e-5f);
    CHECK(d.lit > 0.5f);
  }
}

TEST_CASE("the packets' power x^alpha = exp2(alpha log2 x) against std::pow") {
  float worst = 0;
  for (float alpha : {1.0f, 7.5f, 100.0f, 0.3f}) {
    for (int i = 0; i < 1000; i += 8) {
      float x[8], out[8];
      for (int k = 0; k < 8; ++k) x[k] = std::pow(10.0f, -3.0f * (i + k) / 1000.0f);  // 1 down to 1e-3
      r::detail::powApprox8(x, alpha, out);
      for (int k = 0; k < 8; ++k) {
        const double ref = std::pow(static_cast<double>(x[k]), static_cast<double>(alpha));
        if (ref > 1.0 / 4096) worst = std::max(worst, static_cast<float>(std::fabs(out[k] - ref) / ref));
      }
    }
  }
  CHECK(worst < 2e-5f);  // relative, where the highlight shows (castRay's cut: x^alpha > 1/4096)
}

TEST_CASE("compact volume: kept only where 16 bits hold every voxel exactly") {
  auto v = vol::makeVolume({5, 4, 3}, [](int x, int y, int z) { return static_cast<float>(x + 10 * y + 1000 * z); });
  v.set(4, 3, 2) = 65535.0f;
  vol::updateRange(v);
  const auto c = vol::compactVolume(v);
  REQUIRE(c.dims == v.dims);
  REQUIRE(c.value.size() == 61);  // 60 voxels and the padding
  CHECK(c.value[v.index(3, 2, 1)] == 1023);
  CHECK(c.value[59] == 65535);
  CHECK(c.value[60] == 0);
  for (float bad : {-1.0f, 0.5f, 65536.0f, std::nanf("")}) {
    auto w = v;
    w.set(2, 1, 1) = bad;
    vol::updateRange(w);
    INFO("voxel " << bad);
    CHECK_FALSE(vol::fitsUint16(w));
    CHECK(vol::compactVolume(w).empty());
  }
  // Gradients: twice each component, (x, y, z, 0) per voxel. At (3, 2, 1): x (1024 - 1022) / 2 = 1, y (1033 - 1013)
  // / 2 = 10, z (2023 - 23) / 2 = 1000; at the +x border (4, 0, 0) one-sided: (4 - 3) / 2 = 0.5.
  auto smooth = v;
  smooth.set(4, 3, 2) = 2034.0f;  // 65535 next to 1034 would give 2 g = 64501, past int16
  const auto g = vol::compactGradients(vol::computeGradients(smooth), smooth.geometry);
  CHECK(vol::compactGradients(vol::computeGradients(v), v.geometry).empty());
  REQUIRE(g.twice.size() == 4 * 61);
  const size_t i = 4 * v.index(3, 2, 1);
  CHECK(g.twice[i] == 2);
  CHECK(g.twice[i + 1] == 20);
  CHECK(g.twice[i + 2] == 2000);
  CHECK(g.twice[i + 3] == 0);
  CHECK(g.twice[4 * v.index(4, 0, 0)] == 1);
  CHECK_FALSE(g.holdsValues);
  // With the volume, the fourth element is the voxel's value: uint16 bits (above 32767 too), int16 where a voxel is
  // negative, none where one is not an integer.
  const auto high = vol::makeVolume({4, 4, 4}, [](int x, int, int) { return 40000.0f + static_cast<float>(x); });
  const auto highValues = vol::compactGradients(vol::computeGradients(high), high);
  REQUIRE(highValues.holdsValues);
  CHECK_FALSE(highValues.valuesSigned);
  CHECK(static_cast<uint16_t>(highValues.twice[4 * high.index(1, 2, 3) + 3]) == 40001);
  CHECK(highValues.twice[4 * high.index(1, 2, 3)] == 2);  // 2 x (40002 - 40000) / 2
  const auto withValues = vol::compactGradients(vol::computeGradients(smooth), smooth);
  REQUIRE(withValues.holdsValues);
  CHECK_FALSE(withValues.valuesSigned);
  CHECK(withValues.twice[i + 3] == static_cast<int16_t>(smooth.at(3, 2, 1)));
  CHECK(static_cast<uint16_t>(withValues.twice[4 * v.index(4, 3, 2) + 3]) == 2034);
  CHECK(withValues.twice[i] == 2);  // the gradient as before
  auto negative = smooth;
  negative.set(0, 0, 0) = -3.0f;
  vol::updateRange(negative);
  const auto signedValues = vol::compactGradients(vol::computeGradients(negative), negative);
  REQUIRE(signedValues.holdsValues);
  CHECK(signedValues.valuesSigned);
  CHECK(signedValues.twice[3] == -3);
  auto fractional = smooth;
  fractional.set(0, 0, 0) = 0.5f;  // its gradients are not integers either: nothing compact
  vol::updateRange(fractional);
  CHECK(vol::compactGradients(vol::computeGradients(fractional), fractional).empty());
}

TEST_CASE("compact gradients of anisotropic, flipped and swapped axes: scaled per world axis, exact") {
  // Integer voxels at spacing (0.5, 0.5, 1.5): central differences (a - b) / 2 / spacing times 2 x spacing are
  // a - b. With the index axes swapped and flipped (index x along world -y, y along world x) the scales follow.
  auto v = blobOverNoise(40.0f, true);
  v.geometry = vol::geometryFrom({0.5, 0.5, 1.5}, glm::dmat3(1.0), {0, 0, 0}, false, "test");
  auto g = vol::computeGradients(v);
  auto c = vol::compactGradients(g, v.geometry);
  REQUIRE_FALSE(c.empty());
  CHECK(c.scale == glm::vec3(1.0f, 1.0f, 3.0f));
  const size_t i = v.index(10, 7, 5);
  CHECK(c.twice[4 * i + 2] == static_cast<int16_t>(v.at(10, 7, 6) - v.at(10, 7, 4)));  // z: a - b
  for (int k = 0; k < 3; ++k) CHECK(c.twice[4 * i + k] / c.scale[k] == doctest::Approx(g.data[i][k]).epsilon(1e-6));
  const glm::dmat3 swapped(glm::dvec3(0, -1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1));  // columns: index axes
  v.geometry = vol::geometryFrom({0.5, 0.8, 1.5}, swapped, {0, 0, 0}, false, "test");
  CHECK(vol::gradientScale(v.geometry) == glm::vec3(1.6f, 1.0f, 3.0f));  // world x <- index y, world y <- index x
  g = vol::computeGradients(v);
  c = vol::compactGradients(g, v.geometry);
  REQUIRE_FALSE(c.empty());
  for (int k = 0; k < 3; ++k) CHECK(c.twice[4 * i + k] / c.scale[k] == doctest::Approx(g.data[i][k]).epsilon(1e-6));
  // Oblique: the components mix axes, no exact integers.
  v.geometry = vol::geometryFrom({0.5, 0.5, 1.5}, glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0, 0, 1))),
                                 {0, 0, 0}, false, "test");
  CHECK(vol::compactGradients(vol::computeGradients(v), v.geometry).empty());
}

TEST_CASE("Phong packets on anisotropic compact gradients agree with castRay") {
  auto v = blobOverNoise(40.0f, true);
  v.geometry = vol::geometryFrom({0.5, 0.5, 1.5}, glm::dmat3(1.0), {0, 0, 0}, false, "test");
  const auto bound = vol::boundGrid(v);
  const auto compact = vol::compactVolume(v);
  const auto grads = vol::computeGradients(v);
  const auto grads16 = vol::compactGradients(grads, v.geometry);
  REQUIRE_FALSE(grads16.empty());
  auto sc =
      sceneOf(v, tf::TransferFunction1D({{0, {0, 0, 0, 0}}, {60, {0.2f, 0.4f, 1, 0}}, {160, {1, 0.8f, 0.2f, 0.9f}}}));
  sc.skipBound = &bound;
  sc.compact = &compact;
  sc.gradients = &grads;
  sc.compactGradients = &grads16;
  r::RenderSettings s;
  s.mode = r::Mode::Composite;
  s.shading = r::Shading::Phong;
  s.jitter = true;  // compareWithCastRay gives castRay each pixel's jitter
  s.material = {0.1f, 0.6f, 0.8f, 7.5f};
  // The gradients alone (the voxels gathered from the compact copy), and holding the values (one set of reads).
  const auto withValues = vol::compactGradients(grads, v);
  REQUIRE(withValues.holdsValues);
  for (const auto* g : {&grads16, &withValues}) {
    sc.compactGradients = g;
    s.lightAtEye = true;
    const CastRayDiff d = compareWithCastRay(sc, s);
    CHECK(d.worst < 2e-5f);
    CHECK(d.lit > 0.5f);
    s.lightAtEye = false;
    CHECK(compareWithCastRay(sc, s).worst < 2e-5f);
  }
}

TEST_CASE("Phong packets differentiating the voxels agree with castRay on stored gradients") {
  // An anisotropic, oblique grid, so the differences are divided by the spacing and turned to the world; rays cross
  // interior cells (gathered) and border cells (one-sided differences, lane by lane).
  for (bool integers : {false, true}) {
    auto v = blobOverNoise(integers ? 40.0f : 1.0f, integers);
    v.geometry = vol::geometryFrom({0.5, 0.8, 1.5}, glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.4, glm::dvec3(1, 2, 3))),
                                   {0, 0, 0}, false, "test");
    const float top = integers ? 200.0f : 5.0f;
    const auto bound = vol::boundGrid(v);
    const auto compact = vol::compactVolume(v);
    REQUIRE(compact.empty() == !integers);
    const auto grads = vol::computeGradients(v);
    auto sc =
        sceneOf(v, tf::TransferFunction1D(
                       {{0, {0, 0, 0, 0}}, {0.3f * top, {0.2f, 0.4f, 1, 0}}, {0.8f * top, {1, 0.8f, 0.2f, 0.5f}}}));
    sc.skipBound = &bound;
    sc.compact = integers ? &compact : nullptr;
    r::Scene stored = sc;
    stored.gradients = &grads;
    sc.gradientsFromVoxels = true;  // and no gradients
    r::RenderSettings s;
    s.mode = r::Mode::Composite;
    s.shading = r::Shading::Phong;
    s.jitter = true;
    REQUIRE(r::detail::compositePacketApplies(sc, s) == (vislab::util::hasAvx2() && vislab::util::hasFma()));
    for (auto [atEye, alpha] : {std::pair{true, 100.0f}, std::pair{false, 7.5f}}) {
      s.lightAtEye = atEye;
      s.material = {0.1f, 0.6f, 0.8f, alpha};
      const CastRayDiff d = compareWithCastRay(sc, s, &stored);
      INFO("integers " << integers << ", light at eye " << atEye);
      CHECK(d.worst < 2e-5f);
      CHECK(d.spread > 0.1f);
      // castRay differentiating the voxels gives the stored gradients' floats: the same colours.
      const auto cam = r::cameraFromAngles(v.geometry, v.dims, 50, -30, 1.3f, false, 37, 19);
      int differ = 0;
      for (int y = 0; y < 19; ++y)
        for (int x = 0; x < 37; ++x) {
          const r::Ray ray = cam.ray(static_cast<float>(x), static_cast<float>(y), 37, 19);
          const float j = vislab::util::pixelHash(x, y, s.jitterSeed);
          differ += r::castRay(sc, s, ray, j) != r::castRay(stored, s, ray, j);
        }
      CHECK(differ == 0);
    }
  }
}

TEST_CASE("Blinn-Phong: the half-vector highlight, worked by hand") {
  namespace r = vislab::render;
  const glm::vec3 c(1.0f, 0.5f, 0.25f), n(0, 0, 1);
  const glm::vec3 l = glm::normalize(glm::vec3(1, 0, 1)), v(0, 0, 1);
  const glm::vec4 m(0.1f, 0.7f, 0.2f, 8.0f);
  // N . L = 1/sqrt(2); H = normalize(L + V) has N . H = cos(22.5 degrees).
  const float diff = 1.0f / std::sqrt(2.0f), nh = std::cos(glm::radians(22.5f));
  const glm::vec3 expected = 0.1f * c + 0.7f * diff * c + 0.2f * std::pow(nh, 8.0f) * glm::vec3(1.0f);
  const glm::vec3 got = r::shadeBlinnPhong(c, n, l, v, m);
  for (int k = 0; k < 3; ++k) CHECK(got[k] == doctest::Approx(expected[k]).epsilon(1e-5));
  // Two-sided: the normal facing away shades the same; light behind: ambient only.
  const glm::vec3 flipped = r::shadeBlinnPhong(c, -n, l, v, m);
  for (int k = 0; k < 3; ++k) CHECK(flipped[k] == doctest::Approx(got[k]));
  const glm::vec3 behind = r::shadeBlinnPhong(c, n, -l, v, m);
  for (int k = 0; k < 3; ++k) CHECK(behind[k] == doctest::Approx(0.1f * c[k]));
  // It differs from Phong's reflected-light highlight at the same angles.
  CHECK(r::shadePhong(c, n, l, v, m).x != doctest::Approx(got.x));
}

TEST_CASE("camera: project is the inverse of ray, perspective and orthographic") {
  for (bool ortho : {false, true}) {
    const auto cam = r::cameraFromAngles({30, 20, 10}, 35.0f, 25.0f, 1.3f, ortho, 64, 48);
    for (glm::vec2 px : {glm::vec2(0, 0), glm::vec2(63, 47), glm::vec2(17.25f, 30.5f)}) {
      const r::Ray ray = cam.ray(px.x, px.y, 64, 48);
      glm::vec2 back;
      REQUIRE(cam.project(ray.origin + 40.0f * ray.direction, 64, 48, back));
      CHECK(back.x == doctest::Approx(px.x).epsilon(1e-4));
      CHECK(back.y == doctest::Approx(px.y).epsilon(1e-4));
    }
    glm::vec2 behind;
    if (!ortho) CHECK(!cam.project(cam.eye() - 5.0f * cam.forward, 64, 48, behind));
  }
}

TEST_CASE("bricks: each brick's range is the lowest and highest voxel of its kSize + 1 voxels a side, NaNs left out") {
  namespace vol = vislab::volume;
  namespace r = vislab::render;
  const glm::ivec3 dims{21, 17, 10};  // partial bricks at every far end
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pick(-3000, 3000);
  vol::Volume f = vol::makeVolume(dims, [&](int, int, int) { return static_cast<float>(pick(rng)); });
  f.data[f.index(0, 0, 0)] = std::nanf("");  // a row's first voxel
  f.data[f.index(9, 8, 8)] = std::nanf("");  // inside a row
  vol::updateRange(f);
  vol::Volume n;  // the same values as int16 (the NaNs as 0)
  n.dims = dims;
  auto& native = n.native.emplace<vol::VoxelVector<int16_t>>(f.voxelCount() + vol::kNativePadding, int16_t{0});
  for (size_t i = 0; i < f.voxelCount(); ++i) native[i] = std::isnan(f.data[i]) ? 0 : static_cast<int16_t>(f.data[i]);
  vol::updateRange(n);
  const int k = r::BrickGrid::kSize;
  for (const vol::Volume* v : {&f, &n}) {
    const r::BrickGrid b = r::buildBricks(*v);
    REQUIRE(b.bricks == (dims + k - 1) / k);
    for (int bz = 0; bz < b.bricks.z; ++bz)
      for (int by = 0; by < b.bricks.y; ++by)
        for (int bx = 0; bx < b.bricks.x; ++bx) {
          float lo = 1e30f, hi = -1e30f;  // brute force: every voxel of [b k, b k + k] clipped to the volume
          for (int z = bz * k; z <= std::min(bz * k + k, dims.z - 1); ++z)
            for (int y = by * k; y <= std::min(by * k + k, dims.y - 1); ++y)
              for (int x = bx * k; x <= std::min(bx * k + k, dims.x - 1); ++x)
                if (const float val = v->at(x, y, z); !std::isnan(val)) lo = std::min(lo, val), hi = std::max(hi, val);
          const size_t i = (static_cast<size_t>(bz) * b.bricks.y + by) * b.bricks.x + bx;
          CHECK(b.minV[i] == lo);
          CHECK(b.maxV[i] == hi);
        }
  }
}
