// The ParaView hand-off: the script's text for each mode and the .pvti pieces. The pictures themselves are held
// against pvbatch in tests/paraview/export_vs_paraview.py (make test-paraview).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "vislab/io/volume_io.h"
#include "vislab/render/paraview_script.h"
#include "vislab/util/error.h"

#ifdef VISLAB_HAVE_APP_STATE
#include "paraview_export.h"
#endif

namespace io = vislab::io;
namespace render = vislab::render;

namespace {
std::string tmpPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "vislab_paraview_tests";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}
// A 5 x 4 x 10 volume whose voxel is its linear index; spacing 1 x 2 x 0.5, origin (10, 20, 30).
vislab::volume::Volume indexVolume() {
  vislab::volume::Volume v;
  v.dims = {5, 4, 10};
  v.data.resize(200);
  for (size_t i = 0; i < v.data.size(); ++i) v.data[i] = static_cast<float>(i);
  v.geometry.spacing = {1.0, 2.0, 0.5};
  v.geometry.origin = {10.0, 20.0, 30.0};
  vislab::volume::updateRange(v);
  return v;
}
bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
}  // namespace

TEST_CASE("pvti: the pieces split the cell layers evenly, share one plane, and read back as the volume") {
  const auto e = io::pieceExtents(10, 3);  // 9 cell layers: 3 each, points 0..3, 3..6, 6..9
  REQUIRE(e.size() == 3);
  CHECK(e[0] == glm::ivec2(0, 3));
  CHECK(e[1] == glm::ivec2(3, 6));
  CHECK(e[2] == glm::ivec2(6, 9));
  const auto f = io::pieceExtents(10, 4);  // 9 layers into 4: 2, 2, 2, 3 (floor of k * 9 / 4)
  CHECK(f[0] == glm::ivec2(0, 2));
  CHECK(f[3] == glm::ivec2(6, 9));
  CHECK_THROWS_AS(io::pieceExtents(10, 10), vislab::Error);
  CHECK_THROWS_AS(io::pieceExtents(10, 0), vislab::Error);
  const auto v = indexVolume();
  const std::string path = tmpPath("pieces.pvti");
  io::writePvti(path, v, 3);
  for (int k = 0; k < 3; ++k) CHECK(std::filesystem::exists(tmpPath("pieces_" + std::to_string(k) + ".vti")));
  const auto piece = io::readVolume(tmpPath("pieces_1.vti"));  // planes 3..6: voxels from 3 * 20 on
  CHECK(piece.dims == glm::ivec3(5, 4, 4));
  CHECK(piece.data[0] == 60.0f);
  CHECK(piece.geometry.origin.z == doctest::Approx(30.0 + 3 * 0.5));  // the piece lands where it is in the whole
  const auto back = io::readVolume(path);
  CHECK(back.dims == v.dims);
  CHECK(std::equal(back.data.begin(), back.data.end(), v.data.begin()));
  CHECK(back.geometry.spacing == v.geometry.spacing);
  CHECK(back.geometry.origin == v.geometry.origin);
  // A .pvti whose pieces leave a plane out is refused.
  std::ofstream(tmpPath("gap.pvti"))
      << "<VTKFile type=\"PImageData\"><PImageData WholeExtent=\"0 4 0 3 0 9\">"
         "<Piece Extent=\"0 4 0 3 0 3\" Source=\"pieces_0.vti\"/></PImageData></VTKFile>";
  CHECK_THROWS_WITH_AS(io::readVolume(tmpPath("gap.pvti")), doctest::Contains("no piece covers plane z = 4"),
                       vislab::Error);
}

TEST_CASE("paraview script: the camera goes in after the first Render, MIP through the raw blend mode") {
  render::ParaViewView pv;
  pv.dataFile = "volume.pvti";
  pv.mode = render::ParaViewMode::Mip;
  pv.rgbPoints = {0, 0, 0, 0, 100, 1, 1, 1};
  pv.opacityPoints = {0, 1, 0.5, 0, 100, 1, 0.5, 0};
  pv.camera.position = {1, 2, 3};
  pv.camera.focalPoint = {4, 5, 6};
  pv.background = {0.25f, 0.5f, 1.0f};
  pv.width = 640;
  pv.height = 480;
  pv.skipped = {"ambient occlusion (strength 0.5)"};
  const std::string s = render::paraViewScript(pv);
  CHECK(has(s, "OpenDataFile(os.path.join(here, \"volume.pvti\"))"));
  CHECK(has(s, "default=\"640x480\""));
  CHECK(has(s, "view.Background = [0.25, 0.5, 1]"));
  CHECK(has(s, "lut.RGBPoints = [0, 0, 0, 0,\n    100, 1, 1, 1]"));
  CHECK(has(s, "pwf.Points = [0, 1, 0.5, 0,\n    100, 1, 0.5, 0]"));
  CHECK(has(s, "SetElement(0, 1)"));  // vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND
  CHECK(has(s, "#   - ambient occlusion (strength 0.5)"));
  const size_t render = s.find("Render(view)"), camera = s.find("view.CameraPosition = [1, 2, 3]");
  REQUIRE(render != std::string::npos);
  REQUIRE(camera != std::string::npos);
  CHECK(render < camera);
  CHECK(s.find("Render(view)", camera) != std::string::npos);  // and a Render after it
  CHECK(has(s, "SaveScreenshot(args.screenshot, view, ImageResolution=[width, height]"));
  pv.mode = render::ParaViewMode::Average;
  CHECK(has(render::paraViewScript(pv), "SetElement(0, 3)"));  // AVERAGE_INTENSITY_BLEND
}

TEST_CASE("paraview script: contour at the iso value, slice through a point, Phong terms with a headlight") {
  render::ParaViewView pv;
  pv.mode = render::ParaViewMode::Contour;
  pv.contourValue = 42.5f;
  pv.contourColor = {0.8f, 0.8f, 0.2f};
  pv.shade = true;
  pv.material = {0.1f, 0.7f, 0.2f, 100.0f};
  std::string s = render::paraViewScript(pv);
  CHECK(has(s, "contour.Isosurfaces = [42.5]"));
  CHECK(has(s, "display.DiffuseColor = [0.800000012, 0.800000012, 0.200000003]"));
  CHECK(has(s,
            "display.Ambient = 0.100000001\ndisplay.Diffuse = 0.699999988\ndisplay.Specular = 0.200000003\n"
            "display.SpecularPower = 100"));
  CHECK(has(s, "light.Coords = \"Headlight\""));
  CHECK(!has(s, "SetElement"));
  pv.mode = render::ParaViewMode::Slice;
  pv.sliceOrigin = {1, 2, 3};
  pv.sliceNormal = {0, -1, 0};
  s = render::paraViewScript(pv);
  CHECK(has(s, "plane.SliceType.Origin = [1, 2, 3]"));
  CHECK(has(s, "plane.SliceType.Normal = [0, -1, 0]"));
}

#ifdef VISLAB_HAVE_APP_STATE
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
#endif
