// A segmentation as a mask of the ray casters (render::Scene::keep, volume::labelIndices): what each mode makes of
// the samples left out, by hand on a ramp along z.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "render_scene.h"
#include "vislab/io/volume_io.h"
#include "vislab/render/ray_trace.h"
#include "vislab/render/raycaster.h"
#include "vislab/surface/label_surfaces.h"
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
  const vol::Volume keep = vol::labelIndices(rp.seg, one, rp.v);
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
  const vol::Volume keep2 = vol::labelIndices(rp.seg, two, rp.v);
  sc.keep = &keep2;
  s.mode = r::Mode::Mip;
  CHECK(r::castRay(sc, s, rp.ray, 0.0f).x == doctest::Approx(1.0f));
  const std::vector<int> none = {7};
  const vol::Volume keep7 = vol::labelIndices(rp.seg, none, rp.v);
  sc.keep = &keep7;
  CHECK(r::castRay(sc, s, rp.ray, 0.0f).x == 0.0f);
  s.mode = r::Mode::Composite;
  CHECK(r::castRay(sc, s, rp.ray, 0.0f).w == 0.0f);
  // Every label (an empty list): z 3..6 and 10..15.
  const vol::Volume all = vol::labelIndices(rp.seg, {}, rp.v);
  sc.keep = &all;
  CHECK(r::castRay(sc, s, rp.ray, 0.0f).w == doctest::Approx(1.0f - std::pow(0.9f, 10.0f)));
}

TEST_CASE("label mask on another grid: the segmentation's nearest voxel through both affines") {
  Ramp rp;
  // The segmentation at half the resolution, 2 x 2 x 8 voxels of spacing 2 (voxel k covers z 2k - 0.5 .. 2k + 1.5):
  // label 1 in its voxels 2 and 3, the scan's z = 4 .. 7.
  vol::Volume coarse = vol::makeVolume({2, 2, 8}, [](int, int, int z) { return z == 2 || z == 3 ? 1.0f : 0.0f; });
  coarse.geometry = vol::geometryFrom({2.0, 2.0, 2.0}, glm::dmat3(1.0), {0.0, 0.0, 0.0}, false, "coarse");
  const vol::Volume keep = vol::labelIndices(coarse, {}, rp.v);
  for (int z = 0; z < 16; ++z) {
    CAPTURE(z);
    const int k = static_cast<int>(std::round(z / 2.0));  // the coarse voxel nearest the scan's z
    CHECK((keep.at(1, 1, z) == 1.0f) == (k == 2 || k == 3));
  }
  CHECK(keep.at(3, 3, 0) == 0.0f);  // x = 3 is coarse 1.5: rounds to 2, outside its 2 voxels: not kept
}

TEST_CASE("labels over the slicer: each label's fill and outline by hand, on the ramp") {
  Ramp rp;
  const std::vector<int> order = {2, 1};  // index 1 is label 2, index 2 label 1
  const vol::Volume idx = vol::labelIndices(rp.seg, order, rp.v);
  CHECK(idx.type == "uint8");
  CHECK(idx.at(1, 1, 12) == 1.0f);
  CHECK(idx.at(1, 1, 4) == 2.0f);
  CHECK(idx.at(1, 1, 8) == 0.0f);
  r::SliceLabels sl{&idx, {{0, 1, 0, 1}, {1, 0, 0, 0.5f}}, r::LabelOverlay::Both, 0.4f};
  const glm::vec3 y(0, 1, 0), z(0, 0, 1);  // a plane across x (render::planeSteps gives y and z for it)
  glm::vec3 u, w;
  r::planeSteps({2, 0, 0}, u, w);
  CHECK(glm::abs(u) + glm::abs(w) == y + z);
  CHECK(glm::dot(u, w) == 0.0f);
  r::planeSteps({0, 0, -1}, u, w);  // across z: x and y
  CHECK(glm::abs(u) + glm::abs(w) == glm::vec3(1, 1, 0));
  auto at = [&](glm::vec3 p) { return r::sliceLabelColor(sl, p, y, z); };
  CHECK(at({1, 1, 4}) == glm::vec4(1, 0, 0, 0.4f * 0.5f));  // inside label 1: the fill times its opacity
  CHECK(at({1.4f, 1.2f, 3.6f}) == at({1, 1, 4}));           // the nearest voxel
  CHECK(at({1, 1, 3}) == glm::vec4(1, 0, 0, 0.5f));         // z = 2 is no label: the outline, at the opacity
  CHECK(at({0, 1, 4}) == glm::vec4(1, 0, 0, 0.4f * 0.5f));  // the grid's edge is no border
  CHECK(at({1, 1, 10}) == glm::vec4(0, 1, 0, 1));           // label 2 beside z = 9's background
  CHECK(at({1, 1, 15}) == glm::vec4(0, 1, 0, 0.4f));        // the last slice: inside
  CHECK(at({1, 1, 8}).w == 0.0f);                           // no label
  // On a plane across z the outline is the label's edge within that plane: z = 3 beside z = 2 is inside it.
  CHECK(r::sliceLabelColor(sl, {1, 1, 3}, {1, 0, 0}, y) == glm::vec4(1, 0, 0, 0.2f));
  sl.overlay = r::LabelOverlay::Outline;
  CHECK(at({1, 1, 4}).w == 0.0f);
  CHECK(at({1, 1, 3}).w == 0.5f);
  sl.overlay = r::LabelOverlay::Fill;
  CHECK(at({1, 1, 3}).w == doctest::Approx(0.2f));
  sl.overlay = r::LabelOverlay::None;
  CHECK(at({1, 1, 3}).w == 0.0f);

  // The slicer blends it over its grey: a ray along x meets the plane x = 1.5 at (1.5, 1.5, 4), voxel (2, 2, 4) of
  // label 1, value 4 of 0..15.
  const tf::TransferFunction1D t({{0.0f, {1, 1, 1, 0.1f}}, {15.0f, {1, 1, 1, 0.1f}}});
  auto sc = vislab::test::sceneOf(rp.v, t);
  sl.overlay = r::LabelOverlay::Both;
  sc.sliceLabels = &sl;
  r::RenderSettings s;
  s.mode = r::Mode::Slicer;
  const r::Ray across{{-5.0f, 1.5f, 4.0f}, {1, 0, 0}};
  const glm::vec4 c = r::castRay(sc, s, across, 0.0f);
  const float g = 4.0f / 15.0f, a = 0.2f;
  CHECK(c.x == doctest::Approx(g * (1 - a) + a));
  CHECK(c.y == doctest::Approx(g * (1 - a)));
  CHECK(c.z == doctest::Approx(g * (1 - a)));
  CHECK(c.w == 1.0f);
  s.mode = r::Mode::Mip;  // other modes leave it out
  CHECK(r::castRay(sc, s, across, 0.0f).y == doctest::Approx(r::castRay(sc, s, across, 0.0f).x));
}

