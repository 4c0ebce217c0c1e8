// The ray recorder against rays known in closed form: a slab of constant value under a constant TF, an
// iso-surface at a known depth, empty bricks the march skips; and against castRay for every mode.
#include <doctest/doctest.h>

#include <cmath>

#include "render_scene.h"
#include "vislab/render/ray_trace.h"
#include "vislab/volume/bound_grid.h"
#include "vislab/volume/builtin.h"
#include "vislab/volume/gradient.h"

namespace r = vislab::render;
namespace vol = vislab::volume;
namespace tf = vislab::tf;
using vislab::test::sceneOf;

namespace {
// 4 x 4 x depth voxels: 1 for z in [from, to], 0 elsewhere.
vol::Volume slab(int depth, int from, int to) {
  return vol::makeVolume({4, 4, depth}, [=](int, int, int z) { return z >= from && z <= to ? 1.0f : 0.0f; });
}
const r::Ray kRay{{1.0f, 1.0f, -5.0f}, {0, 0, 1}};  // along +z through voxel centres: t = z + 5
}  // namespace

TEST_CASE("ray trace: a slab under a constant TF accumulates 1 - (1 - a)^k and stops where it should") {
  const auto v = slab(20, 5, 14);
  r::RenderSettings s;
  s.mode = r::Mode::Composite;
  SUBCASE("opacity 0.25: ten samples in the slab, then the ray leaves the box") {
    const auto sc = sceneOf(v, tf::TransferFunction1D({{0.0f, {1, 0, 0, 0}}, {1.0f, {1, 0, 0, 0.25f}}}));
    const r::RayTrace tr = r::traceRay(sc, s, kRay, 0.0f);
    REQUIRE(tr.samples.size() == 20);  // z = 0 .. 19
    for (int z = 0; z < 20; ++z) {
      const r::RaySample& x = tr.samples[z];
      INFO(z);
      CHECK(x.t == doctest::Approx(z + 5.0));
      CHECK(x.p.z == doctest::Approx(z));
      const int inside = std::clamp(z - 4, 0, 10);  // slab samples so far
      CHECK(x.value == doctest::Approx(z >= 5 && z <= 14 ? 1.0 : 0.0));
      CHECK(x.alpha == doctest::Approx(z >= 5 && z <= 14 ? 0.25 : 0.0));
      CHECK(x.acc.w == doctest::Approx(1.0 - std::pow(0.75, inside)).epsilon(1e-6));
      CHECK(x.acc.x == doctest::Approx(1.0 - std::pow(0.75, inside)).epsilon(1e-6));  // red, premultiplied
      CHECK(!x.skippedBefore);
    }
    CHECK(tr.stop == r::RayStop::LeftBox);
    CHECK(tr.stopT == doctest::Approx(24.0));
    CHECK(tr.color.w == doctest::Approx(1.0 - std::pow(0.75, 10)));
  }
  SUBCASE("opacity 0.5: early termination at the seventh slab sample (1 - 0.5^7 > 0.99)") {
    const auto sc = sceneOf(v, tf::TransferFunction1D({{0.0f, {1, 0, 0, 0}}, {1.0f, {1, 0, 0, 0.5f}}}));
    const r::RayTrace tr = r::traceRay(sc, s, kRay, 0.0f);
    REQUIRE(tr.samples.size() == 12);  // z = 0 .. 11
    CHECK(tr.samples.back().acc.w == doctest::Approx(1.0 - std::pow(0.5, 7)));
    CHECK(tr.stop == r::RayStop::EarlyTermination);
    CHECK(tr.stopT == doctest::Approx(11.0 + 5.0));
    const std::string csv = r::rayTraceCsv(tr);
    CHECK(csv.rfind("t,x,y,z,value,r,g,b,a,alpha,acc_r,acc_g,acc_b,acc_a,gradient,skipped\n", 0) == 0);
    CHECK(csv.find("\n5,1,1,0,0,") != std::string::npos);  // the first sample: t 5 at (1, 1, 0), value 0
    const std::string last = "# stop: early-termination at t=16\n";
    CHECK(csv.substr(csv.size() - last.size()) == last);
  }
}

