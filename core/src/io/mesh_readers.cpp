// Triangle meshes as other tools write them (io/mesh_io.h): PLY 1.0 (ascii, binary little- and big-endian, as Greg
// Turk's PLY description defines them), STL (binary: an 80-byte header, a count and 50 bytes a triangle; ASCII
// solid / facet / vertex), Wavefront OBJ (v, vn and f with v, v/t, v//n, v/t/n and negative indices) and VTK XML
// PolyData (every <DataArray> layout of vtk_xml_data.h; Polys and Strips). Polygons become triangle fans.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <unordered_map>

#include "formats.h"
#include "vislab/io/mesh_io.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"
#include "vtk_xml_data.h"

namespace vislab::io {

namespace {
using formats::ByteView;

// The value types of PLY properties and VTK arrays, and their bytes.
enum class Num { I8, U8, I16, U16, I32, U32, I64, U64, F32, F64 };
size_t numBytes(Num t) {
  static constexpr size_t kBytes[] = {1, 1, 2, 2, 4, 4, 8, 8, 4, 8};
  return kBytes[static_cast<int>(t)];
}

// The number of type t at p (bigEndian: the bytes reversed first).
double numAt(const uint8_t* p, Num t, bool bigEndian) {
  uint8_t b[8];
  const size_t n = numBytes(t);
  std::memcpy(b, p, n);
  if (bigEndian) std::reverse(b, b + n);
  auto as = [&b](auto x) {
    std::memcpy(&x, b, sizeof x);
    return static_cast<double>(x);
  };
  switch (t) {
    case Num::I8:
      return as(int8_t{});
    case Num::U8:
      return as(uint8_t{});
    case Num::I16:
      return as(int16_t{});
    case Num::U16:
      return as(uint16_t{});
    case Num::I32:
      return as(int32_t{});
    case Num::U32:
      return as(uint32_t{});
    case Num::I64:
      return as(int64_t{});
    case Num::U64:
      return as(uint64_t{});
    case Num::F32:
      return as(float{});
    case Num::F64:
      return as(double{});
  }
  return 0.0;
}

// Vertex index v of a polygon corner, checked against the vertices there are (a whole number in [0, count)).
uint32_t cornerIndex(double v, size_t count, size_t face, const std::string& name) {
  if (!(v >= 0.0 && v < static_cast<double>(count)) || v != std::floor(v))
    throw Error(name, "face " + std::to_string(face) + " names vertex " + std::to_string(static_cast<long long>(v)) +
                          " of " + std::to_string(count));
  return static_cast<uint32_t>(v);
}

// Appends polygon c (n corners, checked) as a fan of triangles.
void addPolygon(surface::Mesh& m, const uint32_t* c, size_t n, size_t face, const std::string& name) {
  if (n < 3) throw Error(name, "face " + std::to_string(face) + " has " + std::to_string(n) + " corners (3 or more)");
  for (size_t k = 1; k + 1 < n; ++k) m.triangles.push_back({c[0], c[k], c[k + 1]});
}

// ---- PLY

struct PlyProperty {
  std::string name;
  Num type = Num::F32;
  bool list = false;
  Num countType = Num::U8;
};
struct PlyElement {
  std::string name;
  size_t count = 0;
  std::vector<PlyProperty> props;
};
struct PlyHeader {
  int format = 0;  // 0 ascii, 1 binary little-endian, 2 binary big-endian
  std::vector<PlyElement> elements;
  size_t dataStart = 0;
};

Num plyNum(const std::string& t, const std::string& name) {
  static const std::unordered_map<std::string, Num> kTypes = {
      {"char", Num::I8},   {"int8", Num::I8},     {"uchar", Num::U8},   {"uint8", Num::U8},
      {"short", Num::I16}, {"int16", Num::I16},   {"ushort", Num::U16}, {"uint16", Num::U16},
      {"int", Num::I32},   {"int32", Num::I32},   {"uint", Num::U32},   {"uint32", Num::U32},
      {"float", Num::F32}, {"float32", Num::F32}, {"double", Num::F64}, {"float64", Num::F64}};
  const auto it = kTypes.find(t);
  if (it == kTypes.end()) throw Error(name, "PLY property type '" + t + "' is not one of PLY's");
  return it->second;
}

// One header line (words w) into h.
void plyHeaderLine(const std::vector<std::string>& w, PlyHeader& h, const std::string& name) {
  if (w.empty() || w[0] == "comment" || w[0] == "obj_info") return;
  if (w[0] == "format") {
    const std::string f = w.size() > 1 ? w[1] : "";
    h.format = f == "ascii" ? 0 : f == "binary_little_endian" ? 1 : f == "binary_big_endian" ? 2 : -1;
    if (h.format < 0) throw Error(name, "PLY format '" + f + "' (ascii, binary_little_endian or binary_big_endian)");
  } else if (w[0] == "element" && w.size() == 3) {
    char* end = nullptr;
    const unsigned long long n = std::strtoull(w[2].c_str(), &end, 10);
    if (*end || w[2][0] == '-') throw Error(name, "PLY element " + w[1] + " has no count");
    h.elements.push_back({w[1], static_cast<size_t>(n), {}});
  } else if (w[0] == "property" && !h.elements.empty() && w.size() >= 3) {
    PlyProperty p;
    if (w[1] == "list") {
      if (w.size() != 5) throw Error(name, "PLY list property needs a count type, a value type and a name");
      p = {w[4], plyNum(w[3], name), true, plyNum(w[2], name)};
    } else {
      p = {w[2], plyNum(w[1], name)};
    }
    h.elements.back().props.push_back(p);
  } else {
    throw Error(name, "PLY header line '" + w[0] + (w.size() > 1 ? " " + w[1] : "") + "' is not understood");
  }
}

PlyHeader plyHeader(ByteView b, const std::string& name) {
  const char* s = reinterpret_cast<const char*>(b.data());
  const void* end = memmem(s, b.size(), "end_header", 10);
  if (b.size() < 4 || std::memcmp(s, "ply", 3) != 0 || (s[3] != '\n' && s[3] != '\r'))
    throw Error(name, "not a PLY file (it does not start with 'ply')");
  if (!end) throw Error(name, "PLY header has no end_header");
  PlyHeader h;
  h.format = -1;
  std::istringstream lines(std::string(s, static_cast<const char*>(end) - s));
  std::string line;
  std::getline(lines, line);  // "ply"
  while (std::getline(lines, line)) {
    auto w = formats::splitWords(line);
    if (w.size() == 1 && w[0] == "format") throw Error(name, "PLY format line names no format");
    plyHeaderLine(w, h, name);
  }
  if (h.format < 0) throw Error(name, "PLY header has no format line");
  const size_t at = static_cast<const char*>(end) - s + 10;
  const void* nl = std::memchr(s + at, '\n', b.size() - at);
  if (!nl) throw Error(name, "PLY header's end_header line does not end");
  h.dataStart = static_cast<const char*>(nl) - s + 1;
  return h;
}

// Reads PLY values one after another: binary ones by their type, ascii ones as the next word.
struct PlyCursor {
  ByteView b;
  size_t at;
  int format;
  const std::string& name;
  double next(Num t) {
    if (format == 0) return nextWord();
    if (b.size() - at < numBytes(t)) throw Error(name, "PLY data ends before the header's counts do");
    const double v = numAt(b.data() + at, t, format == 2);
    at += numBytes(t);
    return v;
  }
  double nextWord() {
    while (at < b.size() && std::isspace(b[at])) ++at;
    size_t e = at;
    while (e < b.size() && !std::isspace(b[e])) ++e;
    if (e == at) throw Error(name, "PLY data ends before the header's counts do");
    const std::string w(reinterpret_cast<const char*>(b.data()) + at, e - at);
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (*end) throw Error(name, "PLY value '" + w + "' is not a number");
    at = e;
    return v;
  }
};

// A header whose counts need more bytes than the file has is refused before anything is allocated: a binary
// element takes at least its fixed properties' bytes, an ascii value at least one character.
void checkPlyCounts(const PlyHeader& h, size_t available, const std::string& name) {
  double need = 0.0;
  for (const auto& e : h.elements) {
    size_t each = 0;
    for (const auto& p : e.props) each += h.format == 0 ? 1 : numBytes(p.list ? p.countType : p.type);
    need += static_cast<double>(e.count) * static_cast<double>(each);
  }
  if (need > static_cast<double>(available))
    throw Error(name, "the PLY header's counts need at least " + std::to_string(static_cast<long long>(need)) +
                          " bytes of data, the file has " + std::to_string(available));
}

// The vertex element: x, y, z (required) and nx, ny, nz (where all three are there).
void plyVertices(const PlyElement& e, PlyCursor& c, surface::Mesh& m) {
  int slot[6] = {-1, -1, -1, -1, -1, -1};
  static const char* kNames[] = {"x", "y", "z", "nx", "ny", "nz"};
  for (size_t i = 0; i < e.props.size(); ++i)
    for (int k = 0; k < 6; ++k)
      if (!e.props[i].list && e.props[i].name == kNames[k]) slot[k] = static_cast<int>(i);
  if (slot[0] < 0 || slot[1] < 0 || slot[2] < 0) throw Error(c.name, "PLY vertices have no x, y and z");
  const bool normals = slot[3] >= 0 && slot[4] >= 0 && slot[5] >= 0;
  m.vertices.resize(e.count);
  if (normals) m.normals.resize(e.count);
  std::vector<double> row(e.props.size());
  for (size_t v = 0; v < e.count; ++v) {
    for (size_t i = 0; i < e.props.size(); ++i) {
      const auto& p = e.props[i];
      if (!p.list) {
        row[i] = c.next(p.type);
        continue;
      }
      for (double n = c.next(p.countType); n-- > 0;) c.next(p.type);  // a list on a vertex: skipped
    }
    m.vertices[v] = glm::vec3(row[slot[0]], row[slot[1]], row[slot[2]]);
    if (normals) m.normals[v] = glm::vec3(row[slot[3]], row[slot[4]], row[slot[5]]);
  }
}

// The face element: its vertex_indices (or vertex_index) list as polygons; other properties skipped.
void plyFaces(const PlyElement& e, size_t vertexCount, PlyCursor& c, surface::Mesh& m) {
  std::vector<uint32_t> corners;
  bool found = false;
  for (size_t f = 0; f < e.count; ++f)
    for (const auto& p : e.props) {
      if (!p.list) {
        c.next(p.type);
        continue;
      }
      const double n = c.next(p.countType);
      if (!(n >= 0 && n <= 1e6)) throw Error(c.name, "face " + std::to_string(f) + " has a broken corner count");
      const bool indices = p.name == "vertex_indices" || p.name == "vertex_index";
      found |= indices;
      corners.clear();
      for (int k = 0; k < static_cast<int>(n); ++k) {
        const double v = c.next(p.type);
        if (indices) corners.push_back(cornerIndex(v, vertexCount, f, c.name));
      }
      if (indices) addPolygon(m, corners.data(), corners.size(), f, c.name);
    }
  if (e.count > 0 && !found) throw Error(c.name, "PLY faces have no vertex_indices list");
}

surface::Mesh readPly(ByteView b, const std::string& name) {
  const PlyHeader h = plyHeader(b, name);
  checkPlyCounts(h, b.size() - h.dataStart, name);
  size_t vertexCount = 0;
  for (const auto& e : h.elements)
    if (e.name == "vertex") vertexCount = e.count;
  surface::Mesh m;
  PlyCursor c{b, h.dataStart, h.format, name};
  for (const auto& e : h.elements) {
    if (e.name == "vertex") {
      plyVertices(e, c, m);
    } else if (e.name == "face") {
      plyFaces(e, vertexCount, c, m);
    } else {
      for (size_t i = 0; i < e.count; ++i)  // another element (edges, materials): read past
        for (const auto& p : e.props)
          if (p.list)
            for (double n = c.next(p.countType); n-- > 0;) c.next(p.type);
          else
            c.next(p.type);
    }
  }
  return m;
}

// ---- STL

// Corners welded where their coordinates are equal (-0 taken as 0), in the order first met.
struct Welder {
  surface::Mesh& m;
  std::unordered_map<uint64_t, std::vector<uint32_t>> seen;
  uint32_t add(glm::vec3 p) {
    p += glm::vec3(0.0f);  // -0 + 0 = +0: one key for both zeros
    uint32_t bits[3];
    std::memcpy(bits, &p, sizeof bits);
    const uint64_t key = (uint64_t{bits[0]} * 0x9E3779B97F4A7C15ull) ^ (uint64_t{bits[1]} << 21) ^ bits[2];
    auto& bucket = seen[key];
    for (uint32_t i : bucket)
      if (m.vertices[i] == p) return i;
    bucket.push_back(static_cast<uint32_t>(m.vertices.size()));
    m.vertices.push_back(p);
    return bucket.back();
  }
};

surface::Mesh readStlBinary(ByteView b, size_t count) {
  surface::Mesh m;
  Welder weld{m, {}};
  m.triangles.reserve(count);
  for (size_t t = 0; t < count; ++t) {
    const uint8_t* p = b.data() + 84 + 50 * t + 12;  // past the facet's normal
    std::array<uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, p + 12 * k, sizeof xyz);  // little-endian floats, as the hosts the lab builds on
      tri[static_cast<size_t>(k)] = weld.add({xyz[0], xyz[1], xyz[2]});
    }
    m.triangles.push_back(tri);
  }
  return m;
}

