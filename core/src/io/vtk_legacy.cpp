// Legacy VTK files (.vtk, "# vtk DataFile Version N.M"): a title line, ASCII or BINARY (big-endian), then
// DATASET STRUCTURED_POINTS (DIMENSIONS, ORIGIN, SPACING or ASPECT_RATIO) or RECTILINEAR_GRID (DIMENSIONS and
// X_ / Y_ / Z_COORDINATES) and POINT_DATA with SCALARS and FIELD arrays. The first scalar array is read unless
// one is named; uniform rectilinear coordinates become a spacing, others are resampled (linearly, per axis) onto
// a uniform grid at the axis's finest spacing, with a warning. Keywords are case-insensitive, as in VTK's reader.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "formats.h"
#include "vislab/util/error.h"

namespace vislab::io::formats {

namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// VTK's type names; 64-bit integers and bits have no voxel type here.
VoxelType legacyType(const std::string& t, const std::string& name) {
  const std::string u = upper(t);
  if (u == "UNSIGNED_CHAR") return VoxelType::U8;
  if (u == "CHAR" || u == "SIGNED_CHAR") return VoxelType::I8;
  if (u == "SHORT") return VoxelType::I16;
  if (u == "UNSIGNED_SHORT") return VoxelType::U16;
  if (u == "INT") return VoxelType::I32;
  if (u == "UNSIGNED_INT") return VoxelType::U32;
  if (u == "FLOAT") return VoxelType::F32;
  if (u == "DOUBLE") return VoxelType::F64;
  throw Error(name, "unsupported VTK data type '" + t +
                        "' (unsigned_char, char, short, unsigned_short, int, unsigned_int, float or double)");
}

// Reads words, lines and binary blocks from the file in order.
class Cursor {
 public:
  Cursor(ByteView b, const std::string& name) : b_(b), name_(name) {}
  bool atEnd() {
    skipSpace();
    return pos_ >= b_.size();
  }
  std::string word() {
    skipSpace();
    if (pos_ >= b_.size()) throw Error(name_, "unexpected end of file");
    const size_t start = pos_;
    while (pos_ < b_.size() && !std::isspace(b_[pos_])) ++pos_;
    return std::string(b_.begin() + start, b_.begin() + pos_);
  }
  long count(const std::string& what) {
    const std::string w = word();
    char* end = nullptr;
    const long n = std::strtol(w.c_str(), &end, 10);
    if (end == w.c_str() || *end || n < 0) throw Error(name_, what + " '" + w + "' is not a count");
    return n;
  }
  double number(const std::string& what) {
    const std::string w = word();
    char* end = nullptr;
    const double x = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end) throw Error(name_, what + ": '" + w + "' is not a number");
    return x;
  }
  std::string line() {  // the rest of the current line
    const size_t start = pos_;
    while (pos_ < b_.size() && b_[pos_] != '\n') ++pos_;
    std::string s(b_.begin() + start, b_.begin() + pos_);
    if (pos_ < b_.size()) ++pos_;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return s;
  }
  // Binary data starts after the newline that ends the keyword line.
  size_t binaryStart() {
    while (pos_ < b_.size() && b_[pos_] != '\n') ++pos_;
    if (pos_ < b_.size()) ++pos_;
    return pos_;
  }
  void skipBytes(size_t n) {
    if (n > b_.size() - std::min(pos_, b_.size())) throw Error(name_, "truncated binary data");
    pos_ += n;
  }
  size_t pos() const { return pos_; }

 private:
  void skipSpace() {
    while (pos_ < b_.size() && std::isspace(b_[pos_])) ++pos_;
  }
  ByteView b_;
  const std::string& name_;
  size_t pos_ = 0;
};

struct Header {
  bool binary = false;
  glm::ivec3 dims{0};
  glm::dvec3 origin{0.0}, spacing{1.0};
  std::vector<double> coords[3];  // RECTILINEAR_GRID
  bool rectilinear = false;
};

