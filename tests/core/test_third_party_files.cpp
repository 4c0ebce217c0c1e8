// Files as third-party writers make them (pynrrd's and teem's NRRD test files, VTK's writers, numpy's np.save),
// each written here byte by byte by the writer's rules, with the values worked out by hand.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <variant>

#include "hand_files.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"
#include "vislab/volume/volume.h"

namespace io = vislab::io;
namespace vol = vislab::volume;
namespace fs = std::filesystem;
using vislab::test::gzipBytes;
const auto gzip = gzipBytes;
const auto voxels16 = vislab::test::int16Voxels;

namespace {
std::string tmp(const std::string& name) {
  const auto d = fs::temp_directory_path() / "vislab_third_party";
  fs::create_directories(d);
  return (d / name).string();
}
void writeFile(const std::string& path, const std::string& header, const std::vector<uint8_t>& data = {}) {
  std::ofstream f(path, std::ios::binary);
  f << header;
  f.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
}
void checkVoxels16(const vol::Volume& v) {
  REQUIRE(v.dims == glm::ivec3(3, 2, 2));
  CHECK(v.at(2, 1, 1) == 112.0f);
  CHECK(v.at(1, 0, 1) == 101.0f);
  CHECK(v.minValue == 0.0f);
  CHECK(v.maxValue == 112.0f);
}
std::string errorOf(const std::string& path) {
  try {
    io::readVolume(path);
  } catch (const vislab::Error& e) {
    return e.what();
  }
  return "no error";
}
// A .npy as np.save writes it (hand_files.h), in C or Fortran order.
std::vector<uint8_t> npy(const std::string& descr, bool fortran, const std::string& shape, const void* data, size_t n) {
  return vislab::test::handNpy(descr, shape, data, n, fortran);
}
}  // namespace

TEST_CASE("NRRD: byte skip -1 over a gzip'ed file takes its last bytes, as teem and pynrrd do") {
  // pynrrd's BallBinary30x30x30_byteskip_minus_one_nifti.nhdr: a detached header over a .nii.gz, whose 352-byte
  // NIfTI header precedes the voxels in the decompressed stream.
  std::vector<uint8_t> payload(352, 0x5c);  // what must not be read as voxels
  const auto vox = voxels16();
  payload.insert(payload.end(), vox.begin(), vox.end());
  writeFile(tmp("ball.nii.gz"), "", gzip(payload));
  writeFile(tmp("ball.nhdr"),
            "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nendian: little\nencoding: gzip\n"
            "byte skip: -1\ndata file: ball.nii.gz\n");
  checkVoxels16(io::readVolume(tmp("ball.nhdr")));
  // More than one chunk of inflated bytes before the voxels: the ring of the last bytes wraps many times.
  std::vector<uint8_t> big(3'000'001, 7);
  big.insert(big.end(), vox.begin(), vox.end());
  writeFile(tmp("big.gz"), "", gzip(big));
  writeFile(tmp("big.nhdr"),
            "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nendian: little\nencoding: gzip\n"
            "byte skip: -1\ndata file: big.gz\n");
  checkVoxels16(io::readVolume(tmp("big.nhdr")));
  // Raw: the last 24 bytes of the data file.
  std::vector<uint8_t> raw(100, 0xee);
  raw.insert(raw.end(), vox.begin(), vox.end());
  writeFile(tmp("tail.raw"), "", raw);
  writeFile(tmp("tail.nhdr"),
            "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nendian: little\nencoding: raw\n"
            "byte skip: -1\ndata file: tail.raw\n");
  checkVoxels16(io::readVolume(tmp("tail.nhdr")));
  // A positive skip counts decompressed bytes.
  writeFile(tmp("skip.gz"), "", gzip(payload));
  writeFile(tmp("skip.nhdr"),
            "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nendian: little\nencoding: gzip\n"
            "byte skip: 352\ndata file: skip.gz\n");
  checkVoxels16(io::readVolume(tmp("skip.nhdr")));
}