surface::Mesh readStlAscii(ByteView b, const std::string& name) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(b.data()), b.size()));
  surface::Mesh m;
  Welder weld{m, {}};
  std::vector<uint32_t> loop;
  std::string w;
  size_t facets = 0;
  bool ended = false;
  while (in >> w) {
    if (w == "vertex") {
      glm::vec3 p;
      if (!(in >> p.x >> p.y >> p.z)) throw Error(name, "STL vertex " + std::to_string(facets) + " is not 3 numbers");
      loop.push_back(weld.add(p));
    } else if (w == "endloop") {
      addPolygon(m, loop.data(), loop.size(), facets++, name);
      loop.clear();
    } else if (w == "endsolid") {
      ended = true;
      break;
    }
  }
  if (!ended) throw Error(name, "ASCII STL ends without endsolid (truncated?)");
  return m;
}

surface::Mesh readStl(ByteView b, const std::string& name) {
  if (b.size() >= 84) {
    uint32_t count = 0;
    std::memcpy(&count, b.data() + 80, 4);
    if (b.size() == 84 + 50 * size_t{count}) return readStlBinary(b, count);
  }
  // ASCII: "solid" first (binary headers may start so too, but then their size matched above).
  const std::string start(reinterpret_cast<const char*>(b.data()), std::min<size_t>(b.size(), 512));
  const size_t first = start.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && start.compare(first, 5, "solid") == 0) return readStlAscii(b, name);
  if (b.size() < 84) throw Error(name, "not an STL file (shorter than a binary STL's 84-byte header)");
  uint32_t count = 0;
  std::memcpy(&count, b.data() + 80, 4);
  throw Error(name, "binary STL says " + std::to_string(count) + " triangles (" +
                        std::to_string(84 + 50 * size_t{count}) + " bytes), the file has " + std::to_string(b.size()) +
                        " bytes");
}

