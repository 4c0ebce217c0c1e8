// Label volumes and tables (volume/labels.h): tables written by hand in ITK-SNAP's and 3D Slicer's formats, the
// labels of a volume by hand, and each label's mesh measured against the volume of its chamfered box.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "vislab/surface/isosurface.h"
#include "vislab/surface/label_surfaces.h"
#include "vislab/util/error.h"
#include "vislab/volume/labels.h"

namespace v = vislab::volume;

namespace {
std::string tableFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("vislab_labels_" + name);
  std::ofstream(path) << text;
  return path.string();
}
std::string tableError(const std::string& text) {
  try {
    v::readLabelTable(tableFile("bad.txt", text));
  } catch (const vislab::Error& e) {
    return e.what();
  }
  return "";
}
// Label 2 on the box x 1..3, y 1..4, z 1..5 (3 x 4 x 5 voxels), label 5 on x 6..7, y 6..7, z 6..7 (touching the
// last z slice), else 0.
v::Volume twoBoxes() {
  return v::makeVolume({10, 10, 8}, [](int x, int y, int z) {
    if (x >= 1 && x <= 3 && y >= 1 && y <= 4 && z >= 1 && z <= 5) return 2.0f;
    if (x >= 6 && x <= 7 && y >= 6 && y <= 7 && z >= 6 && z <= 7) return 5.0f;
    return 0.0f;
  });
}
}  // namespace

TEST_CASE("label tables: ITK-SNAP's label description and 3D Slicer's colour table, by hand") {
  const auto itk = v::readLabelTable(tableFile(
      "itk.txt",
      "################################################\n# ITK-SnAP Label Description File\n"
      "# IDX   -R-  -G-  -B-  -A--  VIS MSH  LABEL\n    0     0    0    0        0  0  0    \"Clear Label\"\n"
      "    1   255    0    0        1  1  1    \"Left kidney\"\r\n   12     0  102  255     0.5  0  1    \"x\"\n"));
  REQUIRE(itk.labels.size() == 3);
  const v::Label* k = itk.find(1);
  REQUIRE(k);
  CHECK(k->name == "Left kidney");
  CHECK(k->color == glm::vec3(1, 0, 0));
  CHECK(k->visible);
  const v::Label* x = itk.find(12);
  REQUIRE(x);
  CHECK(x->color.z == doctest::Approx(1.0));
  CHECK(x->color.y == doctest::Approx(0.4));
  CHECK(x->opacity == doctest::Approx(0.5));
  CHECK_FALSE(x->visible);
  CHECK(itk.find(2) == nullptr);
  const auto slicer =
      v::readLabelTable(tableFile("slicer.ctbl",
                                  "# Color table file GenericAnatomyColors.txt\n# 3 values\n0 Background 0 0 0 0\n\n"
                                  "1 tissue 128 174 128 255\n2 bone 241 214 145 51\n"));
  REQUIRE(slicer.labels.size() == 3);
  CHECK(slicer.find(2)->name == "bone");
  CHECK(slicer.find(2)->opacity == doctest::Approx(0.2));
  CHECK(slicer.find(1)->color.x == doctest::Approx(128.0 / 255));
  CHECK_FALSE(slicer.find(0)->visible);  // opacity 0
  // Bad lines name their line and what is wrong.
  CHECK(tableError("1 a 0 0 0 255\n1 b 0 0 0 255\n").find("line 2: label 1 is named twice") != std::string::npos);
  CHECK(tableError("# c\n1 a 300 0 0 255\n").find("line 2: colour '300' is not a whole number in 0..255") !=
        std::string::npos);
  CHECK(tableError("1 a 0 0\n").find("line 1: a colour table line is 'value name r g b a'") != std::string::npos);
  CHECK(tableError("1 0 0 0 2 1 1 \"x\"\n").find("opacity '2' is not in 0..1") != std::string::npos);
  CHECK(tableError("1 0 0 0 1 1 \"x\"\n").find("7 numbers before its name") != std::string::npos);
  CHECK_THROWS_AS(v::readLabelTable("/nonexistent/t.txt"), vislab::Error);
}