// Values of an array: `n` of type t, ASCII words or big-endian binary, as doubles (coordinates, small arrays).
std::vector<double> readDoubles(Cursor& c, const Header& h, size_t n, VoxelType t, ByteView bytes,
                                const std::string& name) {
  std::vector<double> out(n);
  if (!h.binary) {
    for (size_t i = 0; i < n; ++i) out[i] = c.number("coordinate");
    return out;
  }
  const size_t at = c.binaryStart(), size = n * voxelTypeSize(t);
  c.skipBytes(size);
  std::vector<float> f(n);
  detail::decodeVoxels(bytes.data() + at, n, t, true, f.data(), nullptr, name);
  for (size_t i = 0; i < n; ++i) out[i] = f[i];
  return out;
}

// Skips the values of an array that is not read.
void skipValues(Cursor& c, const Header& h, size_t n, size_t typeSize) {
  if (!h.binary) {
    for (size_t i = 0; i < n; ++i) c.word();
    return;
  }
  c.binaryStart();
  c.skipBytes(n * typeSize);
}

// Reads `count` voxels of type t into v (ASCII or binary).
void readVoxels(Cursor& c, const Header& h, ByteView bytes, size_t count, VoxelType t, volume::Volume& v,
                LoadProgress* p, const std::string& name) {
  if (h.binary) {
    const size_t at = c.binaryStart();
    c.skipBytes(count * voxelTypeSize(t));
    decodeAt(bytes, at, count, t, true, v, p, name);
    return;
  }
  detail::requireVoxelMemory(v.dims, 0, p, name);
  v.data.resize(count);
  for (size_t i = 0; i < count; ++i) {
    if (p && (i & 0xfffff) == 0) {
      if (p->cancel) throw Error(name, "cancelled");
      p->fraction = 0.5f + 0.5f * static_cast<float>(i) / static_cast<float>(count);
    }
    v.data[i] = static_cast<float>(c.number("ascii data"));
  }
  v.type = voxelTypeName(t);
  volume::updateRange(v);
}

// A one-component COLOR_SCALARS array as uint8 voxels: bytes as they are in a binary file; in an ASCII one, floats
// in [0, 1] scaled by 255 and rounded (what VTK's writer divided them by).
void readColorScalars(Cursor& c, const Header& h, ByteView bytes, size_t count, volume::Volume& v, LoadProgress* p,
                      const std::string& name) {
  if (h.binary) return readVoxels(c, h, bytes, count, VoxelType::U8, v, p, name);
  detail::requireVoxelMemory(v.dims, 0, p, name);
  v.data.resize(count);
  for (size_t i = 0; i < count; ++i)
    v.data[i] = static_cast<float>(std::clamp(std::lround(c.number("COLOR_SCALARS") * 255.0), 0l, 255l));
  v.type = "uint8";
  volume::updateRange(v);
}

// The uniform spacing of coordinates, or 0 when they are not uniform. Steps equal within a relative 1e-3 are
// uniform: coordinates printed with six significant digits (960700 +- 100) are a uniform grid, not resampled.
double uniformStep(const std::vector<double>& x) {
  if (x.size() < 2) return 1.0;
  const double step = (x.back() - x.front()) / static_cast<double>(x.size() - 1);
  if (!(step > 0)) return 0.0;
  for (size_t i = 1; i < x.size(); ++i)
    if (std::fabs(x[i] - x[i - 1] - step) > 1e-3 * step) return 0.0;
  return step;
}