// ---- OBJ

// An OBJ index (1-based, or negative: from the end of what came so far) as 0-based, checked.
uint32_t objIndex(const std::string& w, size_t count, size_t line, const std::string& name) {
  char* end = nullptr;
  const long long i = std::strtoll(w.c_str(), &end, 10);
  const long long k = i < 0 ? static_cast<long long>(count) + i : i - 1;
  if (w.empty() || *end || i == 0 || k < 0 || k >= static_cast<long long>(count))
    throw Error(name, "line " + std::to_string(line) + ": index '" + w + "' names none of the " +
                          std::to_string(count) + " so far");
  return static_cast<uint32_t>(k);
}

struct ObjState {
  surface::Mesh m;
  std::vector<glm::vec3> vn, sum;  // the file's normals; per vertex the sum of its corners' normals
  size_t faces = 0, withNormals = 0, corners = 0;
};

// An f line's corners (v, v/t, v//n, v/t/n) as a polygon; each corner's normal added to its vertex.
void objFace(std::istringstream& in, ObjState& s, size_t line, const std::string& name) {
  std::vector<uint32_t> poly;
  std::string c;
  while (in >> c) {
    const size_t a = c.find('/'), b = a == std::string::npos ? a : c.find('/', a + 1);
    const uint32_t v = objIndex(c.substr(0, a), s.m.vertices.size(), line, name);
    poly.push_back(v);
    ++s.corners;
    if (b != std::string::npos && b + 1 < c.size()) {
      s.sum.resize(s.m.vertices.size(), glm::vec3(0.0f));
      s.sum[v] += s.vn[objIndex(c.substr(b + 1), s.vn.size(), line, name)];
      ++s.withNormals;
    }
  }
  addPolygon(s.m, poly.data(), poly.size(), s.faces++, name);
}