TEST_CASE("ray trace: empty bricks are skipped as spans, and the next sample says so") {
  const auto v = slab(40, 20, 29);  // bricks z 0..8 and 8..16 hold only zeros
  auto sc = sceneOf(v, tf::TransferFunction1D({{0.0f, {1, 0, 0, 0}}, {1.0f, {1, 0, 0, 0.25f}}}));
  r::BrickGrid bricks = r::buildBricks(v);
  r::classifyBricks(bricks, sc.tf);
  sc.bricks = &bricks;
  r::RenderSettings s;
  const r::RayTrace tr = r::traceRay(sc, s, kRay, 0.0f);
  REQUIRE(!tr.skipped.empty());
  CHECK(tr.skipped.front().from == doctest::Approx(5.0));  // from z = 0
  REQUIRE(!tr.samples.empty());
  REQUIRE(tr.skipped.size() >= 3);  // two bricks before the slab, the rest after it
  CHECK(tr.skipped[1].from == doctest::Approx(tr.skipped[0].to));
  CHECK(tr.samples.front().skippedBefore);
  CHECK(tr.samples.front().t == doctest::Approx(tr.skipped[1].to));
  CHECK(tr.skipped.back().from > 29.0f + 5.0f);
  CHECK(tr.samples.front().p.z <= 20.0f);  // no slab sample is skipped
  CHECK(tr.samples.front().t > 5.0f);
  CHECK(tr.color == r::castRay(sc, s, kRay, 0.0f));  // the same result as the unrecorded march
}

TEST_CASE("ray trace: after a bound read that finds no jump, the next kBoundRecheckSamples samples read none") {
  // One voxel of 10 at (1, 1, 20) in zeros, a TF transparent up to 2, a ray along z at x = y = 1.9: its samples
  // weigh that voxel by 0.1 x 0.1 (at most 0.1, transparent-valued), but the bound (the maximum of the 4^3 cell
  // and 4 voxels below, 5 above: cell c covers z in [4c - 4, 4c + 8]) is 10 in cells 3 to 6, z in [12, 27]. From z = 0
  // the bound jumps 5 samples at a time (0, 5, 10); at z = 15 it finds the voxel, and it is read again every
  // kBoundRecheckSamples + 1 samples until a read past z = 27 jumps again.
  const auto v =
      vol::makeVolume({4, 4, 200}, [](int x, int y, int z) { return x == 1 && y == 1 && z == 20 ? 10.0f : 0.0f; });
  auto sc = sceneOf(v, tf::TransferFunction1D({{0.0f, {1, 1, 1, 0}}, {2.0f, {1, 1, 1, 0}}, {10.0f, {1, 1, 1, 0.6f}}}));
  REQUIRE(sc.tf.transparentBelow() > 1.9f);
  const vol::BoundGrid bound = vol::boundGrid(v);
  sc.skipBound = &bound;
  r::RenderSettings s;
  const r::Ray ray{{1.9f, 1.9f, -5.0f}, {0, 0, 1}};  // t = z + 5
  const r::RayTrace tr = r::traceRay(sc, s, ray, 0.0f);
  int again = 15;  // the reads after z = 15's: every kBoundRecheckSamples + 1 samples, the first past 27 jumps
  while (again <= 27) again += vol::kBoundRecheckSamples + 1;
  REQUIRE(again < 190);
  REQUIRE(tr.skipped.size() >= 4);
  for (int k = 0; k < 3; ++k) CHECK(tr.skipped[k].from == doctest::Approx(5.0 + 5 * k));  // z = 0, 5, 10
  CHECK(tr.skipped[3].from == doctest::Approx(again + 5.0));
  // Every sample from z = 15 to that read is taken.
  int taken = 0;
  for (const r::RaySample& x : tr.samples) taken += x.p.z >= 15.0f && x.p.z < static_cast<float>(again);
  CHECK(taken == again - 15);
  CHECK(tr.color == r::castRay(sc, s, ray, 0.0f));
}