TEST_CASE("labels on the grid: past 255 labels the indices are 16-bit, and a mask of them counts as one of bytes") {
  // 300 labels: label l on the voxels x = l - 1 of a 300 x 1 x 2 grid; the list in reverse.
  const vol::Volume seg = vol::makeVolume({300, 1, 2}, [](int x, int, int) { return static_cast<float>(x + 1); });
  std::vector<int> list;
  for (int l = 300; l >= 1; --l) list.push_back(l);
  const vol::Volume idx = vol::labelIndices(seg, list, seg);
  CHECK(idx.type == "uint16");
  CHECK(idx.at(0, 0, 0) == 300.0f);  // label 1 is the list's last
  CHECK(idx.at(299, 0, 1) == 1.0f);
  CHECK(vol::labelIndices(seg, {}, seg).at(41, 0, 0) == 42.0f);  // every label, ascending
  const std::vector<int> six = {6};
  const vol::Volume bytes = vol::labelIndices(seg, six, seg);
  CHECK(bytes.type == "uint8");
  CHECK(bytes.at(5, 0, 0) == 1.0f);
  CHECK(bytes.at(6, 0, 0) == 0.0f);
  // The 16-bit mask keeps what the byte one keeps: MIP along x over f = x keeps label 6's voxel (x = 5) alone, the
  // samples nearest it (within half a voxel).
  const vol::Volume v = vol::makeVolume({300, 1, 2}, [](int x, int, int) { return static_cast<float>(x); });
  std::vector<int> absent(299);
  for (int i = 0; i < 299; ++i) absent[size_t(i)] = 1001 + i;  // labels the segmentation lacks, then 6
  absent.push_back(6);
  const vol::Volume wide = vol::labelIndices(seg, absent, seg);
  REQUIRE(wide.type == "uint16");
  CHECK(wide.at(5, 0, 0) == 300.0f);
  const tf::TransferFunction1D t({{0.0f, {1, 1, 1, 0.1f}}, {299.0f, {1, 1, 1, 0.1f}}});
  auto sc = vislab::test::sceneOf(v, t);
  r::RenderSettings s;
  s.mode = r::Mode::Mip;
  const r::Ray along{{-3.0f, 0.0f, 0.5f}, {1, 0, 0}};
  for (const vol::Volume* keep : {&bytes, &wide}) {
    sc.keep = keep;
    const float mip = r::castRay(sc, s, along, 0.0f).x * 299.0f;
    CHECK(mip > 4.99f);  // 5 times 1 / 299 rounded
    CHECK(mip < 5.5f);
  }
}

TEST_CASE("a segmentation on another grid: resampled to the scan's with a note; outside it, a note of that") {
  Ramp rp;
  const std::string path = (std::filesystem::temp_directory_path() / "vislab_grid_note.nii").string();
  vislab::io::writeVolume(path, rp.seg);  // the scan's own grid: no note
  CHECK(vislab::surface::readSegmentation(path, "", "", false, &rp.v, {}).gridNote.empty());
  vol::Volume coarse = vol::makeVolume({2, 2, 8}, [](int, int, int z) { return z == 2 ? 1.0f : 0.0f; });
  coarse.geometry = vol::geometryFrom({2.0, 2.0, 2.0}, glm::dmat3(1.0), {0.0, 0.0, 0.0}, false, "coarse");
  vislab::io::writeVolume(path, coarse);
  auto sg = vislab::surface::readSegmentation(path, "", "", false, &rp.v, {});
  CHECK(sg.gridNote.find("resampled") != std::string::npos);
  CHECK(sg.onGrid.at(1, 1, 4) == 1.0f);  // coarse voxel 2 is the scan's z = 4
  coarse.geometry = vol::geometryFrom({2.0, 2.0, 2.0}, glm::dmat3(1.0), {500.0, 0.0, 0.0}, false, "far");
  vislab::io::writeVolume(path, coarse);
  sg = vislab::surface::readSegmentation(path, "", "", false, &rp.v, {});
  CHECK(sg.gridNote.find("falls on") != std::string::npos);
  std::filesystem::remove(path);
}