// Resamples v (on the rectilinear coordinates) onto a uniform grid with the finest step of each non-uniform
// axis, linearly along each axis in turn (separable, as trilinear interpolation on a rectilinear grid).
void resampleRectilinear(volume::Volume& v, const std::vector<double> (&coords)[3], const std::string& name) {
  glm::dvec3 spacing(1.0), origin(0.0);
  for (int a = 0; a < 3; ++a) {
    const auto& x = coords[a];
    origin[a] = x.empty() ? 0.0 : x.front();
    double step = uniformStep(x);
    const bool uniform = step > 0;
    if (!uniform) {
      step = 1e300;
      for (size_t i = 1; i < x.size(); ++i) {
        const double d = x[i] - x[i - 1];
        if (!(d > 0)) throw Error(name, "rectilinear coordinates must increase");
        step = std::min(step, d);
      }
    }
    spacing[a] = step;
    if (uniform) continue;
    const int n = static_cast<int>(std::floor((x.back() - x.front()) / step + 1e-6)) + 1;
    glm::ivec3 dims = v.dims;
    dims[a] = n;
    detail::checkedVoxelCount(dims, name);
    detail::requireVoxelMemory(dims, v.voxelCount() * sizeof(float), nullptr, name);  // beside the read grid
    volume::Volume out;
    out.dims = dims;
    out.data.resize(out.voxelCount());
    std::vector<int> seg(n);
    std::vector<double> frac(n);
    for (int i = 0, k = 0; i < n; ++i) {
      const double pos = x.front() + i * step;
      while (k + 2 < static_cast<int>(x.size()) && x[k + 1] < pos) ++k;
      seg[i] = k;
      frac[i] = std::clamp((pos - x[k]) / (x[k + 1] - x[k]), 0.0, 1.0);
    }
    for (int z = 0; z < dims.z; ++z)
      for (int y = 0; y < dims.y; ++y)
        for (int xx = 0; xx < dims.x; ++xx) {
          glm::ivec3 q(xx, y, z);
          const int i = q[a];
          q[a] = seg[i];
          glm::ivec3 r = q;
          r[a] += 1;
          out.set(xx, y, z) = static_cast<float>((1 - frac[i]) * v.at(q.x, q.y, q.z) + frac[i] * v.at(r.x, r.y, r.z));
        }
    v.data = std::move(out.data);
    v.native = std::monostate{};
    v.dims = dims;
    v.warnings.push_back(std::string("non-uniform ") + "XYZ"[a] + "_COORDINATES: resampled from " +
                         std::to_string(x.size()) + " to " + std::to_string(n) + " samples at the finest spacing " +
                         std::to_string(step));
  }
  v.geometry = volume::geometryFrom(spacing, glm::dmat3(1.0), origin, false, name);
  volume::updateRange(v);
}

void readGeometry(Cursor& c, Header& h, ByteView bytes, const std::string& name, std::string& keyword) {
  for (;;) {
    keyword = upper(c.word());
    if (keyword == "DIMENSIONS") {
      for (int i = 0; i < 3; ++i) h.dims[i] = static_cast<int>(std::min<long>(c.count("DIMENSIONS"), 1l << 30));
    } else if (keyword == "ORIGIN") {
      for (int i = 0; i < 3; ++i) h.origin[i] = c.number("ORIGIN");
    } else if (keyword == "SPACING" || keyword == "ASPECT_RATIO") {
      for (int i = 0; i < 3; ++i) h.spacing[i] = c.number(keyword);
    } else if (keyword == "X_COORDINATES" || keyword == "Y_COORDINATES" || keyword == "Z_COORDINATES") {
      const int a = keyword[0] - 'X';
      const long n = c.count(keyword);
      const VoxelType t = legacyType(c.word(), name);
      if (n != h.dims[a])
        throw Error(
            name, keyword + " lists " + std::to_string(n) + " values for a dimension of " + std::to_string(h.dims[a]));
      h.coords[a] = readDoubles(c, h, static_cast<size_t>(n), t, bytes, name);
    } else if (keyword == "FIELD") {  // field data of the data set (e.g. TIME): skipped
      c.word();
      const long arrays = c.count("FIELD");
      for (long i = 0; i < arrays; ++i) {
        c.word();
        const long comps = c.count("components"), tuples = c.count("tuples");
        const std::string type = c.word();
        skipValues(c, h, static_cast<size_t>(comps) * tuples, voxelTypeSize(legacyType(type, name)));
      }
    } else {
      return;  // POINT_DATA, CELL_DATA or something else
    }
  }
}

}  // namespace

