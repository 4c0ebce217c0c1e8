// Volumes in time (io/volume_series.h): every way of naming a series, its frames' order and times, reading a frame,
// and the refusals, on files written by hand (a 4D NIfTI's bytes, a .pvd's XML, a .series JSON) and nibabel's own
// 4D example.
#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "hand_files.h"
#include "vislab/io/volume_io.h"
#include "vislab/io/volume_series.h"
#include "vislab/util/error.h"
#include "vislab/volume/volume.h"

namespace io = vislab::io;
namespace vol = vislab::volume;
namespace fs = std::filesystem;

namespace {
// A fresh folder for one test.
fs::path folder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / "vislab_series" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}
// A volume whose every voxel says which frame it is: mark + x.
vol::Volume marked(float mark, glm::ivec3 dims = {3, 2, 2}) {
  return vol::makeVolume(dims, [&](int x, int, int) { return mark + static_cast<float>(x); });
}
// The message of the error f throws ("" when it throws none).
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const vislab::Error& e) {
    return e.what();
  }
  return "";
}

// A 4D NIfTI-1 by hand: 3 x 2 x 2 x 3 int16, pixdim[4] 0.5, toffset 1, xyzt_units mm (2) | ms (16); frame k's voxel
// (x, y, z) is 100 k + x + 3 y + 6 z.
std::vector<uint8_t> nifti4d() {
  std::vector<uint8_t> b(352, 0);
  auto put16 = [&](size_t off, int16_t x) { std::memcpy(&b[off], &x, 2); };
  auto putf = [&](size_t off, float x) { std::memcpy(&b[off], &x, 4); };
  const int32_t hdr = 348;
  std::memcpy(&b[0], &hdr, 4);
  put16(40, 4), put16(42, 3), put16(44, 2), put16(46, 2), put16(48, 3);
  put16(70, 4), put16(72, 16);
  putf(80, 1.0f), putf(84, 1.0f), putf(88, 1.0f), putf(92, 0.5f);
  putf(108, 352.0f);
  b[123] = 2 | 16;
  putf(136, 1.0f);
  std::memcpy(&b[344], "n+1", 4);
  for (int k = 0; k < 3; ++k)
    for (int z = 0; z < 2; ++z)
      for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
          const int16_t v = static_cast<int16_t>(100 * k + x + 3 * y + 6 * z);
          const auto* p = reinterpret_cast<const uint8_t*>(&v);
          b.insert(b.end(), p, p + 2);
        }
  return b;
}
}  // namespace

