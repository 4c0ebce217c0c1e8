// The mesh readers (io/mesh_io.h) on files written by hand to each format's rules, on what writeMesh writes, and on
// files that are truncated or lie: the counts, corners and normals worked out by hand.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "vislab/io/mesh_io.h"
#include "vislab/util/error.h"

namespace {
namespace s = vislab::surface;

std::string tmpFile(const std::string& name, const std::string& bytes) {
  const auto dir = std::filesystem::temp_directory_path() / "vislab_mesh_io";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// The error readMesh gives for these bytes, "" if it reads them.
std::string readError(const std::string& name, const std::string& bytes) {
  try {
    vislab::io::readMesh(tmpFile(name, bytes));
  } catch (const vislab::Error& e) {
    return e.what();
  }
  return "";
}

template <typename T>
void put(std::string& out, T x, bool bigEndian) {
  char b[sizeof(T)];
  std::memcpy(b, &x, sizeof(T));
  if (bigEndian) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

// A unit right-angled tetrahedron, faces turned outward: volume 1/6, closed.
s::Mesh tetrahedron() {
  s::Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}};
  return m;
}
}  // namespace

TEST_CASE("meshes written by writeMesh read back: the same counts, volume and closure in each format") {
  s::Mesh t = tetrahedron();
  for (const auto& p : t.vertices) t.normals.push_back(p == glm::vec3(0.0f) ? glm::vec3(-1, -1, -1) / 1.7320508f : p);
  for (const std::string ext : {".ply", ".stl", ".obj", ".vtp"}) {
    const std::string path = tmpFile("t" + ext, "");
    vislab::io::writeMesh(path, t);
    const s::Mesh m = vislab::io::readMesh(path);
    INFO(ext);
    CHECK(m.vertices.size() == 4);  // STL's corners welded back into 4
    CHECK(m.triangles.size() == 4);
    const s::MeshStats st = s::measure(m);
    CHECK(st.closed);
    CHECK(st.volume == doctest::Approx(1.0 / 6.0));
    CHECK(m.normals.size() == (ext == ".stl" ? 0u : 4u));  // STL keeps only faces' normals
  }
}

TEST_CASE("PLY by hand: ascii with a quad, a comment, colours and another element; big-endian binary") {
  const std::string ascii =
      "ply\nformat ascii 1.0\ncomment by hand\nelement vertex 4\nproperty float x\nproperty float y\nproperty float "
      "z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\nproperty list uchar int "
      "vertex_indices\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n0 0 0 255 0 0\n2 0 0 0 "
      "255 0\n2 3 0 0 0 255\n0 3 0 9 9 9\n4 0 1 2 3\n0 2\n";
  const s::Mesh q = vislab::io::readMesh(tmpFile("quad.ply", ascii));
  REQUIRE(q.triangles.size() == 2);  // the quad as a fan from its first corner
  CHECK(q.triangles[0] == std::array<uint32_t, 3>{0, 1, 2});
  CHECK(q.triangles[1] == std::array<uint32_t, 3>{0, 2, 3});
  CHECK(q.vertices[2] == glm::vec3(2, 3, 0));
  CHECK(s::measure(q).area == doctest::Approx(6.0));
  CHECK(q.normals.empty());
  // Binary big-endian: doubles and a ushort count with uint indices, normals given.
  std::string be =
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double "
      "z\nproperty float nx\nproperty float ny\nproperty float nz\nelement face 1\nproperty list ushort uint "
      "vertex_indices\nend_header\n";
  for (const glm::dvec3 p : {glm::dvec3(0, 0, 0), glm::dvec3(4, 0, 0), glm::dvec3(0, 5, 0)}) {
    for (int k = 0; k < 3; ++k) put(be, p[k], true);
    for (float n : {0.0f, 0.0f, 1.0f}) put(be, n, true);
  }
  put(be, uint16_t{3}, true);
  for (uint32_t i : {0u, 1u, 2u}) put(be, i, true);
  const s::Mesh b = vislab::io::readMesh(tmpFile("be.ply", be));
  REQUIRE(b.triangles.size() == 1);
  CHECK(b.vertices[1] == glm::vec3(4, 0, 0));
  CHECK(b.vertices[2] == glm::vec3(0, 5, 0));
  REQUIRE(b.normals.size() == 3);
  CHECK(b.normals[2] == glm::vec3(0, 0, 1));
  CHECK(s::measure(b).area == doctest::Approx(10.0));
}

