// The extensions of the volume renderer (issue 9) against values worked out by hand.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "render_scene.h"
#include "vislab/render/ambient_occlusion.h"
#include "vislab/render/raycaster.h"
#include "vislab/volume/histogram.h"
#include "vislab/volume/second_derivative.h"

namespace r = vislab::render;
namespace vol = vislab::volume;
namespace tf = vislab::tf;

TEST_CASE("Gooch cool-to-warm at N . L = 1, 0 and -1, and silhouette darkening") {
  r::RenderSettings s;  // k_blue 0.55, k_yellow 0.3, alpha 0.25, beta 0.5
  const glm::vec3 c(0.2f, 0.4f, 0.6f), n(0, 0, 1), v(0, 0, 1);
  // k_warm = (0.3, 0.3, 0) + 0.5 c = (0.4, 0.5, 0.3); k_cool = (0, 0, 0.55) + 0.25 c = (0.05, 0.1, 0.7).
  const glm::vec3 warm = r::shadeGooch(c, n, glm::vec3(0, 0, 1), v, s);
  CHECK(warm.x == doctest::Approx(0.4));
  CHECK(warm.y == doctest::Approx(0.5));
  CHECK(warm.z == doctest::Approx(0.3));
  const glm::vec3 cool = r::shadeGooch(c, n, glm::vec3(0, 0, -1), v, s);
  CHECK(cool.x == doctest::Approx(0.05));
  CHECK(cool.y == doctest::Approx(0.1));
  CHECK(cool.z == doctest::Approx(0.7));
  const glm::vec3 half = r::shadeGooch(c, n, glm::vec3(1, 0, 0), v, s);  // N . L = 0: the average
  CHECK(half.z == doctest::Approx(0.5));
  // Two-sided: a normal facing away from the eye is flipped first.
  CHECK(r::shadeGooch(c, -n, glm::vec3(0, 0, 1), v, s).x == doctest::Approx(0.4));
  // The parameters are used: k_yellow 0.8, beta 0 -> warm = (0.8, 0.8, 0).
  s.goochYellow = 0.8f;
  s.goochBeta = 0.0f;
  CHECK(r::shadeGooch(c, n, glm::vec3(0, 0, 1), v, s).x == doctest::Approx(0.8));
  // Silhouette darkening: x min(1, |N . V| / edge).
  s = r::RenderSettings{};
  s.goochEdge = 1.0f;
  const glm::vec3 oblique = glm::normalize(glm::vec3(1, 0, 1));  // |N . V| = 0.7071
  CHECK(r::shadeGooch(c, n, glm::vec3(0, 0, 1), oblique, s).x == doctest::Approx(0.4 * std::sqrt(0.5)));
  s.goochEdge = 0.5f;
  CHECK(r::shadeGooch(c, n, glm::vec3(0, 0, 1), oblique, s).x == doctest::Approx(0.4));
  CHECK(r::shadeGooch(c, n, glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), s).x == doctest::Approx(0.0));  // edge-on: black
}

using vislab::test::sceneOf;

