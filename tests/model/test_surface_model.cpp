// The Surface panel's meshes without a window (model/surface_model.h): what the volume pipeline builds for the
// settings, the numbers it reports, the probe's label and a bad file's message.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "model/volume_pipeline.h"
#include "vislab/io/volume_io.h"
#include "vislab/surface/cube_cell.h"
#include "vislab/surface/isosurface.h"

namespace {
namespace fs = std::filesystem;
std::string tmpPath(const std::string& name) {
  return (fs::temp_directory_path() / ("vislab_surface_model_" + name)).string();
}

// p waiting for its jobs, with `spec` loaded.
void loadBlocking(vislab::app::VolumePipeline& p, const std::string& spec) {
  p.setBlocking(true);
  p.requestLoad(spec);
  p.poll();
  REQUIRE(p.scene() != nullptr);
}

// A 12 x 10 x 8 segmentation: label 2 on x 1..3, y 1..4, z 1..5 and label 5 on x 6..7, y 6..7, z 5..6.
vislab::volume::Volume boxes() {
  return vislab::volume::makeVolume({12, 10, 8}, [](int x, int y, int z) {
    if (x >= 1 && x <= 3 && y >= 1 && y <= 4 && z >= 1 && z <= 5) return 2.0f;
    if (x >= 6 && x <= 7 && y >= 6 && y <= 7 && z >= 5 && z <= 6) return 5.0f;
    return 0.0f;
  });
}
}  // namespace

TEST_CASE("surface model: the surface of the settings' value, the label surfaces, the probe's label") {
  using namespace vislab;
  app::VolumePipeline p;
  loadBlocking(p, "builtin:ct-phantom:48");
  app::RaycasterSettings rs;
  rs.volume = "builtin:ct-phantom:48";
  rs.surface = true;
  rs.surfaceValue = 1500.0f;
  p.update(rs, {}, 32, 32);
  app::SurfaceStatus st = p.surfaces().status();
  CHECK(!st.working);
  CHECK(st.error.empty());
  REQUIRE(st.hasSurface);
  surface::IsosurfaceSettings is;
  is.values = {1500.0f};
  CHECK(st.surface.triangles == surface::isosurface(p.scene()->volume, is).triangles.size());  // the core's mesh
  REQUIRE(p.surfaces().meshes(rs) != nullptr);
  CHECK(p.surfaces().meshes(rs)->meshes()[0].color == rs.render.meshColor);
  const unsigned revision = p.surfaces().revision();
  p.update(rs, {}, 32, 32);  // nothing changed: nothing rebuilt
  CHECK(p.surfaces().revision() == revision);

  // The labels beside it, in their table's looks; the probe names the label at a world point.
  const std::string seg = tmpPath("seg.nii"), table = tmpPath("labels.txt");
  io::writeVolume(seg, boxes());
  std::ofstream(table) << "0 0 0 0 0 0 0 \"bg\"\n2 255 0 0 0.5 1 1 \"kidney\"\n";
  rs.labels = seg;
  rs.labelTable = table;
  p.update(rs, {}, 32, 32);
  st = p.surfaces().status();
  CHECK(st.error.empty());
  CHECK(st.labels == 2);
  CHECK(st.labelTriangles > 0);
  const auto meshes = p.surfaces().meshes(rs);
  REQUIRE(meshes->meshes().size() == 4);  // the surface, the (empty) file, label 2, label 5
  CHECK(meshes->meshes()[2].color == glm::vec3(1, 0, 0));
  CHECK(meshes->meshes()[2].opacity == 0.5f);
  CHECK(meshes->layersNeeded() == render::kMaxMeshLayers);  // a translucent label
  CHECK(p.surfaces().labelAt({2, 2, 3}) == "label 2 (kidney)");
  CHECK(p.surfaces().labelAt({7, 7, 5}) == "label 5");
  CHECK(p.surfaces().labelAt({10, 1, 1}) == "no label");
  CHECK(p.surfaces().labelAt({40, 1, 1}).empty());

  // The labels as a mask: on the volume's grid, label 2's voxels kept (the segmentation's grid is the volume's here),
  // no label surfaces.
  rs.labelsAs = app::LabelsAs::Mask;
  rs.labelsShown = "2";
  p.update(rs, {}, 32, 32);
  const auto keep = p.surfaces().keep(rs);
  REQUIRE(keep != nullptr);
  CHECK(keep->dims == p.scene()->volume.dims);
  CHECK(keep->at(2, 2, 3) == 1.0f);
  CHECK(keep->at(7, 7, 5) == 0.0f);     // label 5 is not shown
  CHECK(keep->at(20, 20, 20) == 0.0f);  // outside the segmentation
  CHECK(p.surfaces().status().labels == 0);
  CHECK(p.surfaces().sliceLabels(rs) == nullptr);  // not the slicer
  // Over the slicer: the same grid, label 2 as index 1 in the table's colour (red at 0.5), at the overlay asked for.
  rs.render.mode = render::Mode::Slicer;
  rs.labelOverlay = render::LabelOverlay::Outline;
  rs.labelFill = 0.25f;
  p.update(rs, {}, 32, 32);
  const auto slice = p.surfaces().sliceLabels(rs);
  REQUIRE(slice != nullptr);
  CHECK(slice->indices->at(2, 2, 3) == 1.0f);
  REQUIRE(slice->colors.size() == 1);
  CHECK(slice->colors[0] == glm::vec4(1, 0, 0, 0.5f));
  CHECK(slice->overlay == render::LabelOverlay::Outline);
  CHECK(slice->fill == 0.25f);
  // With the label surfaces too: they are left out of the slicer while its labels show (they would hide the plane).
  rs.labelsAs = app::LabelsAs::Both;
  p.update(rs, {}, 32, 32);
  REQUIRE(p.surfaces().meshes(rs) != nullptr);
  CHECK(p.surfaces().meshes(rs)->meshes().size() == 2);  // the surface and the (empty) file
  rs.labelOverlay = render::LabelOverlay::None;
  CHECK(p.surfaces().sliceLabels(rs) == nullptr);
  CHECK(p.surfaces().meshes(rs)->meshes().size() == 3);  // label 2's surface back
  rs.render.mode = render::Mode::Composite;
  rs.labelsAs = app::LabelsAs::Surfaces;
  rs.labelsShown.clear();
  p.update(rs, {}, 32, 32);
  CHECK(p.surfaces().keep(rs) == nullptr);

  // A mesh file that is not there: the message, the meshes before it kept.
  rs.meshFile = tmpPath("missing.ply");
  p.update(rs, {}, 32, 32);
  st = p.surfaces().status();
  CHECK(st.error.find("missing.ply") != std::string::npos);
  CHECK(st.labels == 2);
  fs::remove(seg);
  fs::remove(table);
}

