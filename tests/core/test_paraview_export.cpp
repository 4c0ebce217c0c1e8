// The ParaView hand-off: the script's text for each mode and the .pvti pieces. The pictures themselves are held
// against pvbatch in tests/paraview/export_vs_paraview.py (make test-paraview).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../paraview_fixture.h"
#include "vislab/io/volume_io.h"
#include "vislab/render/paraview_script.h"
#include "vislab/util/error.h"

namespace io = vislab::io;
namespace render = vislab::render;

using vislab::test::has;
using vislab::test::indexVolume;
using vislab::test::tmpPath;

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
