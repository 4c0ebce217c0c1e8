#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <variant>

#include "hand_files.h"
#include "vislab/io/volume_format.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"
#include "vislab/volume/volume.h"

namespace io = vislab::io;
namespace vol = vislab::volume;
namespace fs = std::filesystem;
using vislab::test::int16Voxels;
const auto gzip = vislab::test::gzipBytes;

namespace {
std::string tmp(const std::string& name) {
  const auto d = fs::temp_directory_path() / "vislab_volume_io";
  fs::create_directories(d);
  return (d / name).string();
}
void writeBytes(const std::string& path, const std::string& header, const std::vector<uint8_t>& data) {
  std::ofstream f(path, std::ios::binary);
  f << header;
  f.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
}
void checkVoxels(const vol::Volume& v) {
  REQUIRE(v.dims == glm::ivec3(3, 2, 2));
  CHECK(std::holds_alternative<vol::VoxelVector<int16_t>>(v.native));  // kept as int16: 2 bytes a voxel
  CHECK(v.voxelBytes() == (12 + vol::kNativePadding) * 2);
  CHECK(v.at(2, 1, 1) == 112.0f);
  CHECK(v.at(1, 0, 1) == 101.0f);
  CHECK(v.minValue == 0.0f);
  CHECK(v.maxValue == 112.0f);
}
}  // namespace

TEST_CASE("hand-written headers: fld, nrrd (raw, gzip, detached), mha, mhd, vti, nii") {
  const auto data = int16Voxels();
  writeBytes(tmp("a.fld"),
             "# AVS\nndim=3 # three\ndim1=3\ndim2=2\ndim3=2\nnspace=3\nveclen=1\ndata=short\nfield=uniform\n\f\f",
             data);
  auto v = io::readVolume(tmp("a.fld"));
  checkVoxels(v);
  CHECK(v.type == "int16");
  writeBytes(tmp("a.nrrd"),
             "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nspacings: 0.5 1 2\nendian: little\nencoding: raw\n\n",
             data);
  v = io::readVolume(tmp("a.nrrd"));
  checkVoxels(v);
  CHECK(v.geometry.spacing.x == 0.5);
  writeBytes(tmp("g.nrrd"), "NRRD0004\ntype: int16\ndimension: 3\nsizes: 3 2 2\nendian: little\nencoding: gzip\n\n",
             gzip(data));
  checkVoxels(io::readVolume(tmp("g.nrrd")));
  // Big-endian and compressed: inflated into the int16 storage, then swapped in place.
  auto swapped = data;
  for (size_t i = 0; i + 1 < swapped.size(); i += 2) std::swap(swapped[i], swapped[i + 1]);
  writeBytes(tmp("gb.nrrd"), "NRRD0004\ntype: int16\ndimension: 3\nsizes: 3 2 2\nendian: big\nencoding: gzip\n\n",
             gzip(swapped));
  checkVoxels(io::readVolume(tmp("gb.nrrd")));
  writeBytes(tmp("d.raw"), "", data);
  writeBytes(tmp("d.nhdr"),
             "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nendian: little\nencoding: raw\ndata file: d.raw\n",
             {});
  checkVoxels(io::readVolume(tmp("d.nhdr")));
  writeBytes(tmp("a.mha"),
             "ObjectType = Image\nNDims = 3\nDimSize = 3 2 2\nElementType = MET_SHORT\nElementDataFile = LOCAL\n",
             data);
  checkVoxels(io::readVolume(tmp("a.mha")));
  writeBytes(tmp("m.mhd"),
             "NDims = 3\nDimSize = 3 2 2\nElementSpacing = 1 1 3\nElementType = MET_SHORT\nElementDataFile = d.raw\n",
             {});
  v = io::readVolume(tmp("m.mhd"));
  checkVoxels(v);
  CHECK(v.geometry.spacing.z == 3.0);
  std::vector<uint8_t> app = {24, 0, 0, 0};  // UInt32 byte count header
  app.insert(app.end(), data.begin(), data.end());
  writeBytes(
      tmp("a.vti"),
      "<VTKFile type=\"ImageData\" byte_order=\"LittleEndian\"><ImageData WholeExtent=\"0 2 0 1 0 1\" Spacing=\"1 1 "
      "1\">"
      "<Piece Extent=\"0 2 0 1 0 1\"><PointData><DataArray type=\"Int16\" Name=\"v\" format=\"appended\" offset=\"0\"/>"
      "</PointData></Piece></ImageData><AppendedData encoding=\"raw\">_",
      app);
  checkVoxels(io::readVolume(tmp("a.vti")));
  // NIfTI-1: a 348-byte header by hand (dim, datatype 4 = int16, pixdim, vox_offset 352, magic).
  std::vector<uint8_t> nii(352, 0);
  auto put16 = [&](size_t off, int16_t x) { std::memcpy(&nii[off], &x, 2); };
  auto putf = [&](size_t off, float x) { std::memcpy(&nii[off], &x, 4); };
  const int32_t hdr = 348;
  std::memcpy(&nii[0], &hdr, 4);
  put16(40, 3), put16(42, 3), put16(44, 2), put16(46, 2), put16(48, 1);
  put16(70, 4), put16(72, 16);
  putf(80, 0.9f), putf(84, 0.9f), putf(88, 1.5f), putf(108, 352.0f), putf(112, 2.0f), putf(116, -1.0f);
  std::memcpy(&nii[344], "n+1", 4);
  nii.insert(nii.end(), data.begin(), data.end());
  writeBytes(tmp("a.nii"), "", nii);
  v = io::readVolume(tmp("a.nii"));
  REQUIRE(v.dims == glm::ivec3(3, 2, 2));
  CHECK(v.at(2, 1, 1) == doctest::Approx(112 * 2 - 1));  // scl_slope 2, scl_inter -1
  CHECK(v.geometry.spacing.z == doctest::Approx(1.5));
  writeBytes(tmp("a.nii.gz"), "", gzip(nii));
  CHECK(io::readVolume(tmp("a.nii.gz")).at(2, 1, 1) == doctest::Approx(223));
}