surface::Mesh readObj(ByteView b, const std::string& name) {
  std::istringstream lines(std::string(reinterpret_cast<const char*>(b.data()), b.size()));
  ObjState s;
  std::string text, key;
  for (size_t line = 1; std::getline(lines, text); ++line) {
    std::istringstream in(text);
    if (!(in >> key) || key[0] == '#') continue;
    if (key == "v" || key == "vn") {
      glm::vec3 p;
      std::string w;
      for (int k = 0; k < 3; ++k) {  // strtof, so that nan and inf read as what they are (and are refused below)
        char* end = nullptr;
        if (!(in >> w) || (p[k] = std::strtof(w.c_str(), &end), *end))
          throw Error(name, "line " + std::to_string(line) + ": " + key + " needs x y z");
      }
      if (key == "v")
        s.m.vertices.push_back(p);  // x y z [w] (and colours): the rest ignored
      else
        s.vn.push_back(p);
    } else if (key == "f") {
      objFace(in, s, line, name);
    }  // vt, g, o, s, usemtl, mtllib, l, p: not geometry of triangles
  }
  if (s.m.vertices.empty()) throw Error(name, "not an OBJ file (no vertex lines 'v x y z')");
  // Normals where every corner has one: each vertex's, the mean direction of its corners' (shared flat-shaded
  // corners average to a smooth normal).
  if (s.corners > 0 && s.withNormals == s.corners) {
    s.sum.resize(s.m.vertices.size(), glm::vec3(0.0f));
    s.m.normals.resize(s.m.vertices.size());
    for (size_t i = 0; i < s.sum.size(); ++i) {
      const float len = glm::length(s.sum[i]);
      s.m.normals[i] = len > 0.0f ? s.sum[i] / len : glm::vec3(0.0f);
    }
  }
  return s.m;
}