TEST_CASE("MIDA: gamma -1 is compositing, +1 is MIP, and gamma 0 on a hand-worked ray") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0, 1);
  auto v = vol::makeVolume({9, 8, 7}, [&](int, int, int) { return u(rng); });
  v.data[0] = 0.0f;  // the range starts at 0, so MIP's value / max equals the grey TF's normalised value
  v.minValue = 0.0f;
  const tf::TransferFunction1D grey({{0.0f, {0, 0, 0, 1}}, {v.maxValue, {1, 1, 1, 1}}});
  const tf::TransferFunction1D soft({{0.0f, {1, 0, 0, 0.05f}}, {v.maxValue, {0, 0.5f, 1, 0.3f}}});
  const auto cam = r::cameraFromAngles(v.dims, 30, 20, 1.0f, false, 24, 24);
  r::RenderSettings s;
  s.step = 0.5f;
  s.emptySpaceSkipping = false;
  r::Image a, b;
  // gamma = -1 against the composite mode, with a TF that lets many samples through.
  const auto softScene = sceneOf(v, soft);
  s.mode = r::Mode::Composite;
  r::renderImage(softScene, s, cam, 24, 24, a);
  s.mode = r::Mode::Mida;
  s.midaGamma = -1.0f;
  r::renderImage(softScene, s, cam, 24, 24, b);
  for (size_t i = 0; i < a.pixels.size(); ++i)
    for (int k = 0; k < 4; ++k) REQUIRE(b.pixels[i][k] == doctest::Approx(a.pixels[i][k]).epsilon(1e-4));
  // gamma = +1 against the MIP mode, through a grey ramp with opacity 1.
  const auto greyScene = sceneOf(v, grey);
  s.mode = r::Mode::Mip;
  r::renderImage(greyScene, s, cam, 24, 24, a);
  s.mode = r::Mode::Mida;
  s.midaGamma = 1.0f;
  r::renderImage(greyScene, s, cam, 24, 24, b);
  for (size_t i = 0; i < a.pixels.size(); ++i)
    if (a.pixels[i].x > 0.0f)  // rays that hit the box
      for (int k = 0; k < 3; ++k) REQUIRE(b.pixels[i][k] == doctest::Approx(a.pixels[i][k]).epsilon(1e-3));

  // gamma = 0 on three samples 0.5, 1, 0 (normalised), white with alpha 0.5: beta = 1 - delta.
  // C1 = 0.5; C2 = 0.5 * 0.5 + (1 - 0.25) 0.5 = 0.625; C3 = 0.625 + 0.375 * 0.5 = 0.8125 (compositing: 0.875).
  const float slice[3] = {0.5f, 1.0f, 0.0f};
  const auto w = vol::makeVolume({3, 3, 3}, [&](int, int, int z) { return slice[z]; });
  const tf::TransferFunction1D white({{0.0f, {1, 1, 1, 0.5f}}, {1.0f, {1, 1, 1, 0.5f}}});
  r::RenderSettings m;
  m.mode = r::Mode::Mida;
  m.midaGamma = 0.0f;
  const auto ray = r::cameraFromView(w.dims, "+z", 1.0f, true, 3, 3).ray(1, 1, 3, 3);
  const glm::vec4 c = r::castRay(sceneOf(w, white), m, ray, 0.0f);
  CHECK(c.x == doctest::Approx(0.8125));
  CHECK(c.w == doctest::Approx(0.8125));
  m.mode = r::Mode::Composite;
  CHECK(r::castRay(sceneOf(w, white), m, ray, 0.0f).w == doctest::Approx(0.875));
}

TEST_CASE("ambient occlusion: empty, fully opaque, a uniform medium, the corner of an opaque box") {
  const glm::ivec3 dims(20, 20, 20);
  const size_t n = static_cast<size_t>(dims.x) * dims.y * dims.z;
  // Transparent everywhere: no occlusion.
  auto o = r::computeOcclusion(dims, std::vector<float>(n, 0.0f), 4.0f, 16, 1);
  for (float x : o.data) REQUIRE(x == 0.0f);
  // Nearly opaque everywhere (0.49: below the 'solid' threshold): the first step blocks 49%, the next ones the
  // rest of what passes: 1 - 0.51^4 from an inside point.
  o = r::computeOcclusion(dims, std::vector<float>(n, 0.49f), 4.0f, 16, 1);
  CHECK(o.at(10, 10, 10) == doctest::Approx(1.0 - std::pow(0.51, 4)));
  // A uniform medium of opacity 0.2, radius 3: 1 - 0.8^3 = 0.488 in every direction.
  o = r::computeOcclusion(dims, std::vector<float>(n, 0.2f), 3.0f, 16, 1);
  CHECK(o.at(10, 10, 10) == doctest::Approx(0.488));
  // The corner of a medium of opacity 0.4, radius 1 (one step): only the directions into the box (the
  // fraction (1/2)^k with k = the coordinates at 0) are blocked, so before smoothing f = 0.4 h(x) h(y) h(z)
  // with h(0) = 1/2, h(>= 1) = 1; the [1 2 1] / 4 pass (the border point counts itself for its missing
  // neighbour) makes h(0) = (3 / 2 + 1) / 4 = 0.625 on each axis: 0.4 x 0.625^3.
  const auto corner = r::computeOcclusion({40, 40, 40}, std::vector<float>(64000, 0.4f), 1.0f, 4096, 1);
  CHECK(corner.at(20, 20, 20) == doctest::Approx(0.4));
  CHECK(corner.at(0, 0, 0) == doctest::Approx(0.4 * 0.625 * 0.625 * 0.625).epsilon(0.02));
  CHECK(corner.at(0, 20, 20) == doctest::Approx(0.4 * 0.625).epsilon(0.02));
  // The grid is coarse for large volumes (at most 64 points per axis) and is sampled trilinearly.
  o = r::computeOcclusion({400, 20, 20}, std::vector<float>(400 * 20 * 20, 0.2f), 3.0f, 8, 0);
  CHECK(o.stride == 4);
  CHECK(o.dims == glm::ivec3(100, 5, 5));
  CHECK(o.sample({200.0f, 10.0f, 10.0f}) == doctest::Approx(0.488));
  // A flat opaque wall (z >= 10): from the voxel in front of it the whole sphere sees the wall in about half
  // the directions, the hemisphere facing down the gradient (away from the wall) nothing (the final
  // smoothing brings in a little of the unlit voxel behind it, whose discrete gradient is 0).
  const auto wall = vol::makeVolume(dims, [](int, int, int z) { return z >= 10 ? 1.0f : 0.0f; });
  const auto wallG = vol::computeGradients(wall);
  const auto wallA = r::voxelOpacityIso(wall, 0.5f);
  CHECK(r::computeOcclusion(dims, wallA, 6.0f, 64, 1).at(10, 10, 9) > 0.3f);
  const auto wallO = r::computeOcclusion(dims, wallA, 6.0f, 64, 1, &wallG);
  CHECK(wallO.at(10, 10, 9) < 0.15f);
  // The wall's own voxels take the value seen from the outside, so the surface between does not band.
  CHECK(wallO.at(10, 10, 10) == doctest::Approx(wallO.at(10, 10, 9)).epsilon(0.5));
  // Fibonacci directions are unit vectors that balance out.
  glm::vec3 sum(0.0f);
  for (const auto& d : r::sphereDirections(64)) {
    CHECK(glm::length(d) == doctest::Approx(1.0));
    sum += d;
  }
  CHECK(glm::length(sum) < 0.5f);
}