TEST_CASE("NRRD: payloads that do not match the sizes, a missing endian and line skip") {
  const auto vox = voxels16();
  auto longer = vox;
  longer.push_back(1);
  longer.push_back(2);
  writeFile(tmp("long.nrrd"), "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nendian: little\nencoding: gzip\n\n",
            gzip(longer));
  CHECK(errorOf(tmp("long.nrrd")).find("longer than the 24 bytes") != std::string::npos);
  const std::vector<uint8_t> shorter(vox.begin(), vox.end() - 2);
  writeFile(tmp("short.nrrd"), "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nendian: little\nencoding: gzip\n\n",
            gzip(shorter));
  CHECK(errorOf(tmp("short.nrrd")).find("end after 22 of 24 bytes") != std::string::npos);
  writeFile(tmp("noendian.nrrd"), "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nencoding: raw\n\n", vox);
  CHECK(errorOf(tmp("noendian.nrrd")).find("no 'endian' field") != std::string::npos);
  // Bytes need no byte order.
  writeFile(tmp("bytes.nrrd"), "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 1\nencoding: raw\n\n", {1, 2, 3, 4});
  CHECK(io::readVolume(tmp("bytes.nrrd")).maxValue == 4.0f);
  // line skip: whole lines of the data file before the (compressed) data.
  std::string lines = "first line\nsecond\n";
  auto gz = gzip(vox);
  writeFile(tmp("lines.raw.gz"), lines, gz);
  writeFile(tmp("lines.nhdr"),
            "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nendian: little\nencoding: gzip\n"
            "line skip: 2\ndata file: lines.raw.gz\n");
  checkVoxels16(io::readVolume(tmp("lines.nhdr")));
  writeFile(tmp("lines3.nhdr"),
            "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nendian: little\nencoding: gzip\n"
            "line skip: 9\ndata file: lines.raw.gz\n");
  CHECK(errorOf(tmp("lines3.nhdr")).find("'line skip: 9'") != std::string::npos);
  writeFile(tmp("skip2.nhdr"),
            "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nendian: little\nencoding: raw\n"
            "byte skip: -2\ndata file: tail.raw\n");
  CHECK(errorOf(tmp("skip2.nhdr")).find("'byte skip' must be -1") != std::string::npos);
}

TEST_CASE("VTI: point data only from inside <PointData>; cell data refused with a message") {
  // VTK's AMR example blocks: an empty <PointData> and a scalar <CellData> array.
  const std::string cells =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<ImageData WholeExtent=\"0 5 0 4 0 4\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece Extent=\"0 5 0 4 0 4\">\n"
      "<PointData>\n</PointData>\n<CellData Scalars=\"Density\">\n"
      "<DataArray type=\"Float32\" Name=\"Density\" format=\"ascii\">1 2 3</DataArray>\n</CellData>\n"
      "</Piece>\n</ImageData>\n</VTKFile>\n";
  writeFile(tmp("cells.vti"), cells);
  CHECK(errorOf(tmp("cells.vti")).find("cell data") != std::string::npos);
  std::string selfClosed = cells;
  selfClosed.replace(selfClosed.find("<PointData>\n</PointData>"), 24, "<PointData/>");
  writeFile(tmp("cells2.vti"), selfClosed);
  CHECK(errorOf(tmp("cells2.vti")).find("cell data") != std::string::npos);
  // Cell data first, then the point array: the point array is read (2 x 1 x 1 points).
  const std::string both =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<ImageData WholeExtent=\"0 1 0 0 0 0\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece Extent=\"0 1 0 0 0 0\">\n"
      "<CellData><DataArray type=\"Float32\" Name=\"c\" format=\"ascii\">9</DataArray></CellData>\n"
      "<PointData><DataArray type=\"Float32\" Name=\"p\" format=\"ascii\">4 5</DataArray></PointData>\n"
      "</Piece>\n</ImageData>\n</VTKFile>\n";
  writeFile(tmp("both.vti"), both);
  const auto v = io::readVolume(tmp("both.vti"));
  CHECK(v.dims == glm::ivec3(2, 1, 1));
  CHECK(v.at(0, 0, 0) == 4.0f);
  CHECK(v.at(1, 0, 0) == 5.0f);
}

namespace {
// base64 (RFC 4648) of bytes, padded: what VTK's writers put in a .vti's text.
std::string base64(const std::vector<uint8_t>& b) {
  static const char* const kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < b.size(); i += 3) {
    const uint32_t n = b[i] << 16 | (i + 1 < b.size() ? b[i + 1] << 8 : 0) | (i + 2 < b.size() ? b[i + 2] : 0);
    out += kAlphabet[n >> 18 & 63];
    out += kAlphabet[n >> 12 & 63];
    out += i + 1 < b.size() ? kAlphabet[n >> 6 & 63] : '=';
    out += i + 2 < b.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}
std::vector<uint8_t> le32(std::initializer_list<uint32_t> words) {
  std::vector<uint8_t> out;
  for (uint32_t w : words)
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<uint8_t>(w >> (8 * k)));
  return out;
}
std::string vtiHead(const std::string& compressor, const std::string& arrayFormat) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt32\"" +
         compressor +
         ">\n<ImageData WholeExtent=\"0 2 0 1 0 1\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece "
         "Extent=\"0 2 0 1 0 1\">\n<PointData><DataArray type=\"Int16\" Name=\"v\" format=\"" +
         arrayFormat + "\"";
}
}  // namespace

