// Volume geometry: every format's index-to-world affine (LPS turned into RAS), nibabel's choice of sform,
// qform and pixdim, orientation codes, round trips through every pair of formats, and legacy VTK files.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "vislab/io/volume_format.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"
#include "vislab/volume/volume.h"

namespace io = vislab::io;
namespace vol = vislab::volume;
namespace fs = std::filesystem;

namespace {
std::string tmp(const std::string& name) {
  const auto d = fs::temp_directory_path() / "vislab_geometry";
  fs::create_directories(d);
  return (d / name).string();
}
void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}
std::string data(const std::string& name) {
  return std::string(VISLAB_SOURCE_DIR) + "/tests/core/data/" + name;
}

// |a - b| per element of the 3 x 4 part.
void checkAffine(const glm::dmat4& a, const double (&rows)[3][4], double tol) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      INFO("row " << r << " col " << c << ": " << a[c][r] << " vs " << rows[r][c]);
      CHECK(std::fabs(a[c][r] - rows[r][c]) <= tol);
    }
}
void checkClose(const glm::dmat4& a, const glm::dmat4& b, double tol) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) {
      INFO("row " << r << " col " << c << ": " << a[c][r] << " vs " << b[c][r]);
      CHECK(std::fabs(a[c][r] - b[c][r]) <= tol);
    }
}
// An oblique, anisotropic, anatomical geometry (0.7 x 0.8 x 1.25, turned about two axes, x flipped).
vol::Geometry oblique() {
  const double a = 0.35, b = -0.6;
  const glm::dmat3 rx(1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a));
  const glm::dmat3 rz(std::cos(b), std::sin(b), 0, -std::sin(b), std::cos(b), 0, 0, 0, 1);
  glm::dmat3 d = rz * rx;
  d[0] = -d[0];
  return vol::geometryFrom({0.7, 0.8, 1.25}, d, {-91.5, 12.25, 40.0}, true, "oblique");
}
}  // namespace

TEST_CASE("NIfTI geometry as nibabel reads it: sform, else qform (with qfac), else pixdim") {
  // nibabel's affines of the files it wrote (tests/reference/nifti_geometry.py).
  const double sform[3][4] = {{-1.969615, -0.326352, 0.130661, 117.800003},
                              {-0.347296, 1.850833, -0.741013, -35.700001},
                              {0.0, 0.68404, 2.067324, -7.2}};
  const double pixdim[3][4] = {{-0.7, 0, 0, 1.05}, {0, 0.8, 0, -1.6}, {0, 0, 1.25, -3.125}};
  for (const char* f : {"geometry_sform.nii", "geometry_qform.nii"}) {
    INFO(f);
    const auto v = io::readVolume(data(f));
    REQUIRE(v.dims == glm::ivec3(4, 5, 6));
    CHECK(v.at(1, 0, 0) == 1.0f);  // x fastest: value = x + 4 y + 20 z
    CHECK(v.at(0, 1, 0) == 4.0f);
    checkAffine(v.geometry.indexToWorld(), sform, 2e-6);
    CHECK(v.geometry.anatomical);
    CHECK(vol::orientationCode(v.geometry) == "LAS");
  }
  const auto p = io::readVolume(data("geometry_pixdim.nii"));
  checkAffine(p.geometry.indexToWorld(), pixdim, 1e-6);
  CHECK(vol::orientationCode(p.geometry) == "LAS");
}

TEST_CASE("orientation codes follow nibabel's aff2axcodes") {
  vol::Geometry g;
  g.anatomical = true;
  CHECK(vol::orientationCode(g) == "RAS");
  g.direction = glm::dmat3(0, 1, 0, 0, 0, 1, 1, 0, 0);  // i along +y (A), j along +z (S), k along +x (R)
  CHECK(vol::orientationCode(g) == "ASR");
  g.direction = glm::dmat3(-1, 0, 0, 0, -1, 0, 0, 0, 1);
  CHECK(vol::orientationCode(g) == "LPS");
  g.anatomical = false;
  CHECK(vol::orientationCode(g) == "");
}