TEST_CASE("ambient occlusion darkens the lit colour by 1 - strength x occlusion, and nothing when off") {
  const auto v = vol::makeVolume({8, 8, 8}, [](int, int, int z) { return z >= 4 ? 1.0f : 0.0f; });
  r::Scene sc;
  sc.volume = &v;
  sc.tf = tf::makeTable(tf::TransferFunction1D({{0.0f, {1, 1, 1, 0}}, {1.0f, {1, 1, 1, 1}}}), 0.0f, 1.0f);
  r::OcclusionVolume half;
  half.dims = {8, 8, 8};
  half.data.assign(512, 0.5f);
  sc.occlusion = &half;
  r::RenderSettings s;
  s.mode = r::Mode::Iso;
  s.isoValue = 0.5f;
  s.isoColor = {1.0f, 0.5f, 0.25f};
  const auto ray = r::cameraFromView(v.dims, "+z", 1.0f, true, 8, 8).ray(4, 4, 8, 8);
  CHECK(r::castRay(sc, s, ray, 0.0f).x == doctest::Approx(1.0));  // strength 0: off
  s.aoStrength = 0.6f;
  const glm::vec4 c = r::castRay(sc, s, ray, 0.0f);
  CHECK(c.x == doctest::Approx(0.7));
  CHECK(c.y == doctest::Approx(0.35));
  // Compositing: the opaque slab's first sample, darkened the same way.
  s.mode = r::Mode::Composite;
  CHECK(r::castRay(sc, s, ray, 0.0f).x == doctest::Approx(0.7));
}