TEST_CASE("VTI as VTK's writer saves it by default: zlib blocks, base64, inline binary") {
  const auto values = voxels16();  // 24 bytes of int16
  const std::string zlib = " compressor=\"vtkZLibDataCompressor\"";
  // Appended raw, two zlib blocks of 16 and 8 bytes: header (2 blocks, block size 16, last block 8, the compressed
  // sizes), then the blocks.
  const auto a = gzip({values.begin(), values.begin() + 16}), b = gzip({values.begin() + 16, values.end()});
  auto payload = le32({2, 16, 8, static_cast<uint32_t>(a.size()), static_cast<uint32_t>(b.size())});
  payload.insert(payload.end(), a.begin(), a.end());
  payload.insert(payload.end(), b.begin(), b.end());
  const std::string appended = " offset=\"0\"/>\n</PointData></Piece></ImageData>\n<AppendedData encoding=\"";
  writeFile(tmp("zlib_raw.vti"), vtiHead(zlib, "appended") + appended + "raw\">_", payload);
  checkVoxels16(io::readVolume(tmp("zlib_raw.vti")));
  // The same appended as base64: the compressed header and the blocks are two runs.
  std::vector<uint8_t> blocks(payload.begin() + 20, payload.end());
  writeFile(tmp("zlib_b64.vti"), vtiHead(zlib, "appended") + appended + "base64\">\n_" +
                                     base64({payload.begin(), payload.begin() + 20}) + base64(blocks) +
                                     "\n</AppendedData></VTKFile>\n");
  checkVoxels16(io::readVolume(tmp("zlib_b64.vti")));
  // Inline binary, uncompressed: the byte count and the values as one run.
  auto counted = le32({24});
  counted.insert(counted.end(), values.begin(), values.end());
  const std::string tail = "</DataArray></PointData></Piece></ImageData></VTKFile>\n";
  writeFile(tmp("binary.vti"), vtiHead("", "binary") + ">\n  " + base64(counted) + "\n" + tail);
  checkVoxels16(io::readVolume(tmp("binary.vti")));
  // A count that disagrees with the sizes, a broken base64 character and another compressor: errors that say so.
  auto wrong = counted;
  wrong[0] = 22;
  writeFile(tmp("count.vti"), vtiHead("", "binary") + ">" + base64(wrong) + tail);
  CHECK(errorOf(tmp("count.vti")).find("byte count is 22") != std::string::npos);
  writeFile(tmp("b64bad.vti"), vtiHead("", "binary") + ">" + base64(counted).replace(5, 1, "*") + tail);
  CHECK(errorOf(tmp("b64bad.vti")).find("base64") != std::string::npos);
  writeFile(tmp("lz4.vti"), vtiHead(" compressor=\"vtkLZ4DataCompressor\"", "binary") + ">" + tail);
  CHECK(errorOf(tmp("lz4.vti")).find("vtkLZ4DataCompressor is not supported") != std::string::npos);
}

TEST_CASE("legacy VTK: COLOR_SCALARS as VTK's writer stores unsigned char voxels") {
  const std::string head = "# vtk DataFile Version 3.0\nbytes\n";
  const std::string grid = "DATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 1\nORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 4\n";
  writeFile(tmp("color_bin.vtk"), head + "BINARY\n" + grid + "COLOR_SCALARS ImageScalars 1\n", {0, 7, 128, 255});
  auto v = io::readVolume(tmp("color_bin.vtk"));
  CHECK(v.type == "uint8");
  CHECK(v.arrayName == "ImageScalars");
  CHECK(v.at(1, 0, 0) == 7.0f);
  CHECK(v.at(1, 1, 0) == 255.0f);
  // ASCII: floats in [0, 1], the bytes divided by 255.
  writeFile(tmp("color_ascii.vtk"), head + "ASCII\n" + grid + "COLOR_SCALARS ImageScalars 1\n0 0.0274510 0.501961 1\n");
  v = io::readVolume(tmp("color_ascii.vtk"));
  CHECK(v.at(1, 0, 0) == 7.0f);
  CHECK(v.at(0, 1, 0) == 128.0f);
  CHECK(v.maxValue == 255.0f);
  writeFile(tmp("color_rgb.vtk"), head + "BINARY\n" + grid + "COLOR_SCALARS rgb 3\n", std::vector<uint8_t>(12, 9));
  const std::string e = errorOf(tmp("color_rgb.vtk"));
  CHECK_MESSAGE(e.find("COLOR_SCALARS 'rgb' has 3 components") != std::string::npos, e);
}