namespace {
// A NIfTI-2 file by hand (nibabel's nifti2.py layout): the 540-byte header in 64-bit integers and doubles (dims
// 3 x 2 x 2, int16, pixdim, vox_offset 544, scl_slope 2, scl_inter -1, an oblique sform), then the int16 voxels; in
// big-endian order where bigEndian (every field and voxel byte-swapped).
std::vector<uint8_t> nifti2File(bool bigEndian) {
  std::vector<uint8_t> b(544, 0);
  auto put = [&](size_t off, auto x) {
    std::memcpy(&b[off], &x, sizeof x);
    if (bigEndian) std::reverse(b.begin() + static_cast<long>(off), b.begin() + static_cast<long>(off + sizeof x));
  };
  put(0, int32_t{540});
  std::memcpy(&b[4], "n+2\0\r\n\032\n", 8);
  put(12, int16_t{4}), put(14, int16_t{16});
  const int64_t dim[8] = {3, 3, 2, 2, 1, 1, 1, 1};
  for (int i = 0; i < 8; ++i) put(16 + 8 * i, dim[i]);
  for (int i = 1; i <= 3; ++i) put(104 + 8 * i, double{0.5} * i);
  put(168, int64_t{544}), put(176, 2.0), put(184, -1.0);
  put(348, int32_t{1});  // sform_code: the rows below are the affine (i along +y, j along -x)
  const double srow[3][4] = {{0, -2, 0, 10}, {1, 0, 0, 20}, {0, 0, 3, 30}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) put(400 + 32 * r + 8 * c, srow[r][c]);
  put(500, int32_t{2 | 8});  // mm and s
  auto voxels = int16Voxels();
  if (bigEndian)
    for (size_t i = 0; i < voxels.size(); i += 2) std::swap(voxels[i], voxels[i + 1]);
  b.insert(b.end(), voxels.begin(), voxels.end());
  return b;
}
}  // namespace

TEST_CASE("NIfTI-2 (nibabel's 540-byte header) read as NIfTI-1 is: voxels, scaling, sform, both byte orders") {
  for (const bool big : {false, true}) {
    INFO(big);
    const auto file = nifti2File(big);
    writeBytes(tmp("n2.nii"), "", file);
    for (const std::string& path : {tmp("n2.nii"), tmp("n2.nii.gz")}) {
      if (path.ends_with(".gz")) writeBytes(path, "", gzip(file));
      const vol::Volume v = io::readVolume(path);
      REQUIRE(v.dims == glm::ivec3(3, 2, 2));
      CHECK(v.at(2, 1, 1) == doctest::Approx(112 * 2 - 1));  // scl_slope 2, scl_inter -1
      CHECK(v.at(1, 0, 1) == doctest::Approx(101 * 2 - 1));
      // the sform by hand: spacing = column lengths (1, 2, 3), origin = the last column
      CHECK(v.geometry.spacing.x == doctest::Approx(1.0));
      CHECK(v.geometry.spacing.y == doctest::Approx(2.0));
      CHECK(v.geometry.spacing.z == doctest::Approx(3.0));
      CHECK(v.geometry.toWorld({1, 1, 1}).x == doctest::Approx(8.0));   // 10 - 2
      CHECK(v.geometry.toWorld({1, 1, 1}).y == doctest::Approx(21.0));  // 20 + 1
      CHECK(v.geometry.toWorld({1, 1, 1}).z == doctest::Approx(33.0));
    }
  }
  auto cut = nifti2File(false);
  cut.resize(400);  // the header stops short of its 540 bytes
  writeBytes(tmp("n2cut.nii"), "", cut);
  CHECK_THROWS_WITH_AS(io::readVolume(tmp("n2cut.nii")), doctest::Contains("NIfTI-2 header"), vislab::Error);
}