TEST_CASE("NRRD and MetaImage geometry: LPS is turned into RAS") {
  // NRRD in LPS: axis i steps (1, 0, 0) mm, j (0, 2, 0), k (0, 0, 3); origin (10, 20, 30).
  const std::string voxels(8 * 4, '\0');
  writeText(tmp("lps.nrrd"),
            "NRRD0004\ntype: float\ndimension: 3\nspace: left-posterior-superior\nsizes: 2 2 2\n"
            "space directions: (1,0,0) (0,2,0) (0,0,3)\nspace origin: (10,20,30)\nencoding: raw\nendian: little\n\n" +
                voxels);
  const auto n = io::readVolume(tmp("lps.nrrd"));
  const double nrrd[3][4] = {{-1, 0, 0, -10}, {0, -2, 0, -20}, {0, 0, 3, 30}};
  checkAffine(n.geometry.indexToWorld(), nrrd, 1e-12);
  CHECK(vol::orientationCode(n.geometry) == "LPS");
  // MetaImage (ITK, LPS): TransformMatrix gives axis i's direction first: i along LPS +y, j along LPS -x.
  writeText(tmp("turned.mha"),
            "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\n"
            "Offset = 1 2 3\nElementSpacing = 0.5 0.25 2\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n" +
                voxels);
  const auto m = io::readVolume(tmp("turned.mha"));
  const double meta[3][4] = {{0, 0.25, 0, -1}, {-0.5, 0, 0, -2}, {0, 0, 2, 3}};
  checkAffine(m.geometry.indexToWorld(), meta, 1e-12);
  // VTK XML: Direction row-major (columns are the index axes), no anatomical frame; the extent's start counts.
  writeText(tmp("turned.vti"),
            "<VTKFile type=\"ImageData\" version=\"1.0\"><ImageData WholeExtent=\"1 2 0 1 0 1\" Origin=\"4 5 6\" "
            "Spacing=\"1 2 3\" Direction=\"0 -1 0 1 0 0 0 0 1\"><Piece Extent=\"1 2 0 1 0 1\"><PointData>"
            "<DataArray type=\"Float32\" format=\"ascii\">0 1 2 3 4 5 6 7</DataArray></PointData></Piece>"
            "</ImageData></VTKFile>\n");
  const auto t = io::readVolume(tmp("turned.vti"));
  const double vti[3][4] = {{0, -2, 0, 4}, {1, 0, 0, 6}, {0, 0, 3, 6}};  // origin + D (spacing x (1, 0, 0))
  checkAffine(t.geometry.indexToWorld(), vti, 1e-12);
  CHECK_FALSE(t.geometry.anatomical);
  CHECK(vol::orientationCode(t.geometry) == "");
}

TEST_CASE("convert keeps the affine through every pair of formats that can hold it") {
  vol::Volume v = vol::makeVolume({5, 4, 3}, [](int x, int y, int z) { return static_cast<float>(x + 7 * y - 9 * z); });
  v.geometry = oblique();
  // Formats that hold a turned, anatomical affine, and those that hold an axis-aligned one.
  std::vector<std::string> full, all;  // the writers of the whole affine; of spacing and origin
  for (const auto& f : io::volumeFormats())
    if (f.write && f.spacing) {
      all.insert(all.end(), f.extensions.begin(), f.extensions.end());
      if (f.direction && f.anatomical) full.insert(full.end(), f.extensions.begin(), f.extensions.end());
    }
  REQUIRE(full.size() >= 6);  // NRRD, NIfTI and MetaImage, each attached and detached or compressed
  for (const auto& a : full)
    for (const auto& b : full) {
      INFO(a << " -> " << b);
      io::writeVolume(tmp("pair" + a), v);
      const auto mid = io::readVolume(tmp("pair" + a));
      io::writeVolume(tmp("pair2" + b), mid);
      const auto back = io::readVolume(tmp("pair2" + b));
      checkClose(back.geometry.indexToWorld(), v.geometry.indexToWorld(), 1e-4);
      CHECK(back.geometry.anatomical);
      CHECK(back.data == v.data);
      CHECK(io::geometryLoss(tmp("x" + b), mid.geometry).empty());
    }
  vol::Volume aligned = v;
  aligned.geometry = vol::geometryFrom({0.7, 0.8, 1.25}, glm::dmat3(1.0), {-91.5, 12.25, 40.0}, false, "aligned");
  for (const auto& a : all)
    for (const auto& b : all) {
      INFO(a << " -> " << b);
      io::writeVolume(tmp("al" + a), aligned);
      io::writeVolume(tmp("al2" + b), io::readVolume(tmp("al" + a)));
      checkClose(io::readVolume(tmp("al2" + b)).geometry.indexToWorld(), aligned.geometry.indexToWorld(), 1e-4);
    }
  // What cannot be held is said.
  CHECK(io::geometryLoss("x.npy", v.geometry).find("npy") != std::string::npos);
  CHECK(io::geometryLoss("x.vtk", v.geometry).find("direction") != std::string::npos);
  CHECK(io::geometryLoss("x.vti", v.geometry).find("anatomical") != std::string::npos);
  CHECK(io::geometryLoss("x.vti", aligned.geometry).empty());
}