TEST_CASE("PLY that lies or breaks: counts past the data, a missing vertex, a short face, no header end") {
  const std::string head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000\nproperty float x\nproperty "
      "float y\nproperty float z\nend_header\n";
  CHECK(readError("lie.ply", head + std::string(24, '\0')).find("counts need at least 12000000 bytes") !=
        std::string::npos);
  const std::string tri =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
      "float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 "
      "0\n0 1 0\n";
  CHECK(readError("ok.ply", tri + "3 0 1 2\n").empty());
  CHECK(readError("far.ply", tri + "3 0 1 7\n").find("face 0 names vertex 7 of 3") != std::string::npos);
  CHECK(readError("two.ply", tri + "2 0 1\n").find("face 0 has 2 corners") != std::string::npos);
  CHECK(readError("short.ply", tri + "3 0 1\n").find("ends before") != std::string::npos);
  CHECK(readError("word.ply", tri + "3 0 1 x\n").find("'x' is not a number") != std::string::npos);
  CHECK(readError("nohead.ply", "ply\nformat ascii 1.0\n").find("no end_header") != std::string::npos);
  CHECK(readError("notply.ply", "solid x\n").find("not a PLY file") != std::string::npos);
  CHECK(
      readError("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n").find("'quad'") !=
      std::string::npos);
}

TEST_CASE("STL by hand: ASCII facets welded at shared corners; binary by its count; truncated files refused") {
  const std::string ascii =
      "solid two\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 1 1 0\n endloop\n"
      "endfacet\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 1 0\n  vertex -0 1 0\n endloop\n"
      "endfacet\nendsolid two\n";
  const s::Mesh a = vislab::io::readMesh(tmpFile("two.stl", ascii));
  CHECK(a.vertices.size() == 4);  // (0, 0, 0) and (1, 1, 0) shared; -0 is 0
  REQUIRE(a.triangles.size() == 2);
  CHECK(a.triangles[1] == std::array<uint32_t, 3>{0, 2, 3});
  CHECK(s::measure(a).area == doctest::Approx(1.0));
  CHECK(readError("cut.stl", ascii.substr(0, 60)).find("without endsolid") != std::string::npos);
  // Binary whose header starts with "solid" as some exporters write: told apart by its size.
  std::string bin = "solid but binary";
  bin.resize(80, ' ');
  put(bin, uint32_t{1}, false);
  for (float x : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 3.f, 0.f, 0.f, 0.f, 4.f, 0.f}) put(bin, x, false);
  put(bin, uint16_t{0}, false);
  const s::Mesh b = vislab::io::readMesh(tmpFile("one.stl", bin));
  CHECK(b.triangles.size() == 1);
  CHECK(s::measure(b).area == doctest::Approx(6.0));
  std::string lie = std::string(80, ' ');
  put(lie, uint32_t{1000}, false);
  CHECK(readError("lie.stl", lie).find("says 1000 triangles (50084 bytes), the file has 84 bytes") !=
        std::string::npos);
  CHECK(readError("tiny.stl", "abc").find("shorter than a binary STL's 84-byte header") != std::string::npos);
}