TEST_CASE("legacy VTK: a rectilinear grid uniform to its printing precision keeps its samples") {
  // Childs' astro64.vtk: coordinates printed with six significant digits, steps 960700 +- 100.
  const std::string f =
      "# vtk DataFile Version 3.0\nastro\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 4 2 2\n"
      "X_COORDINATES 4 float\n-1.4411e+06 -480300 480400 1.4411e+06\nY_COORDINATES 2 float\n0 1\n"
      "Z_COORDINATES 2 float\n0 1\nPOINT_DATA 16\nSCALARS v float 1\nLOOKUP_TABLE default\n"
      "1 2 3 15.0774 4 5 6 7 8 9 10 11 12 13 14 0\n";
  writeFile(tmp("astro.vtk"), f);
  const auto v = io::readVolume(tmp("astro.vtk"));
  CHECK(v.dims == glm::ivec3(4, 2, 2));  // not resampled
  CHECK(v.warnings.empty());
  CHECK(v.maxValue == 15.0774f);
  CHECK(v.geometry.spacing.x == doctest::Approx(2.8822e6 / 3));
}

TEST_CASE("npy: every numpy element type, either byte order, Fortran order") {
  // float16: 1, -2, 0.5, 65504 (the largest), a subnormal 2^-24.
  const uint16_t half[] = {0x3c00, 0xc000, 0x3800, 0x7bff, 0x0001};
  auto a = io::parseNpy(npy("<f2", false, "(5,)", half, sizeof half), "f2");
  CHECK(a.data == std::vector<float>{1.0f, -2.0f, 0.5f, 65504.0f, std::ldexp(1.0f, -24)});
  // int64: numpy's default integer; 2^24 + 1 does not fit float32.
  const int64_t i8[] = {-5, 1 << 20, (1 << 24) + 1};
  a = io::parseNpy(npy("<i8", false, "(3,)", i8, sizeof i8), "i8");
  CHECK(a.data[0] == -5.0f);
  CHECK(a.data[1] == 1048576.0f);
  CHECK(a.inexact);
  a = io::parseNpy(npy("<i8", false, "(2,)", i8, 16), "i8");
  CHECK(!a.inexact);
  const uint64_t u8[] = {7, 300};
  CHECK(io::parseNpy(npy("<u8", false, "(2,)", u8, sizeof u8), "u8").data[1] == 300.0f);
  const uint8_t b1[] = {0, 1};
  CHECK(io::parseNpy(npy("|b1", false, "(2,)", b1, 2), "b1").data[1] == 1.0f);
  // Big-endian float32 1.5 is 3f c0 00 00; big-endian int16 -2 is ff fe.
  const uint8_t bef[] = {0x3f, 0xc0, 0, 0};
  CHECK(io::parseNpy(npy(">f4", false, "(1,)", bef, 4), ">f4").data[0] == 1.5f);
  const uint8_t bei[] = {0xff, 0xfe};
  CHECK(io::parseNpy(npy(">i2", false, "(1,)", bei, 2), ">i2").data[0] == -2.0f);
  // Fortran order: the 2 x 3 array [[1 2 3] [4 5 6]] is stored column by column, 1 4 2 5 3 6.
  const float colMajor[] = {1, 4, 2, 5, 3, 6};
  a = io::parseNpy(npy("<f4", true, "(2, 3)", colMajor, sizeof colMajor), "F");
  CHECK(a.shape == std::vector<size_t>{2, 3});
  CHECK(a.data == std::vector<float>{1, 2, 3, 4, 5, 6});
  CHECK(io::gridFromNpy(a, "F").at(2, 1) == 6.0f);  // column 2 of row 1
  CHECK_THROWS_AS(io::parseNpy(npy("<c8", false, "(1,)", half, 8), "complex"), vislab::Error);
}

