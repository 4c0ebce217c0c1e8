// The lab's ParaView hand-off: a session's volume view as ParaView's data and script.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "../paraview_fixture.h"
#include "model/paraview_export.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_io.h"
#include "vislab/io/volume_series.h"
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
  vislab::app::ParaViewExport e;
  e.dir = dir, e.pieces = 2, e.width = 300, e.height = 200;
  vislab::app::exportForParaView(rs, v, e);
  CHECK(std::filesystem::exists(dir + "/volume.pvti"));
  CHECK(std::filesystem::exists(dir + "/volume_1.vti"));
  CHECK(std::filesystem::exists(dir + "/view.py"));
  CHECK_THROWS_WITH_AS(vislab::app::exportForParaView(rs, v, (e.pieces = 50, e)), doctest::Contains("--pieces 50"),
                       vislab::Error);
}

TEST_CASE("paraview export: a series as a .pvd and the lab's movie as camera keyframes and a time-step track") {
  namespace fs = std::filesystem;
  const auto v = indexVolume();  // centre (12, 23, 32.25)
  const std::string dir = tmpPath("movie");
  fs::remove_all(dir);
  fs::create_directories(dir);
  vislab::io::VolumeSeries series;
  for (int k = 0; k < 3; ++k) {
    const std::string file = dir + "/in_" + std::to_string(k) + ".nrrd";
    vislab::io::writeVolume(file, v);
    series.frames.push_back({file, -1, 0.25 * k * k});  // times 0, 0.25, 1
  }
  vislab::app::RaycasterSettings rs;
  rs.render.mode = render::Mode::Composite;
  rs.elevation = 0.0f;
  rs.frame = 1;
  vislab::app::ParaViewExport e;
  e.dir = dir + "/out", e.width = 300, e.height = 200, e.series = &series, e.seconds = 2.0, e.fps = 2;
  for (int k = 0; k < 4; ++k) {  // a quarter turn a frame, the series' frames 0, 0, 1, 2
    vislab::app::RaycasterSettings f = rs;
    f.azimuth = 90.0f * k;
    f.frame = std::max(0, k - 1);
    e.movie.push_back(f);
  }
  auto pv = vislab::app::exportForParaView(rs, v, e);
  CHECK(pv.dataFile == "volume.pvd");
  CHECK(fs::exists(dir + "/out/volume_0002.vti"));
  const auto back = vislab::io::openSeries(dir + "/out/volume.pvd");
  REQUIRE(back.size() == 3);
  CHECK(back.frames[2].time == 1.0);
  CHECK(pv.animation.series);
  CHECK(pv.animation.stillTime == 0.25);  // the session's frame 1
  CHECK(pv.animation.frames == 4);
  CHECK(pv.animation.dataTimes == std::vector<double>{0.0, 0.0, 0.25, 1.0});
  REQUIRE(pv.animation.cameras.size() == 4);
  // A quarter turn about +z between frames, at one distance from the focal point, level with it.
  const glm::vec3 c(12.0f, 23.0f, 32.25f);
  const glm::vec3 d0 = pv.animation.cameras[0].position - c;
  for (int k = 1; k < 4; ++k) {
    const glm::vec3 d = pv.animation.cameras[k].position - c, p = pv.animation.cameras[k - 1].position - c;
    CHECK(glm::length(d) == doctest::Approx(glm::length(d0)).epsilon(1e-5));
    CHECK(d.z == doctest::Approx(0.0f).scale(glm::length(d0)));
    CHECK(glm::dot(d, p) == doctest::Approx(0.0f).scale(glm::dot(d0, d0)));  // perpendicular to the frame before
  }
  CHECK(pv.skipped.empty());
  const auto bytes = vislab::io::readFileBytes(dir + "/out/view.py");
  const std::string script(bytes.begin(), bytes.end());
  CHECK(has(script, "scene.NumberOfFrames = 4"));
  CHECK(has(script, "scene.EndTime = 1.5"));  // frame 3 at t = 2 x 3 / 4
  CHECK(has(script, "movie_times = [0, 0, 0.25, 1]"));
  // A TF the lab animates is held in ParaView's movie, and said so.
  e.movie[2].tfPoints = {{0.0f, {0, 0, 0, 0}}, {100.0f, {1, 1, 1, 1}}};
  pv = vislab::app::exportForParaView(rs, v, e);
  REQUIRE(pv.skipped.size() == 1);
  CHECK(has(pv.skipped[0], "the transfer functions"));
}
