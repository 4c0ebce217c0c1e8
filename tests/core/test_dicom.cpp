// DICOM series through GDCM: series written for the test by pydicom (tests/reference/dicom_series.py: oblique,
// rescaled, file names in no order, a gap, mixed sizes) and pydicom's own test image in several transfer syntaxes.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "vislab/io/volume_io.h"
#include "vislab/io/volume_series.h"
#include "vislab/util/error.h"
#include "vislab/volume/volume.h"

namespace io = vislab::io;
namespace fs = std::filesystem;

namespace {
std::string data(const std::string& name) {
  return std::string(VISLAB_SOURCE_DIR) + "/tests/core/data/dicom/" + name;
}
}  // namespace

TEST_CASE("a DICOM series: sorted along the slice normal, rescaled, its LPS geometry turned into RAS") {
  const auto v = io::readVolume(data("oblique"));
  REQUIRE(v.dims == glm::ivec3(4, 3, 5));
  // Stored 100 k + 10 row + column (k along the normal, whatever the file names), times 2, minus 1024.
  for (int k = 0; k < 5; ++k)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) {
        INFO(c << "," << r << "," << k);
        CHECK(v.at(c, r, k) == 2.0f * (100 * k + 10 * r + c) - 1024.0f);
      }
  CHECK(v.type == "int16");
  // LPS: rows run along (cos 30, sin 30, 0) at the column spacing 0.8, columns along (-sin 30, cos 30, 0) at 0.6,
  // slices along (0, 0, 1) every 2.5 mm from (10, -20, 30). RAS flips x and y.
  const double a = 30.0 * 3.141592653589793 / 180.0;
  const glm::dvec3 lps = glm::dvec3(10, -20, 30) + 0.8 * 1 * glm::dvec3(std::cos(a), std::sin(a), 0) +
                         0.6 * 2 * glm::dvec3(-std::sin(a), std::cos(a), 0) + 2.5 * 3 * glm::dvec3(0, 0, 1);
  const glm::dvec3 world = v.geometry.toWorld({1, 2, 3});
  CHECK(world.x == doctest::Approx(-lps.x));
  CHECK(world.y == doctest::Approx(-lps.y));
  CHECK(world.z == doctest::Approx(lps.z));
  CHECK(v.geometry.spacing.z == doctest::Approx(2.5));
  CHECK(v.geometry.anatomical);
  CHECK(vislab::volume::orientationCode(v.geometry) == "LPS");
  // The folder holds two series: the larger is read, the other by its UID, or by naming one of its files.
  CHECK(v.arrays == std::vector<std::string>{"1.2.3.4.100", "1.2.3.4.200"});
  CHECK(v.arrayName == "1.2.3.4.100");
  io::ReadOptions o;
  o.array = "1.2.3.4.200";
  CHECK(io::readVolume(data("oblique"), nullptr, o).dims == glm::ivec3(2, 2, 2));
  CHECK(io::readVolume(data("oblique/small_1")).dims == glm::ivec3(2, 2, 2));
  o.array = "9.9";
  CHECK_THROWS_WITH_AS(io::readVolume(data("oblique"), nullptr, o), doctest::Contains("no series '9.9'"),
                       vislab::Error);
}

TEST_CASE("DICOM: a missing slice is reported, mixed sizes are an error") {
  const auto gap = io::readVolume(data("gap"));
  CHECK(gap.dims.z == 4);
  REQUIRE(gap.warnings.size() == 1);
  CHECK(gap.warnings[0].find("a slice may be missing") != std::string::npos);
  CHECK(gap.geometry.spacing.z == doctest::Approx(1.0));
  CHECK_THROWS_WITH_AS(io::readVolume(data("mixed")), doctest::Contains("slices of different sizes"), vislab::Error);
  const auto empty = fs::temp_directory_path() / "vislab_dicom_empty";
  fs::create_directories(empty);
  CHECK_THROWS_WITH_AS(io::readVolume(empty.string()), doctest::Contains("no DICOM images"), vislab::Error);
}

TEST_CASE("DICOM: pydicom's test image reads to the same values in every transfer syntax GDCM decodes") {
  const fs::path src = "/usr/lib/python3/dist-packages/pydicom/data/test_files";
  if (!fs::exists(src / "MR_small.dcm")) {
    MESSAGE("python3-pydicom's test files are not installed: skipped");
    return;
  }
  // Each in a folder of its own: a file's folder is read as its series, and these share one series UID.
  auto readAlone = [&](const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "vislab_dicom" / name;
    fs::create_directories(dir);
    fs::copy_file(src / (name + ".dcm"), dir / (name + ".dcm"), fs::copy_options::overwrite_existing);
    return io::readVolume((dir / (name + ".dcm")).string());
  };
  const auto ref = readAlone("MR_small");
  REQUIRE(ref.dims == glm::ivec3(64, 64, 1));
  for (const char* name : {"MR_small_RLE", "MR_small_bigendian", "MR_small_expb", "MR_small_implicit",
                           "MR_small_jp2klossless", "MR_small_jpeg_ls_lossless", "MR_small_padded"}) {
    INFO(name);
    const auto v = readAlone(name);
    REQUIRE(v.dims == ref.dims);
    CHECK(v.data == ref.data);
  }
}

TEST_CASE("DICOM in time: temporal positions become frames at their trigger times; twins without a time are refused") {
  const auto s = io::openSeries(data("temporal"));
  REQUIRE(s.size() == 3);
  CHECK(s.timeUnit == "ms");
  // Trigger Time 5 + 40 t + 0.5 k over the 4 slices of position t: the mean is 5.75 + 40 t.
  for (int t = 0; t < 3; ++t) CHECK(s.frames[size_t(t)].time == doctest::Approx(5.75 + 40.0 * t));
  const vislab::volume::Volume first = io::readFrame(s, 0);
  for (int t = 0; t < 3; ++t) {
    const auto v = io::readFrame(s, size_t(t), nullptr, {}, &first);
    REQUIRE(v.dims == glm::ivec3(3, 2, 4));
    CHECK(v.geometry.spacing.z == doctest::Approx(1.5));
    CHECK(v.warnings.empty());
    for (int k = 0; k < 4; ++k)
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 3; ++c) {
          INFO(t << ": " << c << "," << r << "," << k);
          CHECK(v.at(c, r, k) == float(1000 * t + 100 * k + 10 * r + c));
        }
  }
  CHECK(io::readVolume(data("temporal")).at(2, 1, 3) == 312.0f);  // a plain read: the first frame
  io::ReadOptions o;
  o.frame = 3;
  CHECK_THROWS_WITH_AS(io::readVolume(data("temporal"), nullptr, o), doctest::Contains("no frame 3"), vislab::Error);
  // Told apart by the Trigger Time alone.
  const auto trig = io::openSeries(data("trigger"));
  REQUIRE(trig.size() == 2);
  CHECK(trig.frames[1].time == 500.0);
  const auto late = io::readFrame(trig, 1);
  REQUIRE(late.dims == glm::ivec3(2, 2, 3));
  for (int k = 0; k < 3; ++k) CHECK(late.at(1, 0, k) == float(10 + k));
  CHECK(io::openSeries(data("oblique")).size() == 1);  // a still series stays one volume
  CHECK_THROWS_WITH_AS(io::readVolume(data("twins")), doctest::Contains("no Temporal Position Identifier"),
                       vislab::Error);
}