TEST_CASE("case inspector: the slicer's probe is on its plane, and its cell's case is its corners against the value") {
  using namespace vislab;
  app::VolumePipeline p;
  loadBlocking(p, "builtin:ct-phantom:48");
  const volume::Volume& v = p.scene()->volume;
  app::RaycasterSettings rs;
  rs.volume = "builtin:ct-phantom:48";
  rs.render.mode = render::Mode::Slicer;
  rs.azimuth = 0.0f, rs.elevation = 90.0f;  // looking down z: the plane z = (dims.z - 1) / 2
  rs.ortho = true;                          // (each ray meets the plane perpendicular to it)
  glm::vec3 pos;
  float value = 0.0f;
  REQUIRE(p.probe(rs, {20.0f, 24.0f}, 48, 48, pos, value));
  CHECK(pos.z == doctest::Approx(0.5f * (v.dims.z - 1)).epsilon(1e-4));
  CHECK(value == doctest::Approx(volume::sample(v, pos, volume::Interpolation::Linear)).epsilon(1e-4));
  CHECK_FALSE(p.probe(rs, {0.0f, 0.0f}, 48, 48, pos, value));  // the corner of the view: beside the box
  REQUIRE(p.probe(rs, {20.0f, 24.0f}, 48, 48, pos, value));
  surface::CubeCell cell;
  const float iso = value;  // a value the cell straddles or touches
  REQUIRE(surface::cubeCell(v, glm::ivec3(glm::floor(pos)), iso, cell));
  CHECK(cell.cell == glm::ivec3(glm::floor(pos)));
  for (int k = 0; k < 8; ++k) {
    const glm::ivec3 c = cell.cell + glm::ivec3(k & 1, (k >> 1) & 1, (k >> 2) & 1);
    CHECK(cell.values[size_t(k)] == v.at(c.x, c.y, c.z));
    CHECK(((cell.config >> k) & 1) == (v.at(c.x, c.y, c.z) >= iso ? 1 : 0));
  }
}

TEST_CASE("visibility histogram in the lab: the render job's, the core's for the same view; off, none") {
  using namespace vislab;
  app::VolumePipeline p;
  loadBlocking(p, "builtin:ct-phantom:32");
  app::RaycasterSettings rs;
  rs.volume = "builtin:ct-phantom:32";
  rs.visibilityHistogram = true;
  p.update(rs, {}, 40, 30);
  const auto vh = p.visibility();
  REQUIRE(vh != nullptr);
  CHECK(vh->pixels == 40 * 30);
  CHECK(vh->bins.size() == 256u);
  // The picture's accumulated opacity over its pixels, as the core sums it for that render.
  const auto img = p.takeImage();
  REQUIRE(img != nullptr);
  double alpha = 0.0;
  for (const auto& px : img->pixels) alpha += px.w;
  CHECK(vh->total() == doctest::Approx(alpha).epsilon(1e-4));
  rs.render.mode = render::Mode::Mip;  // not a compositing mode: the last one stays until it is turned off
  p.update(rs, {}, 40, 30);
  rs.visibilityHistogram = false;
  p.update(rs, {}, 40, 30);
  CHECK(p.visibility() == nullptr);
}