TEST_CASE("series: a 4D NIfTI's volumes at toffset + k pixdim[4], in its time unit, plain and gzipped") {
  const fs::path d = folder("nifti");
  const auto bytes = nifti4d();
  std::ofstream(d / "a.nii", std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const auto gz = vislab::test::gzipBytes(bytes);
  std::ofstream(d / "a.nii.gz", std::ios::binary).write(reinterpret_cast<const char*>(gz.data()), gz.size());
  for (const char* name : {"a.nii", "a.nii.gz"}) {
    INFO(name);
    const auto s = io::openSeries((d / name).string());
    REQUIRE(s.size() == 3);
    CHECK(s.timeUnit == "ms");
    CHECK(s.frames[0].time == 1.0);
    CHECK(s.frames[2].time == 2.0);
    const vol::Volume first = io::readFrame(s, 0);
    CHECK(first.warnings.empty());  // a frame of a series is no "only the first volume" case
    const vol::Volume last = io::readFrame(s, 2, nullptr, {}, &first);
    REQUIRE(last.dims == glm::ivec3(3, 2, 2));
    CHECK(last.at(2, 1, 1) == 200 + 2 + 3 + 6);
    CHECK(io::readFrame(s, 1).at(0, 0, 1) == 106);
    CHECK(errorOf([&] { io::readFrame(s, 3); }).find("no frame 3: the series has 3") != std::string::npos);
  }
  // A plain file shorter than the volumes its header promises is refused when it opens; a .gz when the frame is read.
  auto cut = bytes;
  cut.resize(cut.size() - 4);
  std::ofstream(d / "cut.nii", std::ios::binary).write(reinterpret_cast<const char*>(cut.data()), cut.size());
  CHECK(errorOf([&] { io::openSeries((d / "cut.nii").string()); }).find("promises 3 volumes of 24 bytes") !=
        std::string::npos);
  const auto cutGz = vislab::test::gzipBytes(cut);
  std::ofstream(d / "cut.nii.gz", std::ios::binary).write(reinterpret_cast<const char*>(cutGz.data()), cutGz.size());
  const auto cutSeries = io::openSeries((d / "cut.nii.gz").string());
  REQUIRE(cutSeries.size() == 3);
  CHECK(errorOf([&] { io::readFrame(cutSeries, 2); }).find("truncated") != std::string::npos);
  CHECK(io::readFrame(cutSeries, 1).at(0, 0, 0) == 100);
  // Read as one volume, the first, with a warning that says how to read the others.
  const vol::Volume v = io::readVolume((d / "a.nii").string());
  CHECK(v.at(2, 1, 1) == 11);
  REQUIRE(v.warnings.size() == 1);
  CHECK(v.warnings[0].find("--frame") != std::string::npos);
}

TEST_CASE("series: a 4D NRRD's volumes by its fourth axis (axis mins + k spacings, its unit), raw and gzip") {
  const fs::path d = folder("nrrd");
  // The voxels of nifti4d() after its header: 3 x 2 x 2 x 3 int16, frame k's voxel (x, y, z) = 100 k + x + 3 y + 6 z.
  const auto all = nifti4d();
  const std::vector<uint8_t> voxels(all.begin() + 352, all.end());
  const std::string header =
      "NRRD0004\ntype: short\ndimension: 4\nsizes: 3 2 2 3\nkinds: domain domain domain time\nspacings: 1 1 2 "
      "0.25\naxis mins: nan nan nan 3\nunits: \"mm\" \"mm\" \"mm\" \"s\"\nendian: little\n";
  auto write = [&](const char* name, const std::string& text, const std::vector<uint8_t>& data) {
    std::ofstream f(d / name, std::ios::binary);
    f << text << "\n";
    f.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
  };
  write("a.nrrd", header + "encoding: raw\n", voxels);
  write("a_gz.nrrd", header + "encoding: gzip\n", vislab::test::gzipBytes(voxels));
  for (const char* name : {"a.nrrd", "a_gz.nrrd"}) {
    INFO(name);
    const auto s = io::openSeries((d / name).string());
    REQUIRE(s.size() == 3);
    CHECK(s.timeUnit == "s");
    CHECK(s.frames[0].time == 3.0);
    CHECK(s.frames[2].time == 3.5);
    const vol::Volume last = io::readFrame(s, 2);
    REQUIRE(last.dims == glm::ivec3(3, 2, 2));
    CHECK(last.at(2, 1, 1) == 211);
    CHECK(last.geometry.spacing.z == 2.0);  // the fourth spacing is the time step, not the geometry's
    CHECK(io::readFrame(s, 1).at(0, 0, 1) == 106);
  }
  // A gzip payload one frame short is refused when the last frame is read (and the first one's read names it too).
  std::vector<uint8_t> short2(voxels.begin(), voxels.end() - 24);
  write("short.nrrd", header + "encoding: gzip\n", vislab::test::gzipBytes(short2));
  const auto cut = io::openSeries((d / "short.nrrd").string());
  CHECK(errorOf([&] { io::readFrame(cut, 2); }).find("short") != std::string::npos);
  // A vector-valued 4D file (the components first) is no series.
  write("vec.nrrd",
        "NRRD0004\ntype: short\ndimension: 4\nsizes: 3 3 2 2\nkinds: vector domain domain domain\nendian: "
        "little\nencoding: raw\n",
        voxels);
  CHECK(errorOf([&] { io::openSeries((d / "vec.nrrd").string()); }).find("only volumes in time are read") !=
        std::string::npos);
}

TEST_CASE("series: nibabel's example4d.nii.gz as nibabel reads it") {
  const std::string path = "/usr/lib/python3/dist-packages/nibabel/tests/data/example4d.nii.gz";
  if (!fs::exists(path)) return;  // python3-nibabel's test data
  // nibabel: shape (128, 96, 24, 2), zooms[3] 2000 with xyzt units ('mm', 'sec'), and the float64 sums of the
  // volumes np.asanyarray(img.dataobj)[..., k].sum(): 50994397 and 50990959.
  const auto s = io::openSeries(path);
  REQUIRE(s.size() == 2);
  CHECK(s.timeUnit == "s");
  CHECK(s.frames[1].time == 2000.0);
  const double sums[2] = {50994397.0, 50990959.0};
  for (size_t k = 0; k < 2; ++k) {
    const vol::Volume v = io::readFrame(s, k);
    REQUIRE(v.dims == glm::ivec3(128, 96, 24));
    double sum = 0;
    for (float x : vol::floatVoxels(v)) sum += x;
    CHECK(sum == sums[k]);
  }
}

TEST_CASE("series: a numbered pattern's files by their number, a glob's in natural order") {
  const fs::path d = folder("files");
  for (int n : {2, 10, 1}) {
    char name[32];
    std::snprintf(name, sizeof name, "rho_%04d.vti", n);
    io::writeVolume((d / name).string(), marked(static_cast<float>(100 * n)));
  }
  io::writeVolume((d / "rho_7.vti").string(), marked(7));      // not %04d
  io::writeVolume((d / "rho_00003.vti").string(), marked(3));  // not %04d either
  writeText(d / "rho_0005.txt", "");                           // another ending
  const auto s = io::openSeries((d / "rho_%04d.vti").string());
  REQUIRE(s.size() == 3);
  CHECK(s.frames[0].time == 1);
  CHECK(s.frames[1].time == 2);
  CHECK(s.frames[2].time == 10);
  CHECK(io::readFrame(s, 2).at(1, 0, 0) == 1001);
  CHECK(io::openSeries((d / "rho_%d.vti").string()).size() == 1);  // %d: 7 alone has no leading zeros
  // A glob: f1, f2, f10 (natural order, not f1, f10, f2), at times 0, 1, 2.
  const fs::path g = folder("glob");
  for (int n : {10, 1, 2}) io::writeVolume((g / ("f" + std::to_string(n) + ".npy")).string(), marked(n));
  const auto t = io::openSeries((g / "f*.npy").string());
  REQUIRE(t.size() == 3);
  CHECK(io::readFrame(t, 2).at(0, 0, 0) == 10);
  CHECK(t.frames[2].time == 2);
  CHECK(errorOf([&] { io::openSeries((g / "x*.npy").string()); }).find("no file matches") != std::string::npos);
}

TEST_CASE("series: ParaView's .pvd and VTK's .series name files relative to themselves, ordered by time") {
  const fs::path d = folder("pvd");
  fs::create_directories(d / "data");
  io::writeVolume((d / "data" / "late.vti").string(), marked(50));
  io::writeVolume((d / "data" / "early.vti").string(), marked(10));
  writeText(d / "run.pvd",
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n"
            "    <DataSet timestep=\"0.5\" group=\"\" part=\"0\" file=\"data/late.vti\"/>\n"
            "    <DataSet timestep=\"0.25\" group=\"\" part=\"0\" file=\"data/early.vti\"/>\n  </Collection>\n"
            "</VTKFile>\n");
  const auto s = io::openSeries((d / "run.pvd").string());
  REQUIRE(s.size() == 2);
  CHECK(s.frames[0].time == 0.25);
  CHECK(io::readFrame(s, 0).at(0, 0, 0) == 10);
  CHECK(io::readFrame(s, 1).at(0, 0, 0) == 50);
  writeText(d / "run.series", R"({"file-series-version": "1.0", "files": [{"name": "data/late.vti", "time": 3}, )"
                              R"({"name": "data/early.vti", "time": 1.5}]})");
  const auto j = io::openSeries((d / "run.series").string());
  REQUIRE(j.size() == 2);
  CHECK(j.frames[0].time == 1.5);
  CHECK(io::readFrame(j, 1).at(0, 0, 0) == 50);
  // Refusals, each naming the file and what is wrong.
  writeText(d / "missing.pvd",
            "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"0\" file=\"data/early.vti\"/>"
            "<DataSet timestep=\"1\" file=\"data/gone.vti\"/></Collection></VTKFile>");
  const std::string missing = errorOf([&] { io::openSeries((d / "missing.pvd").string()); });
  CHECK(missing.find("missing.pvd: frame 1: ") != std::string::npos);
  CHECK(missing.find("gone.vti: no such file") != std::string::npos);
  writeText(d / "parts.pvd",
            "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"0\" part=\"1\" file=\"data/early.vti\"/>"
            "</Collection></VTKFile>");
  CHECK(errorOf([&] { io::openSeries((d / "parts.pvd").string()); }).find("several parts") != std::string::npos);
  writeText(d / "empty.pvd", "<VTKFile type=\"Collection\"><Collection></Collection></VTKFile>");
  CHECK(errorOf([&] { io::openSeries((d / "empty.pvd").string()); }).find("names no data set") != std::string::npos);
  writeText(d / "bad.series", "{\"files\": 3}");
  CHECK(errorOf([&] { io::openSeries((d / "bad.series").string()); }).find("expected {") != std::string::npos);
}

TEST_CASE("series: a frame of another shape or geometry is refused with its file named") {
  const fs::path d = folder("shape");
  io::writeVolume((d / "s_1.vti").string(), marked(1));
  io::writeVolume((d / "s_2.vti").string(), marked(2, {3, 2, 3}));
  vol::Volume moved = marked(3);
  moved.geometry.origin = {0, 0, 5};
  io::writeVolume((d / "s_3.vti").string(), moved);
  const auto s = io::openSeries((d / "s_%d.vti").string());
  REQUIRE(s.size() == 3);
  const vol::Volume first = io::readFrame(s, 0);
  const std::string shape = errorOf([&] { io::readFrame(s, 1, nullptr, {}, &first); });
  CHECK(shape.rfind(s.frames[1].path + ": frame 1 is 3 x 2 x 3, the series' first 3 x 2 x 2", 0) == 0);
  const std::string where = errorOf([&] { io::readFrame(s, 2, nullptr, {}, &first); });
  CHECK(where.find("s_3.vti: frame 2 has another spacing, origin or direction") != std::string::npos);
}

TEST_CASE("series: the frame at a data time, and what names a series") {
  io::VolumeSeries s;
  s.frames = {{"a", -1, 0.0}, {"b", -1, 0.5}, {"c", -1, 2.0}};
  CHECK(io::frameAtTime(s, -1.0) == 0);
  CHECK(io::frameAtTime(s, 0.49) == 0);
  CHECK(io::frameAtTime(s, 0.5) == 1);
  CHECK(io::frameAtTime(s, 1.99) == 1);
  CHECK(io::frameAtTime(s, 5.0) == 2);
  CHECK(io::namesSeries("run/rho_%04d.vti"));
  CHECK(io::namesSeries("run/*.vti"));
  CHECK(io::namesSeries("run.pvd"));
  CHECK(io::namesSeries("run.series"));
  CHECK_FALSE(io::namesSeries("head.nii.gz"));
  CHECK_FALSE(io::namesSeries("builtin:ct-phantom:64"));
  CHECK_FALSE(io::namesSeries("dir%/head.vti"));  // a % in a folder's name is no pattern
  // One volume is a series of one frame at time 0.
  const auto one = io::openSeries("builtin:ct-phantom:16");
  REQUIRE(one.size() == 1);
  CHECK(io::readFrame(one, 0).dims.x == 16);
}

TEST_CASE("series: every frame into one 4D NIfTI, read back with its times; uneven times are said") {
  const fs::path d = folder("to4d");
  for (int n : {1, 2, 3}) io::writeVolume((d / ("f_" + std::to_string(n) + ".npy")).string(), marked(10.0f * n));
  const auto s = io::openSeries((d / "f_%d.npy").string());
  for (const char* name : {"all.nii", "all.nii.gz"}) {
    std::vector<std::string> warnings;
    io::writeNiftiSeries((d / name).string(), s, {}, warnings);
    CHECK(warnings.empty());
    const auto back = io::openSeries((d / name).string());
    REQUIRE(back.size() == 3);  // dim[4] = 3, toffset 1, pixdim[4] 1: the pattern's numbers
    CHECK(back.frames[0].time == 1.0);
    CHECK(back.frames[2].time == 3.0);
    CHECK(back.timeUnit == "s");
    const vol::Volume v = io::readFrame(back, 2);
    CHECK(v.dims == glm::ivec3(3, 2, 2));
    CHECK(v.at(2, 1, 1) == 32.0f);  // frame 3's mark 30 + x
  }
  // Times 1, 2, 4: NIfTI has one step, the mean 1.5, and says so.
  io::writeVolume((d / "f_4.npy").string(), marked(40.0f));
  fs::remove(d / "f_3.npy");
  std::vector<std::string> warnings;
  io::writeNiftiSeries((d / "uneven.nii").string(), io::openSeries((d / "f_%d.npy").string()), {}, warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("not evenly spaced") != std::string::npos);
  CHECK(io::openSeries((d / "uneven.nii").string()).frames[2].time == 4.0);  // 1 + 2 x 1.5
}

TEST_CASE("series: the histogram over every frame, by hand and against direct counting") {
  const fs::path d = folder("histogram");
  // Constant frames 10, 20, 40 of 12 voxels: bins over [10, 40] at floor((v - 10) / 30 x 256): 0, 85, 255.
  for (int n : {0, 1, 2})
    io::writeVolume((d / ("c_" + std::to_string(n) + ".npy")).string(),
                    vol::makeVolume({3, 2, 2}, [n](int, int, int) { return n == 2 ? 40.0f : 10.0f * (n + 1); }));
  const auto values = io::seriesValues(io::openSeries((d / "c_%d.npy").string()));
  CHECK(values.lo == 10.0f);
  CHECK(values.hi == 40.0f);
  REQUIRE(values.histogram.counts.size() == 256);
  CHECK(values.histogram.counts[0] == 12.0);
  CHECK(values.histogram.counts[85] == 12.0);
  CHECK(values.histogram.counts[255] == 12.0);
  double total = 0.0;
  for (double c : values.histogram.counts) total += c;
  CHECK(total == 36.0);
  // Two ramps of 1000 distinct values (0.37 i and 100 + 0.51 i) in 64 bins: each count within the values that lie
  // within 1/4096 of their frame's range of a bin edge of the direct count.
  auto ramp = [](float a, float b) {
    return vol::makeVolume({10, 10, 10}, [=](int x, int y, int z) { return a + b * float(x + 10 * y + 100 * z); });
  };
  io::writeVolume((d / "r_0.npy").string(), ramp(0.0f, 0.37f));
  io::writeVolume((d / "r_1.npy").string(), ramp(100.0f, 0.51f));
  const auto r = io::seriesValues(io::openSeries((d / "r_%d.npy").string()), nullptr, {}, 64);
  CHECK(r.lo == 0.0f);
  CHECK(r.hi == doctest::Approx(100.0f + 0.51f * 999.0f));
  std::vector<double> direct(64, 0.0);
  double nearEdge = 0.0;  // values within one fine bin (their frame's range / 4096) of a bin edge: they may move
  const double width = (r.hi - r.lo) / 64.0;
  for (int f = 0; f < 2; ++f)
    for (int i = 0; i < 1000; ++i) {
      const float v = f ? 100.0f + 0.51f * float(i) : 0.37f * float(i);
      direct[size_t(std::clamp(int((v - r.lo) / (r.hi - r.lo) * 64.0f), 0, 63))] += 1.0;
      const double fine = (f ? 0.51 : 0.37) * 999.0 / 4096.0, t = (v - r.lo) / width;
      if (std::min(t - std::floor(t), std::ceil(t) - t) * width < fine) nearEdge += 1.0;
    }
  double moved = 0.0, counted = 0.0;
  for (size_t b = 0; b < 64; ++b)
    moved += std::abs(r.histogram.counts[b] - direct[b]), counted += r.histogram.counts[b];
  CHECK(counted == 2000.0);
  CHECK(nearEdge < 50.0);          // the bound is a small share of the 2000 values
  CHECK(moved <= 2.0 * nearEdge);  // each moved value leaves one bin and enters another
}

TEST_CASE("series: the value range over every frame") {
  const fs::path d = folder("range");
  for (int n : {1, 2, 3}) io::writeVolume((d / ("f_" + std::to_string(n) + ".npy")).string(), marked(10.0f * n));
  const auto s = io::openSeries((d / "f_%d.npy").string());
  io::LoadProgress p;
  const auto values = io::seriesValues(s, &p);
  CHECK(values.lo == 10.0f);  // frame 1's mark + x = 0
  CHECK(values.hi == 32.0f);  // frame 3's mark + x = 2
  CHECK(p.fraction == 1.0f);
  p.cancel = true;
  CHECK(errorOf([&] { io::seriesValues(s, &p); }).find("cancelled") != std::string::npos);
}
