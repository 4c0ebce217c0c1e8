// The lab's ParaView hand-off: a session's volume view as ParaView's data and script.
#include <doctest/doctest.h>

#include <string>

#include "../paraview_fixture.h"
#include "model/paraview_export.h"
#include "vislab/render/paraview_script.h"
#include "vislab/util/error.h"

namespace render = vislab::render;
using vislab::test::has;
using vislab::test::indexVolume;
using vislab::test::tmpPath;

TEST_CASE("paraview export: a session's view in world units, its TF as points, and what ParaView lacks listed") {
  const auto v = indexVolume();  // world box: x 10..14, y 20..26, z 30..34.5; centre (12, 23, 32.25)
  vislab::app::RaycasterSettings rs;
  rs.azimuth = 0.0f;  // looking along +y with +z up
  rs.elevation = 0.0f;
  rs.render.mode = render::Mode::Composite;
  rs.tfPoints = {{0.0f, {0, 0, 0, 0}}, {100.0f, {1.0f, 0.5f, 0.25f, 0.75f}}};
  rs.render.background = {0.1f, 0.2f, 0.3f};
  auto pv = vislab::app::paraViewViewOf(rs, v, 300, 200);
  CHECK(pv.mode == render::ParaViewMode::Composite);
  CHECK(pv.rgbPoints == std::vector<double>{0, 0, 0, 0, 100, 1.0, 0.5, 0.25});
  CHECK(pv.opacityPoints == std::vector<double>{0, 0, 0.5, 0, 100, 0.75, 0.5, 0});
  CHECK(pv.camera.focalPoint.x == doctest::Approx(12.0f));
  CHECK(pv.camera.focalPoint.y == doctest::Approx(23.0f));
  CHECK(pv.camera.focalPoint.z == doctest::Approx(32.25f));
  CHECK(pv.camera.position.x == doctest::Approx(12.0f));  // on the -y side, level with the centre
  CHECK(pv.camera.position.z == doctest::Approx(32.25f));
  CHECK(pv.camera.position.y < 20.0f);
  CHECK(pv.opacityUnitDistance == doctest::Approx(0.5f));  // the smallest spacing: the lab's step of 1
  CHECK(pv.background == glm::vec3(0.1f, 0.2f, 0.3f));
  CHECK(pv.skipped.empty());
  rs.render.mode = render::Mode::Mida;
  rs.render.shading = render::Shading::Gooch;
  rs.render.aoStrength = 0.5f;
  rs.render.clip = true;
  pv = vislab::app::paraViewViewOf(rs, v, 300, 200);
  CHECK(pv.skipped.size() == 4);
  CHECK(pv.mode == render::ParaViewMode::Composite);
  rs.render.mode = render::Mode::Slicer;
  rs.render.shading = render::Shading::Phong;
  pv = vislab::app::paraViewViewOf(rs, v, 300, 200);
  CHECK(pv.mode == render::ParaViewMode::Slice);
  CHECK(!pv.shade);  // the lab's slicer is unlit grey
  CHECK(pv.sliceOrigin.y == doctest::Approx(23.0f));
  CHECK(pv.sliceNormal.y == doctest::Approx(-1.0f));                     // towards the viewer
  CHECK(pv.rgbPoints == std::vector<double>{0, 0, 0, 0, 199, 1, 1, 1});  // the slicer's grey over the value range
  const std::string dir = tmpPath("export");
  vislab::app::exportForParaView(rs, v, {dir, 2, 300, 200, "test"});
  CHECK(std::filesystem::exists(dir + "/volume.pvti"));
  CHECK(std::filesystem::exists(dir + "/volume_1.vti"));
  CHECK(std::filesystem::exists(dir + "/view.py"));
  CHECK_THROWS_WITH_AS(vislab::app::exportForParaView(rs, v, {dir, 50, 300, 200, ""}), doctest::Contains("--pieces 50"),
                       vislab::Error);
}