// ---- VTP

// A .vtp's file-wide facts: the XML before any appended data, where raw or base64 appended data starts.
struct VtpFile {
  ByteView bytes;
  std::string head;
  formats::VtkBinaryLayout layout;
  size_t appended = std::string::npos;  // the byte after AppendedData's '_'
  bool appendedBase64 = false;
  const std::string& name;
};

Num vtkNum(const std::string& t, const std::string& name) {
  static const std::unordered_map<std::string, Num> kTypes = {
      {"Int8", Num::I8},    {"UInt8", Num::U8},  {"Int16", Num::I16},  {"UInt16", Num::U16},  {"Int32", Num::I32},
      {"UInt32", Num::U32}, {"Int64", Num::I64}, {"UInt64", Num::U64}, {"Float32", Num::F32}, {"Float64", Num::F64}};
  const auto it = kTypes.find(t);
  if (it == kTypes.end()) throw Error(name, "DataArray type '" + t + "' is not one of VTK's");
  return it->second;
}

// The `count` values of the <DataArray> whose tag starts at `at` in f.head, as doubles.
std::vector<double> vtpArray(const VtpFile& f, size_t at, size_t count) {
  size_t tagAt = 0;
  if (at >= f.head.size()) throw Error(f.name, "a <DataArray> the cells or points need is missing");
  const std::string tag = formats::xmlTag(f.head.substr(at), "DataArray", tagAt);
  if (tag.empty()) throw Error(f.name, "a <DataArray> the cells or points need is missing");
  const Num t = vtkNum(formats::xmlAttr(tag, "type"), f.name);
  const std::string format = formats::xmlAttr(tag, "format");
  const size_t open = at + tagAt + tag.size(), close = f.head.find("</DataArray>", open);
  std::vector<double> out(0);
  if (format == "ascii") {
    if (close == std::string::npos) throw Error(f.name, "unterminated ascii <DataArray>");
    if (count > close - open) throw Error(f.name, "ascii <DataArray> is shorter than its count");
    std::istringstream in(f.head.substr(open, close - open));
    out.resize(count);
    for (double& x : out)
      if (!(in >> x)) throw Error(f.name, "ascii <DataArray> has fewer than " + std::to_string(count) + " values");
    return out;
  }
  const size_t want = count * numBytes(t);
  const uint8_t* src = nullptr;
  size_t n = 0;
  bool base64 = true;
  if (format == "binary") {
    if (close == std::string::npos) throw Error(f.name, "unterminated binary <DataArray>");
    src = reinterpret_cast<const uint8_t*>(f.head.data()) + open, n = close - open;
  } else if (format == "appended") {
    if (f.appended == std::string::npos) throw Error(f.name, "format=\"appended\" but no <AppendedData>");
    const std::string off = formats::xmlAttr(tag, "offset");
    const size_t base =
        f.appended + static_cast<size_t>(off.empty() ? 0 : std::max(0, formats::parseInt(off, f.name, "offset")));
    if (base >= f.bytes.size()) throw Error(f.name, "appended data ends before its arrays");
    src = f.bytes.data() + base, n = f.bytes.size() - base, base64 = f.appendedBase64;
  } else {
    throw Error(f.name, "DataArray format '" + format + "' (ascii, binary or appended)");
  }
  // What the bytes at hand could hold (zlib inflates at most about 1032 to 1): larger counts are lies.
  if (static_cast<double>(want) > (f.layout.compressed ? 1032.0 : 1.0) * static_cast<double>(n))
    throw Error(f.name, "a <DataArray> claims more values than the file holds");
  const auto bytes = formats::vtkArrayBytes(src, n, base64, f.layout, want, f.name);
  out.resize(count);
  for (size_t i = 0; i < count; ++i) out[i] = numAt(bytes.data() + i * numBytes(t), t, f.layout.bigEndian);
  return out;
}