TEST_CASE("npy volumes: 16-bit voxels kept in their type, Fortran order and 64-bit integers read") {
  // (Z, Y, X) = (2, 2, 3) int16, x + 10 y + 100 z: C order as voxels16; Fortran order with z fastest.
  const auto c = voxels16();
  writeFile(tmp("c.npy"), "", npy("<i2", false, "(2, 2, 3)", c.data(), c.size()));
  auto v = io::readVolume(tmp("c.npy"));
  checkVoxels16(v);
  CHECK(v.type == "int16");
  CHECK(std::holds_alternative<vol::VoxelVector<int16_t>>(v.native));  // 2 bytes a voxel, as NRRD's
  std::vector<int16_t> f;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z) f.push_back(static_cast<int16_t>(x + 10 * y + 100 * z));
  writeFile(tmp("f.npy"), "", npy("<i2", true, "(2, 2, 3)", f.data(), f.size() * 2));
  v = io::readVolume(tmp("f.npy"));
  checkVoxels16(v);
  CHECK(v.at(2, 0, 1) == 102.0f);
  std::vector<int64_t> l(12);
  for (int i = 0; i < 12; ++i) l[i] = i * 1000;
  writeFile(tmp("l.npy"), "", npy("<i8", false, "(2, 2, 3)", l.data(), l.size() * 8));
  v = io::readVolume(tmp("l.npy"));
  CHECK(v.type == "int64");
  CHECK(v.at(2, 1, 1) == 11000.0f);
  CHECK(v.warnings.empty());  // every value exact
  const uint8_t beu[] = {0, 1, 0, 2, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  writeFile(tmp("be.npy"), "", npy(">u2", false, "(2, 2, 3)", beu, sizeof beu));
  v = io::readVolume(tmp("be.npy"));
  CHECK(v.at(0, 0, 0) == 1.0f);
  CHECK(v.at(1, 0, 0) == 2.0f);
  CHECK(v.at(2, 0, 0) == 256.0f);
}

#include "vislab/io/shadertoy_volume.h"

TEST_CASE("shadertoy.com volumes: the 20-byte header, 8-bit and float texels, bad files refused") {
  // 2 x 1 x 1 RGBA8: the header by hand (signature, sizes, 4 channels, layout 0, format 0), then 8 bytes.
  std::vector<uint8_t> b = {'B', 'I', 'N', 0, 2, 0, 0,   0, 1, 0,   0, 0,   1, 0,
                            0,   0,   4,   0, 0, 0, 255, 0, 0, 255, 0, 128, 0, 255};
  auto v = io::parseShadertoyVolume(b, "rgba.bin");
  CHECK(v.dims == glm::ivec3(2, 1, 1));
  CHECK(v.channels == 4);
  CHECK(!v.isFloat);
  CHECK(v.bytes == std::vector<uint8_t>{255, 0, 0, 255, 0, 128, 0, 255});
  CHECK(io::shadertoyVolumeBytes(v) == b);  // written back byte for byte
  // One float channel (format 10): 1.5f is 00 00 c0 3f little-endian.
  std::vector<uint8_t> f = {'B', 'I', 'N', 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 10, 0, 0, 0, 0xc0, 0x3f};
  v = io::parseShadertoyVolume(f, "f.bin");
  CHECK(v.isFloat);
  CHECK(v.floats == std::vector<float>{1.5f});
  b.pop_back();  // a texel short
  CHECK_THROWS_WITH_AS(io::parseShadertoyVolume(b, "short.bin"), doctest::Contains("truncated"), vislab::Error);
  f[16] = 5;
  CHECK_THROWS_WITH_AS(io::parseShadertoyVolume(f, "five.bin"), doctest::Contains("5 channels"), vislab::Error);
  CHECK_THROWS_AS(io::parseShadertoyVolume({1, 2, 3}, "tiny.bin"), vislab::Error);
}

TEST_CASE("npy volumes are written in their voxels' type: an int16 volume converts to <i2, not float32") {
  const auto c = voxels16();
  writeFile(tmp("w.npy"), "", npy("<i2", false, "(2, 2, 3)", c.data(), c.size()));
  const auto v = io::readVolume(tmp("w.npy"));
  io::writeVolume(tmp("w_out.npy"), v);
  const auto bytes = io::readFileBytes(tmp("w_out.npy"));
  const auto h = io::parseNpyHeader(bytes.data(), bytes.size(), "w_out.npy");
  CHECK(h.dtype == "<i2");
  CHECK(bytes.size() == h.dataOffset + 12 * 2);  // two bytes a voxel
  checkVoxels16(io::readVolume(tmp("w_out.npy")));
}
