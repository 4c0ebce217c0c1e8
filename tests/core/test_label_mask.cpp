// A segmentation as a mask of the ray casters (render::Scene::keep, volume::keptLabels): what each mode makes of
// the samples left out, by hand on a ramp along z.
#include <doctest/doctest.h>

#include <cmath>

#include "render_scene.h"
#include "vislab/render/ray_trace.h"
#include "vislab/render/raycaster.h"
#include "vislab/volume/labels.h"

namespace r = vislab::render;
namespace vol = vislab::volume;
namespace tf = vislab::tf;

namespace {
// f = z on 4 x 4 x 16 voxels; labels 1 on z 3..6, 2 on z 10..15, 0 elsewhere.
struct Ramp {
  vol::Volume v = vol::makeVolume({4, 4, 16}, [](int, int, int z) { return static_cast<float>(z); });
  vol::Volume seg = vol::makeVolume({4, 4, 16}, [](int, int, int z) {
    return z >= 3 && z <= 6 ? 1.0f : z >= 10 ? 2.0f : 0.0f;
  });
  r::Ray ray{{1.5f, 1.5f, -5.0f}, {0, 0, 1}};
};
}  // namespace

TEST_CASE("label mask: compositing, MIP, average, iso and the slicer count the kept samples alone") {
  Ramp rp;
  const std::vector<int> one = {1};
  const vol::Volume keep = vol::keptLabels(rp.seg, one, rp.v);
  CHECK(keep.dims == rp.v.dims);
  CHECK(keep.at(0, 0, 3) == 1.0f);
  CHECK(keep.at(0, 0, 7) == 0.0f);
  const tf::TransferFunction1D t({{0.0f, {1, 1, 1, 0.1f}}, {15.0f, {1, 1, 1, 0.1f}}});
  auto sc = vislab::test::sceneOf(rp.v, t);
  sc.keep = &keep;
  r::RenderSettings s;
  s.earlyTermination = 1.0f;
  // Compositing: the samples at z = 3, 4, 5, 6 alone, 0.1 each.
  CHECK(r::castRay(sc, s, rp.ray, 0.0f).w == doctest::Approx(1.0f - std::pow(0.9f, 4.0f)));
  // MIP: the largest kept sample, 6 of 15; average: their mean 4.5.
  s.mode = r::Mode::Mip;
  CHECK(r::castRay(sc, s, rp.ray, 0.0f).x == doctest::Approx(6.0f / 15.0f));
  s.mode = r::Mode::Average;
  CHECK(r::castRay(sc, s, rp.ray, 0.0f).x == doctest::Approx(4.5f / 15.0f));
  // Iso at 1.5: the first kept sample above it, z = 3 (without bisection: it would refine into the voxels left out).
  s.mode = r::Mode::Iso;
  s.isoValue = 1.5f;
  s.bisection = false;
  const r::RayTrace trace = r::traceRay(sc, s, rp.ray, 0.0f);
  CHECK(trace.stop == r::RayStop::Hit);
  CHECK(trace.stopT == doctest::Approx(8.0f));  // z = 3 is 8 from the ray's start at z = -5
  // Label 2 alone: MIP 15; nothing kept: the background in MIP (black) and compositing (no opacity).
  const std::vector<int> two = {2};
  const vol::Volume keep2 = vol::keptLabels(rp.seg, two, rp.v);
  sc.keep = &keep2;
  s.mode = r::Mode::Mip;
  CHECK(r::castRay(sc, s, rp.ray, 0.0f).x == doctest::Approx(1.0f));
  const std::vector<int> none = {7};
  const vol::Volume keep7 = vol::keptLabels(rp.seg, none, rp.v);
  sc.keep = &keep7;
  CHECK(r::castRay(sc, s, rp.ray, 0.0f).x == 0.0f);
  s.mode = r::Mode::Composite;
  CHECK(r::castRay(sc, s, rp.ray, 0.0f).w == 0.0f);
  // Every label (an empty list): z 3..6 and 10..15.
  const vol::Volume all = vol::keptLabels(rp.seg, {}, rp.v);
  sc.keep = &all;
  CHECK(r::castRay(sc, s, rp.ray, 0.0f).w == doctest::Approx(1.0f - std::pow(0.9f, 10.0f)));
}

TEST_CASE("label mask on another grid: the segmentation's nearest voxel through both affines") {
  Ramp rp;
  // The segmentation at half the resolution, 2 x 2 x 8 voxels of spacing 2 (voxel k covers z 2k - 0.5 .. 2k + 1.5):
  // label 1 in its voxels 2 and 3, the scan's z = 4 .. 7.
  vol::Volume coarse = vol::makeVolume({2, 2, 8}, [](int, int, int z) { return z == 2 || z == 3 ? 1.0f : 0.0f; });
  coarse.geometry = vol::geometryFrom({2.0, 2.0, 2.0}, glm::dmat3(1.0), {0.0, 0.0, 0.0}, false, "coarse");
  const vol::Volume keep = vol::keptLabels(coarse, {}, rp.v);
  for (int z = 0; z < 16; ++z) {
    CAPTURE(z);
    const int k = static_cast<int>(std::round(z / 2.0));  // the coarse voxel nearest the scan's z
    CHECK((keep.at(1, 1, z) == 1.0f) == (k == 2 || k == 3));
  }
  CHECK(keep.at(3, 3, 0) == 0.0f);  // x = 3 is coarse 1.5: rounds to 2, outside its 2 voxels: not kept
}