TEST_CASE("ray trace: the iso-surface bracket and its bisection at the known crossing") {
  const auto v = slab(20, 10, 19);  // 0 up to z = 9, 1 from z = 10: trilinear crosses 0.5 at z = 9.5
  auto sc = sceneOf(v, tf::TransferFunction1D({{0.0f, {1, 1, 1, 0}}, {1.0f, {1, 1, 1, 1}}}));
  r::RenderSettings s;
  s.mode = r::Mode::Iso;
  s.isoValue = 0.5f;
  const r::RayTrace tr = r::traceRay(sc, s, kRay, 0.0f);
  CHECK(tr.stop == r::RayStop::Hit);
  CHECK(tr.bracketLo == doctest::Approx(9.0 + 5.0));
  CHECK(tr.bracketHi == doctest::Approx(10.0 + 5.0));
  REQUIRE(tr.bisection.size() == 1);  // the first midpoint is the crossing itself
  CHECK(tr.bisection[0] == doctest::Approx(9.5 + 5.0));
  CHECK(tr.stopT == doctest::Approx(9.5 + 5.0));
  CHECK(tr.samples.size() == 11);  // z = 0 .. 10
}

TEST_CASE("ray trace: every mode records the same result castRay returns") {
  const auto v = vol::makeBuiltin("ct-phantom", 24);
  auto sc = sceneOf(v, tf::TransferFunction1D({{v.minValue, {0, 0, 0, 0}}, {v.maxValue, {1, 0.8f, 0.6f, 0.4f}}}));
  const vol::GradientVolume g = vol::computeGradients(v);
  sc.gradients = &g;
  r::BrickGrid bricks = r::buildBricks(v);
  r::classifyBricks(bricks, sc.tf);
  sc.bricks = &bricks;
  const r::Ray ray{{-10.0f, 11.3f, 12.1f}, glm::normalize(glm::vec3(1.0f, 0.05f, -0.03f))};
  for (const r::ModeRow& row : r::modeTable()) {  // every mode
    r::RenderSettings s;
    const r::Mode mode = row.mode;
    s.mode = mode;
    s.shading = r::Shading::Phong;
    s.isoValue = 0.5f * (v.minValue + v.maxValue);
    CAPTURE(static_cast<int>(mode));
    const r::RayTrace tr = r::traceRay(sc, s, ray, 0.3f);
    CHECK(tr.color == r::castRay(sc, s, ray, 0.3f));
    CHECK(!tr.samples.empty());
    CHECK(tr.stop != r::RayStop::Missed);
    if (mode == r::Mode::Composite) CHECK(tr.samples.back().gradient > 0.0f);
  }
  const r::RayTrace miss = r::traceRay(sc, r::RenderSettings{}, r::Ray{{-10, -10, -10}, {-1, 0, 0}}, 0.0f);
  CHECK(miss.stop == r::RayStop::Missed);
  CHECK(miss.samples.empty());
}

TEST_CASE("ray trace: the gradient magnitude is recorded in every mode, shaded or not") {
  // f = 3 z: the central (and intermediate) differences are 3 inside; at the ends one-sided, 3 as well.
  const auto v = vol::makeVolume({4, 4, 12}, [](int, int, int z) { return 3.0f * static_cast<float>(z); });
  const auto sc = sceneOf(v, tf::TransferFunction1D({{0.0f, {1, 1, 1, 0}}, {36.0f, {1, 1, 1, 0.01f}}}));
  for (auto mode : {r::Mode::Mip, r::Mode::Average, r::Mode::Composite, r::Mode::Iso}) {
    CAPTURE(static_cast<int>(mode));
    r::RenderSettings s;
    s.mode = mode;
    s.isoValue = 1000.0f;  // never reached: the iso ray records every sample
    s.shading = r::Shading::None;
    const r::RayTrace tr = r::traceRay(sc, s, kRay, 0.0f);
    REQUIRE(tr.samples.size() >= 10);
    for (size_t k = 1; k + 1 < tr.samples.size(); ++k) CHECK(tr.samples[k].gradient == doctest::Approx(3.0));
  }
}