namespace {
// The header up to the geometry's keywords: the magic, the title, ASCII or BINARY and the dataset kind.
Header readHeader(Cursor& c, const std::string& name) {
  const std::string magic = c.line();
  if (magic.rfind("# vtk DataFile", 0) != 0) throw Error(name, "not a legacy VTK file (no '# vtk DataFile' line)");
  c.line();  // title
  Header h;
  const std::string mode = upper(c.word());
  if (mode != "ASCII" && mode != "BINARY")
    throw Error(name, "the third line must be ASCII or BINARY, not '" + mode + "'");
  h.binary = mode == "BINARY";
  if (upper(c.word()) != "DATASET") throw Error(name, "no DATASET line");
  const std::string kind = upper(c.word());
  if (kind == "STRUCTURED_GRID")
    throw Error(name,
                "STRUCTURED_GRID (curvilinear points) cannot be a volume; resample it to image data in "
                "ParaView (Resample To Image) and save as .vti or STRUCTURED_POINTS");
  if (kind != "STRUCTURED_POINTS" && kind != "RECTILINEAR_GRID")
    throw Error(name, "DATASET " + kind + " is not a volume (STRUCTURED_POINTS or RECTILINEAR_GRID)");
  h.rectilinear = kind == "RECTILINEAR_GRID";
  return h;
}

// The attribute sections after the geometry: SCALARS name type [components] + LOOKUP_TABLE, FIELD name n + (name
// components tuples type), COLOR_SCALARS; the first scalar point array (or the one asked for) is read into v.
struct ArrayScan {
  Cursor& c;
  const Header& h;
  ByteView bytes;
  size_t count;
  const std::string& arrayName;
  volume::Volume& v;
  LoadProgress* p;
  const std::string& name;
  std::vector<std::string> names;                         // the scalar point arrays seen
  std::vector<std::pair<std::string, long>> colorArrays;  // COLOR_SCALARS of several components, for the error
  bool found = false, pointData = false;

  bool wanted(const std::string& arr) const { return !found && (arrayName.empty() || arrayName == arr); }
  void take(const std::string& arr) {
    v.arrayName = arr;
    found = true;
  }
  void dataSection(const std::string& keyword) {
    const long n = c.count(keyword);
    pointData = keyword == "POINT_DATA";
    if (pointData && static_cast<size_t>(n) != count)
      throw Error(name, "POINT_DATA " + std::to_string(n) + " does not match DIMENSIONS (" + std::to_string(count) +
                            " points)");
  }
  void scalars() {
    const std::string arr = c.word();
    const VoxelType t = legacyType(c.word(), name);
    std::istringstream in(c.line());  // optional component count
    int comps = 1;
    in >> comps;
    if (upper(c.word()) != "LOOKUP_TABLE") throw Error(name, "SCALARS " + arr + " has no LOOKUP_TABLE line");
    c.word();
    if (pointData && comps == 1) names.push_back(arr);
    if (pointData && comps == 1 && wanted(arr)) {
      readVoxels(c, h, bytes, count, t, v, p, name);
      return take(arr);
    }
    if (!arrayName.empty() && arrayName == arr && comps != 1)
      throw Error(name, "array '" + arr + "' has " + std::to_string(comps) + " components; pick a scalar one");
    skipValues(c, h, static_cast<size_t>(comps) * (pointData ? count : 0), voxelTypeSize(t));
  }
  void field() {
    c.word();
    const long arrays = c.count("FIELD");
    for (long i = 0; i < arrays; ++i) {
      const std::string arr = c.word();
      const long comps = c.count("components"), tuples = c.count("tuples");
      const VoxelType t = legacyType(c.word(), name);
      const bool scalar = pointData && comps == 1 && static_cast<size_t>(tuples) == count;
      if (scalar) names.push_back(arr);
      if (scalar && wanted(arr)) {
        readVoxels(c, h, bytes, count, t, v, p, name);
        take(arr);
      } else {
        skipValues(c, h, static_cast<size_t>(comps) * tuples, voxelTypeSize(t));
      }
    }
  }
  void colorScalars() {  // bytes in binary files, floats in [0, 1] in ASCII ones (VTK's writer)
    const std::string arr = c.word();
    const long comps = c.count("COLOR_SCALARS");
    const bool scalar = pointData && comps == 1;
    if (scalar) names.push_back(arr);
    if (scalar && wanted(arr)) {
      readColorScalars(c, h, bytes, count, v, p, name);
      return take(arr);
    }
    if (pointData && comps != 1) colorArrays.push_back({arr, comps});
    skipValues(c, h, static_cast<size_t>(comps) * (pointData ? count : 0), h.binary ? 1 : 4);
  }
  void otherAttribute(const std::string& keyword) {  // VECTORS, NORMALS, TENSORS, TEXTURE_COORDINATES: skipped
    c.word();
    size_t comps = keyword == "TENSORS" ? 9 : 3;
    if (keyword == "TEXTURE_COORDINATES") comps = static_cast<size_t>(c.count(keyword));
    const size_t typeSize = voxelTypeSize(legacyType(c.word(), name));
    skipValues(c, h, comps * (pointData ? count : 0), typeSize);
  }
  void section(const std::string& keyword) {
    if (keyword == "POINT_DATA" || keyword == "CELL_DATA") {
      dataSection(keyword);
    } else if (keyword == "SCALARS") {
      scalars();
    } else if (keyword == "FIELD") {
      field();
    } else if (keyword == "COLOR_SCALARS") {
      colorScalars();
    } else if (keyword == "VECTORS" || keyword == "NORMALS" || keyword == "TENSORS" ||
               keyword == "TEXTURE_COORDINATES") {
      otherAttribute(keyword);
    } else if (keyword == "METADATA") {  // version 5 metadata blocks: up to the next blank line
      c.line();
      while (!c.atEnd() && !c.line().empty()) {
      }
    } else {
      throw Error(name, "unexpected keyword '" + keyword + "'");
    }
  }
  // After the last section: the array asked for was found, or what the file has instead.
  void requireFound() const {
    for (const auto& [arr, comps] : colorArrays)
      if (!found && (arrayName.empty() || arrayName == arr))
        throw Error(name, "COLOR_SCALARS '" + arr + "' has " + std::to_string(comps) +
                              " components (colours); a volume needs one: save a single-component array");
    if (found) return;
    if (arrayName.empty()) throw Error(name, "no scalar point array");
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw Error(name,
                "no scalar point array '" + arrayName + "' (the file has: " + (list.empty() ? "none" : list) + ")");
  }
};
}  // namespace