TEST_CASE("the labels of a volume, their masks and default colours") {
  const v::Volume b = twoBoxes();
  CHECK(v::labelValues(b, "b") == std::vector<int>{2, 5});
  auto neg = b;
  neg.set(0, 0, 0) = -3.0f;
  CHECK(v::labelValues(neg, "n") == std::vector<int>{-3, 2, 5});
  auto frac = b;
  frac.set(9, 9, 7) = 0.5f;
  CHECK_THROWS_WITH_AS(v::labelValues(frac, "f.nii"), doctest::Contains("not a whole number"), vislab::Error);
  const v::Volume m = v::labelMask(b, 2);
  CHECK(m.type == "uint8");
  // The label's box, (1, 1, 1) .. (3, 4, 5) of b, with a voxel of 0 more on every side, in the same world.
  CHECK(m.dims == glm::ivec3(5, 6, 7));
  CHECK(m.geometry.toWorld(glm::dvec3(1, 1, 1)) == b.geometry.toWorld(glm::dvec3(1, 1, 1)));
  CHECK(m.at(1, 1, 1) == 1.0f);  // b's (1, 1, 1)
  CHECK(m.at(3, 4, 5) == 1.0f);  // b's (3, 4, 5)
  CHECK(m.at(4, 4, 5) == 0.0f);  // the border of 0
  CHECK(m.at(0, 1, 1) == 0.0f);
  CHECK(v::labelMask(b, 9).dims == glm::ivec3(3));  // a label b lacks
  CHECK(v::labelMask(b, 9).maxValue == 0.0f);
  size_t inside = 0;
  for (size_t i = 0; i < m.voxelCount(); ++i) inside += m.value(i) == 1.0f;
  CHECK(inside == 3 * 4 * 5);
  std::set<std::array<float, 3>> colours;
  for (int l = 1; l <= 12; ++l) {
    const glm::vec3 c = v::defaultLabelColor(l);
    colours.insert({c.x, c.y, c.z});
  }
  CHECK(colours.size() == 12);
  CHECK(v::defaultLabelColor(13) == v::defaultLabelColor(1));
}

TEST_CASE("a label's mesh: closed, and the volume of its box less the chamfers marching cubes cuts at 0.5") {
  // An a x b x c box of voxels meets its mask's surface at 0.5: the box of a b c, less a prism of cross-section 1/8
  // along each of its 12 edges ((a + b + c) / 2 in all), plus 1/12 at each of the 8 corners where two prisms
  // overlap: a b c - (a + b + c) / 2 + 2/3 (one voxel: 1/6, the octahedron).
  const v::Volume b = twoBoxes();
  vislab::surface::IsosurfaceSettings s;
  s.values = {0.5f};
  for (const auto& [label, abc] : {std::pair{2, glm::vec3(3, 4, 5)}, std::pair{5, glm::vec3(2, 2, 2)}}) {
    vislab::surface::MeshStats st;
    vislab::surface::isosurface(v::labelMask(b, label), s, &st);
    INFO("label " << label);
    CHECK(st.closed);
    CHECK(st.euler == 2);
    if (label == 2) {  // in the label volume's world: half a voxel outside its voxels
      CHECK(st.lo == glm::vec3(0.5f, 0.5f, 0.5f));
      CHECK(st.hi == glm::vec3(3.5f, 4.5f, 5.5f));
    }
    CHECK(st.volume == doctest::Approx(abc.x * abc.y * abc.z - (abc.x + abc.y + abc.z) / 2 + 2.0 / 3.0));
  }
}

TEST_CASE("label surfaces: the labels asked for in value order, the table's look, the default palette elsewhere") {
  const v::Volume b = twoBoxes();
  v::LabelTable table;
  table.labels.push_back({5, {0.1f, 0.2f, 0.3f}, 0.5f, "five", true});
  std::vector<int> missing;
  const auto all = vislab::surface::labelSurfaces(b, "b", table, {}, {}, &missing);
  REQUIRE(all.size() == 2);
  CHECK(all[0].label.value == 2);
  CHECK(all[0].label.color == v::defaultLabelColor(2));
  CHECK(all[0].label.name == "2");
  CHECK(all[1].label.name == "five");
  CHECK(all[1].label.opacity == 0.5f);
  CHECK(all[1].stats.closed);
  CHECK(all[1].stats.volume == doctest::Approx(8.0 - 3.0 + 2.0 / 3.0));  // 2 x 2 x 2 less the chamfers
  CHECK(missing.empty());
  const std::vector<int> only = {5, 9};
  const auto some = vislab::surface::labelSurfaces(b, "b", table, only, {}, &missing);
  REQUIRE(some.size() == 1);
  CHECK(some[0].label.value == 5);
  CHECK(missing == std::vector<int>{9});
  const auto ramp =
      v::makeVolume({11, 11, 10}, [](int x, int y, int z) { return static_cast<float>(x + 11 * (y + 11 * z)); });
  CHECK_THROWS_WITH_AS(vislab::surface::labelSurfaces(ramp, "ct", table, {}, {}), doctest::Contains("1209 labels"),
                       vislab::Error);
  CHECK(vislab::surface::parseLabelList("3,5 12") == std::vector<int>{3, 5, 12});
  CHECK(vislab::surface::parseLabelList("").empty());
  CHECK_THROWS_WITH_AS(vislab::surface::parseLabelList("3,x"), doctest::Contains("expected whole numbers"),
                       vislab::Error);
  CHECK_THROWS_AS(vislab::surface::parseLabelList("3.5"), vislab::Error);
}