TEST_CASE("every writer round-trips through its reader") {
  vol::Volume v =
      vol::makeVolume({5, 4, 3}, [](int x, int y, int z) { return static_cast<float>(x + 7 * y - 20 * z); });
  v.geometry.spacing = {0.5, 1.0, 2.0};
  for (const std::string& ext : io::formatExtensions(true)) {
    INFO(ext);
    const std::string p = tmp("rt" + ext);
    io::writeVolume(p, v);
    const auto back = io::readVolume(p);
    REQUIRE(back.dims == v.dims);
    CHECK(vol::floatVoxels(back) == v.data);
    CHECK(back.isNative() == (ext == ".fld"));  // .fld stores these as short, kept as int16
    if (io::formatOf(p)->spacing) CHECK(back.geometry.spacing.z == 2.0);
  }
  vol::Volume f = v;
  f.data[0] = 0.5f;
  CHECK_THROWS_AS(io::writeVolume(tmp("frac.fld"), f), vislab::Error);  // .fld holds integers only
}

TEST_CASE("bad volume files are errors with the file's name, never crashes") {
  const auto data = int16Voxels();
  auto expectError = [](const std::string& path, const std::string& why) {
    try {
      io::readVolume(path);
      FAIL("no error for " << path);
    } catch (const vislab::Error& e) {
      const std::string w = e.what();
      CHECK(w.rfind(path + ": ", 0) == 0);
      CHECK_MESSAGE(w.find(why) != std::string::npos, w);
    }
  };
  // Truncated data, a header that lies, dims of 0 or beyond 2^31 voxels, unknown type and encoding.
  writeBytes(tmp("t.fld"), "ndim=3\ndim1=3\ndim2=2\ndim3=3\ndata=short\n\f\f", data);
  expectError(tmp("t.fld"), "truncated");
  writeBytes(tmp("z.nrrd"), "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 0 2\nencoding: raw\n\n", data);
  expectError(tmp("z.nrrd"), "at least 1");
  writeBytes(tmp("h.nrrd"), "NRRD0004\ntype: short\ndimension: 3\nsizes: 65536 65536 65536\nencoding: raw\n\n", data);
  expectError(tmp("h.nrrd"), "2^31");
  writeBytes(tmp("u.nrrd"), "NRRD0004\ntype: quaternion\ndimension: 3\nsizes: 3 2 2\nencoding: raw\n\n", data);
  expectError(tmp("u.nrrd"), "unsupported NRRD type");
  writeBytes(tmp("e.nrrd"), "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nendian: little\nencoding: bzip2\n\n",
             data);
  expectError(tmp("e.nrrd"), "encoding");
  auto gz = gzip(data);
  gz.resize(gz.size() / 2);  // a gzip stream that breaks off
  writeBytes(tmp("b.nrrd"), "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nendian: little\nencoding: gzip\n\n",
             gz);
  expectError(tmp("b.nrrd"), "compressed data");
  std::vector<uint8_t> junk(200, 0x5a);
  writeBytes(tmp("j.nii"), "", junk);
  expectError(tmp("j.nii"), "truncated NIfTI header");
  writeBytes(tmp("j.mha"), "NDims = 3\nDimSize = 3 2\nElementType = MET_SHORT\nElementDataFile = LOCAL\n", data);
  expectError(tmp("j.mha"), "DimSize");
  writeBytes(tmp("empty.vti"), "", {});
  expectError(tmp("empty.vti"), "not a VTK ImageData");
  expectError(tmp("missing.nrrd"), "");
  expectError(tmp("x.unknown"), "unknown volume format");
}