TEST_CASE("a spacing and origin can be given for formats without them") {
  vol::Volume v = vol::makeVolume({3, 2, 2}, [](int x, int, int) { return static_cast<float>(x); });
  io::writeVolume(tmp("plain.npy"), v);
  io::ReadOptions o;
  o.spacing = glm::dvec3(0.5, 0.5, 1.5);
  o.origin = glm::dvec3(1, 2, 3);
  const auto r = io::readVolume(tmp("plain.npy"), nullptr, o);
  CHECK(r.geometry.toWorld({2, 1, 1}) == glm::dvec3(2.0, 2.5, 4.5));
  o.spacing = glm::dvec3(0, 1, 1);
  CHECK_THROWS_AS(io::readVolume(tmp("plain.npy"), nullptr, o), vislab::Error);
}

TEST_CASE("legacy VTK: structured points in ASCII and big-endian binary, every type, named arrays") {
  writeText(tmp("a.vtk"),
            "# vtk DataFile Version 3.0\nhand made\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 2 2\n"
            "ORIGIN 1 2 3\nSPACING 0.5 1 2\nPOINT_DATA 12\nSCALARS density float 1\nLOOKUP_TABLE default\n"
            "0 1 2 3 4 5 6 7 8 9 10 11\nSCALARS temperature short\nLOOKUP_TABLE default\n"
            "100 101 102 103 104 105 106 107 108 109 110 111\n"
            "VECTORS velocity float\n0 0 0 1 1 1 2 2 2 3 3 3 4 4 4 5 5 5 6 6 6 7 7 7 8 8 8 9 9 9 10 10 10 11 11 11\n"
            "FIELD extra 1\npressure 1 12 double\n-1 -2 -3 -4 -5 -6 -7 -8 -9 -10 -11 -12\n");
  auto v = io::readVolume(tmp("a.vtk"));
  REQUIRE(v.dims == glm::ivec3(3, 2, 2));
  CHECK(v.arrayName == "density");
  CHECK(v.at(2, 1, 1) == 11.0f);
  CHECK(v.arrays == std::vector<std::string>{"density", "temperature", "pressure"});
  CHECK(v.geometry.toWorld({2, 1, 1}) == glm::dvec3(2.0, 3.0, 5.0));
  io::ReadOptions o;
  o.array = "temperature";
  CHECK(io::readVolume(tmp("a.vtk"), nullptr, o).at(1, 0, 0) == 101.0f);
  o.array = "pressure";
  CHECK(io::readVolume(tmp("a.vtk"), nullptr, o).at(0, 1, 0) == -4.0f);
  o.array = "nothing";
  CHECK_THROWS_WITH_AS(io::readVolume(tmp("a.vtk"), nullptr, o),
                       doctest::Contains("the file has: density, temperature, pressure"), vislab::Error);

  // BINARY, big-endian, each type: value x + 3 y + 6 z.
  const std::pair<const char*, int> types[] = {{"unsigned_char", 1},  {"char", 1},  {"short", 2},
                                               {"unsigned_short", 2}, {"int", 4},   {"unsigned_int", 4},
                                               {"float", 4},          {"double", 8}};
  for (const auto& [type, size] : types) {
    INFO(type);
    std::string body;
    for (int i = 0; i < 12; ++i) {
      uint8_t b[8] = {};
      const std::string t = type;
      if (t == "float") {
        const float f = static_cast<float>(i);
        std::memcpy(b, &f, 4);
      } else if (t == "double") {
        const double d = i;
        std::memcpy(b, &d, 8);
      } else {
        const uint64_t u = static_cast<uint64_t>(i);
        std::memcpy(b, &u, static_cast<size_t>(size));
      }
      for (int k = size - 1; k >= 0; --k) body.push_back(static_cast<char>(b[k]));  // big-endian
    }
    writeText(tmp("b.vtk"), std::string("# vtk DataFile Version 2.0\nb\nBINARY\nDATASET STRUCTURED_POINTS\n"
                                        "DIMENSIONS 3 2 2\nSPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 12\nSCALARS s ") +
                                type + "\nLOOKUP_TABLE default\n" + body + "\n");
    const auto b = io::readVolume(tmp("b.vtk"));
    CHECK(b.at(2, 1, 1) == 11.0f);
    CHECK(b.at(1, 1, 0) == 4.0f);
  }
}