TEST_CASE("second directional derivative along the gradient: quadratics, a linear field, an edge") {
  // f = x^2: central differences are exact, g = 2x, H_xx = 2, so f'' = 2 away from the border.
  const auto q = vol::makeVolume({10, 4, 4}, [](int x, int, int) { return static_cast<float>(x * x); });
  const auto dq = vol::computeSecondDerivative(vol::computeGradients(q));
  for (int x = 2; x <= 7; ++x) CHECK(dq.at(x, 2, 2) == doctest::Approx(2.0));
  // f = x^2 + y^2 (a paraboloid): g^T diag(2, 2, 0) g / |g|^2 = 2 in every direction.
  const auto p = vol::makeVolume({9, 9, 3}, [](int x, int y, int) { return static_cast<float>(x * x + y * y); });
  const auto dp = vol::computeSecondDerivative(vol::computeGradients(p));
  for (int y = 2; y <= 6; ++y)
    for (int x = 2; x <= 6; ++x) CHECK(dp.at(x, y, 1) == doctest::Approx(2.0));
  CHECK(vol::sampleSecondDerivative(dp, {3.5f, 4.25f, 1.0f}) == doctest::Approx(2.0));
  // A linear field has no curvature; a constant one no gradient (f'' = 0 by definition).
  // (Inside: the border's one-sided gradients make the border voxels' own differences inexact.)
  const auto l = vol::makeVolume({7, 7, 7}, [](int x, int y, int z) { return 2.0f * x - y + 0.5f * z; });
  const auto dl = vol::computeSecondDerivative(vol::computeGradients(l));
  for (int z = 2; z <= 4; ++z)
    for (int y = 2; y <= 4; ++y)
      for (int x = 2; x <= 4; ++x) CHECK(dl.at(x, y, z) == doctest::Approx(0.0));
  const auto c = vol::makeVolume({4, 4, 4}, [](int, int, int) { return 3.0f; });
  for (float d : vol::computeSecondDerivative(vol::computeGradients(c)).data) CHECK(d == 0.0f);
  // A smooth rising edge (tanh): f'' > 0 on the low side, ~0 at the centre, < 0 on the high side.
  const auto e = vol::makeVolume({21, 3, 3}, [](int x, int, int) { return std::tanh((x - 10.0f) / 3.0f); });
  const auto de = vol::computeSecondDerivative(vol::computeGradients(e));
  CHECK(de.at(7, 1, 1) > 0.0f);
  CHECK(de.at(10, 1, 1) == doctest::Approx(0.0).epsilon(1e-6));
  CHECK(de.at(13, 1, 1) < 0.0f);
  // The axis' scale is the 99th percentile of |f''| (here: near the largest of the 189 values).
  CHECK(de.maxAbs > 0.0f);
  size_t below = 0;
  for (float d : de.data) below += std::fabs(d) <= de.maxAbs;
  CHECK(below >= static_cast<size_t>(0.98 * de.data.size()));
  // The third histogram projection counts every voxel once.
  const auto h = vol::histogramValueSecond(e, de, 16, 8);
  double total = 0;
  for (double c : h.counts) total += c;
  CHECK(total == doctest::Approx(21 * 9));
  CHECK(h.gradientHi == doctest::Approx(de.maxAbs));
}

TEST_CASE("2D TF third axis: a widget acts only inside its f'' band") {
  tf::Widget2D w;
  w.shape = tf::WidgetShape::Rectangle;
  w.intensity = 5.0f;
  w.radius = 1.0f;
  w.color = {1, 0, 0, 0.8f};
  w.secondLo = -0.2f;
  w.secondHi = 0.2f;
  CHECK(tf::widgetOpacity(w, 5.0f, 0.5f, 1.0f, 1.0f, 10.0f) == doctest::Approx(0.8));   // f''/max = 0.1
  CHECK(tf::widgetOpacity(w, 5.0f, 0.5f, 1.0f, 5.0f, 10.0f) == doctest::Approx(0.0));   // 0.5: outside
  CHECK(tf::widgetOpacity(w, 5.0f, 0.5f, 1.0f, -3.0f, 10.0f) == doctest::Approx(0.0));  // -0.3: outside
  CHECK(tf::widgetOpacity(w, 5.0f, 0.5f, 1.0f, 5.0f, 0.0f) == doctest::Approx(0.8));    // no third axis
  w.secondLo = 0.5f;  // beyond the axis' scale counts as its end: a band up to 1 keeps the outliers
  w.secondHi = 1.0f;
  CHECK(tf::widgetOpacity(w, 5.0f, 0.5f, 1.0f, 30.0f, 10.0f) == doctest::Approx(0.8));
  w.secondLo = -0.2f;
  w.secondHi = 0.2f;
  const auto back = tf::parseTf2d(tf::tf2dToJson(tf::TransferFunction2D{{w}}), "round trip");
  REQUIRE(back.widgets.size() == 1);
  CHECK(back.widgets[0].secondLo == doctest::Approx(-0.2));
  CHECK(back.widgets[0].secondHi == doctest::Approx(0.2));
}