TEST_CASE("voxels stay in their file's type: 8- and 16-bit integers as they are, the rest as float32") {
  // Four voxels 1, -2, 300, -32768 (each type holds what it can: the bytes below by hand).
  struct Case {
    io::VoxelType type;
    bool big;
    std::vector<uint8_t> bytes;
    std::vector<float> values;
    size_t bytesPerVoxel;
  };
  const Case cases[] = {
      {io::VoxelType::U8, false, {1, 254, 44, 0}, {1, 254, 44, 0}, 1},
      {io::VoxelType::I8, false, {1, 254, 44, 128}, {1, -2, 44, -128}, 1},
      {io::VoxelType::U16, false, {1, 0, 254, 255, 44, 1, 0, 128}, {1, 65534, 300, 32768}, 2},
      {io::VoxelType::I16, false, {1, 0, 254, 255, 44, 1, 0, 128}, {1, -2, 300, -32768}, 2},
      {io::VoxelType::I16, true, {0, 1, 255, 254, 1, 44, 128, 0}, {1, -2, 300, -32768}, 2},
      {io::VoxelType::I32,
       false,
       {1, 0, 0, 0, 254, 255, 255, 255, 44, 1, 0, 0, 0, 128, 255, 255},
       {1, -2, 300, -32768},
       4},
  };
  for (const Case& c : cases) {
    INFO(io::voxelTypeName(c.type) << (c.big ? " big-endian" : ""));
    writeBytes(tmp("t.raw"), "", c.bytes);
    const vol::Volume v = io::readRaw(tmp("t.raw"), {2, 2, 1}, c.type, c.big);
    CHECK(v.isNative() == (c.bytesPerVoxel < 4));
    CHECK(v.warnings.size() == (c.bytesPerVoxel < 4 ? 0u : 1u));  // int32: a note that it is held as float32
    CHECK(v.bytesPerVoxel() == c.bytesPerVoxel);
    CHECK(v.type == io::voxelTypeName(c.type));
    for (size_t i = 0; i < 4; ++i) CHECK(v.value(i) == c.values[i]);
    CHECK(v.minValue == *std::min_element(c.values.begin(), c.values.end()));
    CHECK(v.maxValue == *std::max_element(c.values.begin(), c.values.end()));
    CHECK(vol::floatVoxels(v) == vol::VoxelVector<float>(c.values.begin(), c.values.end()));
    // Written as float32 and read back: the same values.
    io::writeVolume(tmp("t.nrrd"), v);
    const vol::Volume back = io::readVolume(tmp("t.nrrd"));
    CHECK_FALSE(back.isNative());
    CHECK(back.data == vol::floatVoxels(v));
  }
  // The padding after the last voxel is zero (the packets' 32-bit gathers read into it).
  writeBytes(tmp("t.raw"), "", {7, 0, 9, 0});
  const vol::Volume v = io::readRaw(tmp("t.raw"), {2, 1, 1}, io::VoxelType::U16);
  const auto& u = std::get<vol::VoxelVector<uint16_t>>(v.native);
  REQUIRE(u.size() == 2 + vol::kNativePadding);
  for (size_t i = 2; i < u.size(); ++i) CHECK(u[i] == 0);
}

TEST_CASE("raw volumes with user-given dims and type") {
  writeBytes(tmp("r.raw"), "HDR!", int16Voxels());
  checkVoxels(io::readRaw(tmp("r.raw"), {3, 2, 2}, io::VoxelType::I16, false, 4));
  CHECK_THROWS_AS(io::readRaw(tmp("r.raw"), {3, 2, 3}, io::VoxelType::I16, false, 4), vislab::Error);
  CHECK(io::voxelTypeFromName("uint16") == io::VoxelType::U16);
  io::LoadProgress p;
  p.cancel = true;
  CHECK_THROWS_AS(io::readRaw(tmp("r.raw"), {3, 2, 2}, io::VoxelType::I16, false, 4, &p), vislab::Error);
}

TEST_CASE("the format table: every extension once, each reaches its row, help and errors list the table") {
  std::set<std::string> seen;
  for (const auto& f : io::volumeFormats()) {
    CAPTURE(std::string(f.name));
    REQUIRE(static_cast<bool>(f.read));
    REQUIRE(!f.extensions.empty());
    for (const auto& e : f.extensions) {
      CHECK(seen.insert(e).second);  // no extension in two rows
      CHECK(e == io::detail::extensionOf("some/Folder.v2/x" + e));
      CHECK(io::formatOf("x" + e) == &f);
      CHECK(io::extensionList(false).find(e) != std::string::npos);
      CHECK((io::extensionList(true).find(e) != std::string::npos) == (f.write != nullptr));
    }
  }
  CHECK(io::formatOf("x.unknown") == nullptr);
  CHECK(io::extensionList(false).find(".pvti") != std::string::npos);  // read only
  CHECK(io::extensionList(true).find(".pvti") == std::string::npos);
  auto errorOf = [](auto&& f) {
    try {
      f();
    } catch (const vislab::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const auto v = vol::makeVolume({2, 2, 2}, [](int x, int, int) { return static_cast<float>(x); });
  CHECK(errorOf([] { io::readVolume("x.abc"); }).find(io::extensionList(false)) != std::string::npos);
  CHECK(errorOf([&] { io::writeVolume(tmp("x.pvti"), v); }).find(io::extensionList(true)) != std::string::npos);
}