TEST_CASE("legacy VTK rectilinear grids: uniform coordinates are a spacing, others are resampled") {
  const std::string head = "# vtk DataFile Version 3.0\nr\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 4 2 2\n";
  const std::string rest =
      "Y_COORDINATES 2 float\n0 2\nZ_COORDINATES 2 float\n5 6\nPOINT_DATA 16\n"
      "SCALARS x float\nLOOKUP_TABLE default\n";
  // Values equal to the x coordinate: linear, so resampling must give the coordinate again.
  writeText(tmp("u.vtk"),
            head + "X_COORDINATES 4 float\n0 0.5 1 1.5\n" + rest + "0 0.5 1 1.5 0 0.5 1 1.5 0 0.5 1 1.5 0 0.5 1 1.5\n");
  const auto u = io::readVolume(tmp("u.vtk"));
  CHECK(u.dims == glm::ivec3(4, 2, 2));
  CHECK(u.geometry.spacing == glm::dvec3(0.5, 2.0, 1.0));
  CHECK(u.geometry.origin == glm::dvec3(0.0, 0.0, 5.0));
  CHECK(u.warnings.empty());
  writeText(tmp("n.vtk"),
            head + "X_COORDINATES 4 float\n0 0.25 1 2\n" + rest + "0 0.25 1 2 0 0.25 1 2 0 0.25 1 2 0 0.25 1 2\n");
  const auto n = io::readVolume(tmp("n.vtk"));
  REQUIRE(n.dims == glm::ivec3(9, 2, 2));  // 0 .. 2 at the finest step 0.25
  CHECK(n.geometry.spacing.x == 0.25);
  for (int x = 0; x < 9; ++x) CHECK(n.at(x, 1, 1) == doctest::Approx(0.25 * x));
  REQUIRE(n.warnings.size() == 1);
  CHECK(n.warnings[0].find("resampled") != std::string::npos);
}

TEST_CASE("legacy VTK: bad files are errors that say what to do") {
  auto expect = [](const std::string& text, const std::string& why) {
    writeText(tmp("bad.vtk"), text);
    CHECK_THROWS_WITH_AS(io::readVolume(tmp("bad.vtk")), doctest::Contains(why.c_str()), vislab::Error);
  };
  const std::string v = "# vtk DataFile Version 3.0\nt\n";
  expect(v + "ASCII\nDATASET STRUCTURED_GRID\nDIMENSIONS 2 2 2\n", "Resample To Image");
  expect(v + "ASCII\nDATASET POLYDATA\n", "not a volume");
  expect("hello\n", "not a legacy VTK file");
  expect(v + "TEXT\n", "ASCII or BINARY");
  expect(v + "ASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nPOINT_DATA 8\nSCALARS s float\nLOOKUP_TABLE "
             "default\n1 2 3\n",
         "unexpected end of file");
  expect(v + "BINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nPOINT_DATA 8\nSCALARS s float\nLOOKUP_TABLE "
             "default\nabc",
         "truncated");
  expect(v + "ASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nPOINT_DATA 9\n", "does not match");
  expect(v + "ASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nPOINT_DATA 8\nSCALARS s long\n", "unsupported");
  expect(v + "ASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 0 2 2\nPOINT_DATA 0\n", "at least 1");
  expect(v + "ASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nPOINT_DATA 8\n", "no scalar point array");
}
