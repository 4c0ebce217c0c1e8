#include "vislab/io/mesh_io.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

namespace vislab::io {

namespace {
// The bytes of a file on their way out: gathered a MiB at a time, so a large mesh is never held twice.
struct Sink {
  std::ofstream& file;
  std::string buf;
  void append(const char* p, size_t n) {
    buf.append(p, n);
    if (buf.size() >= (size_t{1} << 20)) flush();
  }
  Sink& operator+=(const std::string& t) {
    append(t.data(), t.size());
    return *this;
  }
  void flush() {
    file.write(buf.data(), static_cast<std::streamsize>(buf.size()));
    buf.clear();
  }
};

template <typename T>
void put(Sink& out, T x) {  // little-endian, as the formats say (the hosts the lab builds on are)
  char b[sizeof(T)];
  std::memcpy(b, &x, sizeof(T));
  out.append(b, sizeof(T));
}

// Binary PLY 1.0: x y z (and nx ny nz) as float, faces as a uchar count and int indices.
void plyBytes(const surface::Mesh& m, Sink& out) {
  const bool normals = !m.normals.empty();
  std::ostringstream h;
  h << "ply\nformat binary_little_endian 1.0\ncomment written by vislab\nelement vertex " << m.vertices.size()
    << "\nproperty float x\nproperty float y\nproperty float z\n"
    << (normals ? "property float nx\nproperty float ny\nproperty float nz\n" : "") << "element face "
    << m.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  out += h.str();
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) put(out, m.vertices[i][k]);
    if (normals)
      for (int k = 0; k < 3; ++k) put(out, m.normals[i][k]);
  }
  for (const auto& t : m.triangles) {
    put(out, uint8_t{3});
    for (uint32_t v : t) put(out, static_cast<int32_t>(v));
  }
}

// Binary STL: an 80-byte header, the count, then per triangle its normal, three corners and a zero attribute.
void stlBytes(const surface::Mesh& m, Sink& out) {
  std::string header(80, '\0');
  std::memcpy(header.data(), "vislab iso-surface", 18);
  out += header;
  put(out, static_cast<uint32_t>(m.triangles.size()));
  for (const auto& t : m.triangles) {
    const glm::vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    for (const glm::vec3& p : {len > 0.0f ? n / len : glm::vec3(0.0f), a, b, c})
      for (int k = 0; k < 3; ++k) put(out, p[k]);
    put(out, uint16_t{0});
  }
}

// OBJ: v lines, vn lines where there are normals, faces 1-based (v//vn).
void objText(const surface::Mesh& m, Sink& out) {
  out += "# written by vislab\n";
  char b[128];
  for (const auto& p : m.vertices)
    out.append(b, size_t(std::snprintf(b, sizeof b, "v %.9g %.9g %.9g\n", p.x, p.y, p.z)));
  for (const auto& n : m.normals)
    out.append(b, size_t(std::snprintf(b, sizeof b, "vn %.6g %.6g %.6g\n", n.x, n.y, n.z)));
  const bool normals = !m.normals.empty();
  for (const auto& t : m.triangles) {
    const unsigned a = t[0] + 1, c = t[1] + 1, d = t[2] + 1;
    const int n = normals ? std::snprintf(b, sizeof b, "f %u//%u %u//%u %u//%u\n", a, a, c, c, d, d)
                          : std::snprintf(b, sizeof b, "f %u %u %u\n", a, c, d);
    out.append(b, size_t(n));
  }
}

// VTK XML PolyData, ASCII: Points, Polys (connectivity and offsets), the normals as point data.
void vtpText(const surface::Mesh& m, Sink& out) {
  char b[128];
  auto line = [&](const char* fmt, auto... xs) { out.append(b, size_t(std::snprintf(b, sizeof b, fmt, xs...))); };
  out +=
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n<PolyData>\n";
  line(
      "<Piece NumberOfPoints=\"%zu\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
      "NumberOfPolys=\"%zu\">\n",
      m.vertices.size(), m.triangles.size());
  if (!m.normals.empty()) {
    out +=
        "<PointData Normals=\"Normals\">\n<DataArray type=\"Float32\" Name=\"Normals\" NumberOfComponents=\"3\" "
        "format=\"ascii\">\n";
    for (const auto& n : m.normals) line("%.6g %.6g %.6g\n", n.x, n.y, n.z);
    out += "</DataArray>\n</PointData>\n";
  }
  out += "<Points>\n<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : m.vertices) line("%.9g %.9g %.9g\n", p.x, p.y, p.z);
  out += "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& t : m.triangles) line("%u %u %u\n", t[0], t[1], t[2]);
  out += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (size_t i = 0; i < m.triangles.size(); ++i) line("%zu\n", 3 * (i + 1));
  out += "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}
}  // namespace

bool isMeshFile(const std::string& path) {
  const std::string e = detail::extensionOf(path);
  return e == ".ply" || e == ".stl" || e == ".obj" || e == ".vtp";
}

void writeMesh(const std::string& path, const surface::Mesh& m) {
  const std::string e = detail::extensionOf(path);
  if (!isMeshFile(path)) throw Error(path, "write a mesh as .ply, .stl, .obj or .vtp");
  std::ofstream f(path, std::ios::binary);
  if (!f) throw Error(path, "cannot be written (no such folder, or no permission)");
  Sink out{f, {}};
  if (e == ".ply") plyBytes(m, out);
  if (e == ".stl") stlBytes(m, out);
  if (e == ".obj") objText(m, out);
  if (e == ".vtp") vtpText(m, out);
  out.flush();
  if (!f) throw Error(path, "writing failed (disk full?)");
}

}  // namespace vislab::io
