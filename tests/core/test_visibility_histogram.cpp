// The visibility histogram (render/visibility_histogram.h) by hand on a two-layer slab, and its sum against the
// picture's accumulated opacity.
#include <doctest/doctest.h>

#include <cmath>

#include "render_scene.h"
#include "vislab/render/visibility_histogram.h"
#include "vislab/util/error.h"
#include "vislab/volume/builtin.h"

namespace r = vislab::render;
namespace vol = vislab::volume;
namespace tf = vislab::tf;

TEST_CASE("visibility histogram: a slab's two layers, each sample's opacity times the transmittance before it") {
  // Value 1 on z 0..7 (opacity 0.1 a sample at step 1), value 2 on z 8..15 (opacity 0.2); seen along +z.
  const vol::Volume v = vol::makeVolume({4, 4, 16}, [](int, int, int z) { return z < 8 ? 1.0f : 2.0f; });
  const tf::TransferFunction1D t({{0.0f, {1, 0, 0, 0.0f}}, {1.0f, {1, 0, 0, 0.1f}}, {2.0f, {1, 0, 0, 0.2f}}});
  r::Scene sc = vislab::test::sceneOf(v, t);
  sc.tf = tf::makeTable(t, 0.0f, 2.0f, 4096);
  r::RenderSettings s;
  s.jitter = false;
  s.earlyTermination = 1.0f;
  const int w = 24, h = 24;
  const auto cam = r::cameraFromView(v.dims, "+z", 1.0f, true, w, h);  // from below: z = 0 first
  r::Image img;
  REQUIRE(r::renderImage(sc, s, cam, w, h, img));
  int hit = 0;
  double alpha = 0.0;
  for (const auto& p : img.pixels) hit += p.w > 0.0f, alpha += p.w;
  REQUIRE(hit > 0);
  // Bins of 0.5 over [0, 2]: the first layer's values in bin 2, the second's (at the top of the range) in bin 3.
  const r::VisibilityHistogram vh = r::visibilityHistogram(sc, s, cam, w, h, 4);
  CHECK(vh.pixels == w * h);
  CHECK(vh.lo == 0.0f);
  CHECK(vh.hi == 2.0f);
  const double first = 1.0 - std::pow(0.9, 8.0), second = std::pow(0.9, 8.0) * (1.0 - std::pow(0.8, 8.0));
  CHECK(vh.bins[0] == 0.0);
  CHECK(vh.bins[1] == 0.0);
  CHECK(vh.bins[2] / hit == doctest::Approx(first).epsilon(2e-3));
  CHECK(vh.bins[3] / hit == doctest::Approx(second).epsilon(2e-3));
  CHECK(vh.total() == doctest::Approx(alpha).epsilon(1e-5));  // the picture's accumulated opacity, pixel by pixel
  // With the ray jittered and the phantom's TF the sum still is the picture's opacity.
  const vol::Volume ph = vol::makeBuiltin("ct-phantom", 32);
  r::Scene sp = vislab::test::sceneOf(ph, tf::TransferFunction1D::courseDefault(ph.minValue, ph.maxValue));
  r::RenderSettings js;
  const auto cam2 = r::cameraFromAngles(ph.dims, 30.0f, 20.0f, 1.0f, false, 40, 30);
  REQUIRE(r::renderImage(sp, js, cam2, 40, 30, img));
  double a2 = 0.0;
  for (const auto& p : img.pixels) a2 += p.w;
  CHECK(r::visibilityHistogram(sp, js, cam2, 40, 30).total() == doctest::Approx(a2).epsilon(1e-4));
  s.mode = r::Mode::Mip;
  CHECK_THROWS_AS(r::visibilityHistogram(sc, s, cam, w, h), vislab::Error);
}