volume::Volume readVtkLegacy(ByteView bytes, const std::string& name, const std::string& arrayName, LoadProgress* p) {
  Cursor c(bytes, name);
  Header h = readHeader(c, name);
  std::string keyword;
  readGeometry(c, h, bytes, name, keyword);
  volume::Volume v;
  v.dims = h.dims;
  ArrayScan scan{c, h, bytes, detail::checkedVoxelCount(h.dims, name), arrayName, v, p, name};
  for (;;) {
    scan.section(keyword);
    if (c.atEnd()) break;
    keyword = upper(c.word());
  }
  v.arrays = scan.names;
  scan.requireFound();
  if (h.rectilinear) {
    for (int a = 0; a < 3; ++a)
      if (h.coords[a].size() != static_cast<size_t>(h.dims[a])) throw Error(name, "missing coordinates of an axis");
    resampleRectilinear(v, h.coords, name);
  } else {
    v.geometry = volume::geometryFrom(h.spacing, glm::dmat3(1.0), h.origin, false, name);
  }
  return v;
}

std::vector<uint8_t> writeVtkLegacy(const volume::Volume& v) {
  const volume::Geometry& g = v.geometry;
  std::ostringstream h;
  h.precision(9);
  h << "# vtk DataFile Version 3.0\nwritten by vislab\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS " << v.dims.x
    << " " << v.dims.y << " " << v.dims.z << "\nORIGIN " << g.origin.x << " " << g.origin.y << " " << g.origin.z
    << "\nSPACING " << g.spacing.x << " " << g.spacing.y << " " << g.spacing.z << "\nPOINT_DATA " << v.voxelCount()
    << "\nSCALARS " << (v.arrayName.empty() ? "values" : v.arrayName) << " float 1\nLOOKUP_TABLE default\n";
  const std::string text = h.str();
  std::vector<uint8_t> out(text.begin(), text.end());
  out.reserve(out.size() + v.data.size() * 4 + 1);
  for (float x : v.data) {  // big-endian, as the legacy format stores binary data
    uint32_t u;
    std::memcpy(&u, &x, 4);
    for (int k = 3; k >= 0; --k) out.push_back(static_cast<uint8_t>(u >> (8 * k)));
  }
  out.push_back('\n');
  return out;
}

}  // namespace vislab::io::formats