TEST_CASE("OBJ by hand: every corner form, negative indices, a quad; normals averaged at shared corners") {
  const std::string obj =
      "# by hand\nmtllib x.mtl\no quad\nv 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0 1.0\nvt 0 0\nvn 0 0 1\nvn 0 1 0\n"
      "usemtl m\ns off\nf 1//1 2/1/1 3//2 -1//-2\n";
  const s::Mesh m = vislab::io::readMesh(tmpFile("quad.obj", obj));
  REQUIRE(m.triangles.size() == 2);
  CHECK(m.triangles[1] == std::array<uint32_t, 3>{0, 2, 3});
  CHECK(s::measure(m).area == doctest::Approx(4.0));
  REQUIRE(m.normals.size() == 4);
  CHECK(m.normals[2] == glm::vec3(0, 1, 0));  // corner 3 names vn 2
  CHECK(m.normals[3] == glm::vec3(0, 0, 1));  // -2 is the first of the two normals
  // A corner without a normal: none at all (a partial set would shade some vertices only).
  CHECK(
      vislab::io::readMesh(tmpFile("mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2 3\n")).normals.empty());
  CHECK(readError("far.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").find("line 4: index '4' names none of the 3") !=
        std::string::npos);
  CHECK(readError("zero.obj", "v 0 0 0\nf 0 1 1\n").find("index '0'") != std::string::npos);
  CHECK(readError("short.obj", "v 0 0\n").find("line 1: v needs x y z") != std::string::npos);
  CHECK(readError("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").find("not finite") != std::string::npos);
}

TEST_CASE("VTP by hand: ascii Polys and Strips in two pieces; a count that lies; not PolyData") {
  auto piece = [](const char* points, const char* cells, const char* offsets, const char* kind, int n) {
    const std::string k = kind;
    return std::string("<Piece NumberOfPoints=\"4\" Number") + (k == "Polys" ? "OfPolys" : "OfStrips") + "=\"" +
           std::to_string(n) + "\">\n<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">" +
           points + "</DataArray></Points>\n<" + k + "><DataArray type=\"Int32\" Name=\"connectivity\" " +
           "format=\"ascii\">" + cells + "</DataArray><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">" +
           offsets + "</DataArray></" + k + ">\n</Piece>\n";
  };
  const std::string file = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\">\n<PolyData>\n" +
                           piece("0 0 0 1 0 0 1 1 0 0 1 0", "0 1 2 3", "4", "Polys", 1) +
                           piece("0 0 5 1 0 5 0 1 5 1 1 5", "0 1 2 3", "4", "Strips", 1) + "</PolyData>\n</VTKFile>\n";
  const s::Mesh m = vislab::io::readMesh(tmpFile("two.vtp", file));
  CHECK(m.vertices.size() == 8);
  REQUIRE(m.triangles.size() == 4);
  CHECK(m.triangles[1] == std::array<uint32_t, 3>{0, 2, 3});
  // The strip 4 5 6 7: (4, 5, 6), then (6, 5, 7) turned to face the same way.
  CHECK(m.triangles[2] == std::array<uint32_t, 3>{4, 5, 6});
  CHECK(m.triangles[3] == std::array<uint32_t, 3>{6, 5, 7});
  CHECK(s::measure(m).area == doctest::Approx(2.0));
  std::string lie = file;
  lie.replace(lie.find("NumberOfPoints=\"4\""), 18, "NumberOfPoints=\"9\"");
  CHECK(readError("lie.vtp", lie).find("shorter than its count") != std::string::npos);
  std::string far = file;
  far.replace(far.find("0 1 2 3"), 7, "0 1 2 9");
  CHECK(readError("far.vtp", far).find("face 0 names vertex 9 of 4") != std::string::npos);
  std::string noArray = file;  // a fuzzed shape that once threw out of the reader
  noArray.erase(noArray.find("<DataArray type=\"Float64\""), noArray.find("</Points>") - noArray.find("<DataArray"));
  CHECK(readError("noarray.vtp", noArray).find("have no <DataArray>") != std::string::npos);
  CHECK(readError("image.vtp", "<VTKFile type=\"ImageData\">").find("not a VTK PolyData file") != std::string::npos);
  CHECK(readError("m.xyz", "").find("read a mesh from .ply, .stl, .obj or .vtp") != std::string::npos);
}