// The position in f.head of the <DataArray> named `arrayName` inside section [from, to), or npos.
size_t namedArray(const VtpFile& f, size_t from, size_t to, const std::string& arrayName) {
  for (size_t at = f.head.find("<DataArray", from); at < to; at = f.head.find("<DataArray", at + 1)) {
    size_t t = 0;
    if (formats::xmlAttr(formats::xmlTag(f.head.substr(at), "DataArray", t), "Name") == arrayName) return at;
  }
  return std::string::npos;
}

// The cells of a <Polys> or <Strips> section of `cells` cells (offsets, then connectivity), as triangles.
void vtpCells(const VtpFile& f, size_t section, size_t end, size_t cells, bool strips, uint32_t first, size_t points,
              surface::Mesh& m) {
  const size_t offAt = namedArray(f, section, end, "offsets"), conAt = namedArray(f, section, end, "connectivity");
  if (offAt == std::string::npos || conAt == std::string::npos)
    throw Error(f.name, "a cell section has no offsets and connectivity arrays");
  const auto offsets = vtpArray(f, offAt, cells);
  const double total = cells ? offsets.back() : 0.0;
  if (!(total >= 0 && total <= 1e12)) throw Error(f.name, "the cells' offsets are broken");
  const auto con = vtpArray(f, conAt, static_cast<size_t>(total));
  std::vector<uint32_t> c;
  double prev = 0;
  for (size_t k = 0; k < cells; ++k) {
    if (!(offsets[k] >= prev && offsets[k] <= total)) throw Error(f.name, "the cells' offsets are not increasing");
    c.clear();
    for (auto i = static_cast<size_t>(prev); i < static_cast<size_t>(offsets[k]); ++i)
      c.push_back(first + cornerIndex(con[i], points, k, f.name));
    prev = offsets[k];
    if (!strips) {
      addPolygon(m, c.data(), c.size(), k, f.name);
      continue;
    }
    for (size_t i = 0; i + 2 < c.size(); ++i)  // a strip: every other triangle turned so all face one way
      m.triangles.push_back(i % 2 ? std::array<uint32_t, 3>{c[i + 1], c[i], c[i + 2]}
                                  : std::array<uint32_t, 3>{c[i], c[i + 1], c[i + 2]});
  }
}

// One <Piece> of a .vtp (starting at `at`, ending at `end`): its points, normals, polygons and strips.
void vtpPiece(const VtpFile& f, size_t at, size_t end, surface::Mesh& m) {
  size_t t = 0;
  const std::string piece = formats::xmlTag(f.head.substr(at), "Piece", t);
  auto count = [&](const char* a) {
    const std::string v = formats::xmlAttr(piece, a);
    return v.empty() ? size_t{0} : static_cast<size_t>(std::max(0, formats::parseInt(v, f.name, a)));
  };
  const size_t points = count("NumberOfPoints");
  const auto first = static_cast<uint32_t>(m.vertices.size());
  const size_t pts = f.head.find("<Points", at);
  if (points > 0 && pts >= end) throw Error(f.name, "a <Piece> has no <Points>");
  if (points > 0) {
    const size_t xyzAt = f.head.find("<DataArray", pts);
    if (xyzAt >= std::min(end, f.head.find("</Points>", pts)))
      throw Error(f.name, "the <Points> of a <Piece> have no <DataArray>");
    const auto xyz = vtpArray(f, xyzAt, 3 * points);
    for (size_t i = 0; i < points; ++i) m.vertices.push_back(glm::vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]));
  }
  const size_t pd = f.head.find("<PointData", at);
  if (pd < end) {
    const std::string normals = formats::xmlAttr(formats::xmlTag(f.head.substr(pd), "PointData", t), "Normals");
    const size_t nAt =
        normals.empty() ? std::string::npos : namedArray(f, pd, f.head.find("</PointData>", pd), normals);
    if (nAt != std::string::npos && (first == 0 || !m.normals.empty())) {
      const auto n = vtpArray(f, nAt, 3 * points);
      for (size_t i = 0; i < points; ++i) m.normals.push_back(glm::vec3(n[3 * i], n[3 * i + 1], n[3 * i + 2]));
    }
  }
  for (const bool strips : {false, true}) {
    const char* tag = strips ? "<Strips" : "<Polys";
    const size_t s = f.head.find(tag, at), cells = count(strips ? "NumberOfStrips" : "NumberOfPolys");
    if (cells > 0 && s >= end) throw Error(f.name, std::string("a <Piece> has no ") + (tag + 1) + " section");
    if (cells > 0) vtpCells(f, s, f.head.find(strips ? "</Strips>" : "</Polys>", s), cells, strips, first, points, m);
  }
}

surface::Mesh readVtp(ByteView b, const std::string& name) {
  const char* s = reinterpret_cast<const char*>(b.data());
  const void* app = memmem(s, b.size(), "<AppendedData", 13);
  VtpFile f{b, std::string(s, app ? static_cast<const char*>(app) - s : b.size()), {}, std::string::npos, false, name};
  size_t at = 0;
  const std::string file = formats::xmlTag(f.head, "VTKFile", at);
  if (file.empty() || formats::xmlAttr(file, "type") != "PolyData") throw Error(name, "not a VTK PolyData file");
  const std::string compressor = formats::xmlAttr(file, "compressor");
  if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
    throw Error(name, "compressor " + compressor + " is not supported: save with zlib compression or none");
  f.layout = {formats::xmlAttr(file, "header_type") == "UInt64" ? size_t{8} : size_t{4},
              formats::xmlAttr(file, "byte_order") == "BigEndian", !compressor.empty()};
  if (app) {
    const std::string appTag(static_cast<const char*>(app), std::min<size_t>(200, b.size() - f.head.size()));
    f.appendedBase64 = formats::xmlAttr(appTag, "encoding") == "base64";
    const void* underscore = std::memchr(app, '_', b.size() - f.head.size());
    if (underscore) f.appended = static_cast<const char*>(underscore) - s + 1;
  }
  surface::Mesh m;
  for (size_t p = f.head.find("<Piece"); p != std::string::npos; p = f.head.find("<Piece", p + 1)) {
    const size_t end = f.head.find("</Piece>", p);
    vtpPiece(f, p, end == std::string::npos ? f.head.size() : end, m);
  }
  if (m.normals.size() != m.vertices.size()) m.normals.clear();  // only some pieces had normals
  return m;
}
}  // namespace

surface::Mesh readMesh(const std::string& path) {
  const std::string e = detail::extensionOf(path);
  if (!isMeshFile(path)) throw Error(path, "read a mesh from .ply, .stl, .obj or .vtp");
  const formats::MappedFile file(path);
  const ByteView b = file.view();
  if (b.empty()) throw Error(path, "the file is empty");
  surface::Mesh m = e == ".ply"   ? readPly(b, path)
                    : e == ".stl" ? readStl(b, path)
                    : e == ".obj" ? readObj(b, path)
                                  : readVtp(b, path);
  for (const auto& p : m.vertices)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(path, "a vertex is not finite (NaN or infinite coordinates)");
  return m;
}

}  // namespace vislab::io
