// NRRD (teem): "NRRD000X" magic, "field: value" lines, a blank line, then the data (attached), or a
// detached .nhdr naming its "data file". Encodings raw and gzip. Geometry: `space` (RAS, LPS or LAS, turned
// into RAS; `space dimension: 3` for a frame without anatomy), `space directions` (one vector per axis, spacing
// included) and `space origin`; or `spacings` alone.
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "formats.h"
#include "vislab/io/npy.h"
#include "vislab/util/error.h"

namespace vislab::io::formats {

namespace {
VoxelType nrrdType(const std::string& t, const std::string& name) {
  if (t == "uchar" || t == "unsigned char" || t == "uint8" || t == "uint8_t") return VoxelType::U8;
  if (t == "signed char" || t == "char" || t == "int8" || t == "int8_t") return VoxelType::I8;
  if (t == "short" || t == "short int" || t == "signed short" || t == "int16" || t == "int16_t") return VoxelType::I16;
  if (t == "ushort" || t == "unsigned short" || t == "unsigned short int" || t == "uint16" || t == "uint16_t")
    return VoxelType::U16;
  if (t == "int" || t == "signed int" || t == "int32" || t == "int32_t") return VoxelType::I32;
  if (t == "uint" || t == "unsigned int" || t == "uint32" || t == "uint32_t") return VoxelType::U32;
  if (t == "float") return VoxelType::F32;
  if (t == "double") return VoxelType::F64;
  throw Error(name, "unsupported NRRD type '" + t + "'");
}
// "(a,b,c)" as a vector.
glm::dvec3 nrrdVector(const std::string& text, const std::string& name, const std::string& what) {
  std::string t = trim(text);
  if (t.size() < 2 || t.front() != '(' || t.back() != ')')
    throw Error(name, "'" + what + "' vector '" + text + "' is not (x,y,z)");
  for (char& ch : t)
    if (ch == ',' || ch == '(' || ch == ')') ch = ' ';
  const auto w = splitWords(t);
  if (w.size() != 3) throw Error(name, "'" + what + "' vector '" + text + "' does not have 3 components");
  return {parseFloat(w[0], name, what), parseFloat(w[1], name, what), parseFloat(w[2], name, what)};
}
// The vectors of a "space directions" or "space origin" value: "(..) (..) (..)".
std::vector<glm::dvec3> nrrdVectors(const std::string& text, const std::string& name, const std::string& what) {
  std::vector<glm::dvec3> out;
  size_t at = 0;
  while ((at = text.find('(', at)) != std::string::npos) {
    const size_t end = text.find(')', at);
    if (end == std::string::npos) throw Error(name, "'" + what + "' has an unclosed '('");
    out.push_back(nrrdVector(text.substr(at, end - at + 1), name, what));
    at = end + 1;
  }
  return out;
}
// The NRRD geometry fields as a RAS (or plain) geometry.
volume::Geometry nrrdGeometry(std::map<std::string, std::string>& kv, const std::string& path) {
  volume::Geometry g;
  if (!kv.count("space directions")) {
    if (kv.count("spacings")) {
      const auto s = splitWords(kv["spacings"]);
      if (s.size() == 3 || s.size() == 4)  // a 4D file's fourth is its time step
        for (int i = 0; i < 3; ++i) {
          const double x = parseFloat(s[i], path, "spacings");
          g.spacing[i] = std::isfinite(x) && x > 0 ? x : 1.0;
        }
    }
    return g;
  }
  const std::string space = kv.count("space") ? kv["space"] : "";
  bool lps = false, las = false, anatomical = true;
  if (space == "right-anterior-superior" || space == "RAS")
    ;
  else if (space == "left-posterior-superior" || space == "LPS")
    lps = true;
  else if (space == "left-anterior-superior" || space == "LAS")
    las = true;
  else if (space.empty() && kv.count("space dimension") && trim(kv["space dimension"]) == "3")
    anatomical = false;
  else
    throw Error(path, "NRRD space '" + space + "' is not supported (RAS, LPS, LAS or 'space dimension: 3')");
  const auto dirs = nrrdVectors(kv["space directions"], path, "space directions");
  if (dirs.size() != 3) throw Error(path, "'space directions' must give 3 vectors");
  glm::dmat4 a(1.0);
  for (int i = 0; i < 3; ++i) a[i] = glm::dvec4(dirs[i], 0.0);
  if (kv.count("space origin")) a[3] = glm::dvec4(nrrdVector(kv["space origin"], path, "space origin"), 1.0);
  g = volume::geometryFromAffine(a, anatomical, path);
  if (lps) g = volume::flipLpsRas(g);
  if (las) {  // LAS to RAS: only x changes sign
    for (int c = 0; c < 3; ++c) g.direction[c].x *= -1.0;
    g.origin.x *= -1.0;
  }
  return g;
}
// The byte order: multi-byte voxels need the 'endian' field (the format requires it); bytes have none.
bool nrrdBigEndian(std::map<std::string, std::string>& kv, VoxelType t, const std::string& path) {
  if (voxelTypeSize(t) == 1) return false;
  if (!kv.count("endian"))
    throw Error(path, "NRRD header has no 'endian' field, which " + std::to_string(voxelTypeSize(t)) +
                          "-byte voxels need (add 'endian: little' or 'endian: big')");
  const std::string e = kv["endian"];
  if (e != "little" && e != "big") throw Error(path, "'endian: " + e + "' is neither little nor big");
  return e == "big";
}

// The offset after `lines` more lines of the data from offset ("line skip" counts lines of the file as stored,
// before any decompression).
size_t skipLines(ByteView src, size_t offset, int lines, const std::string& path) {
  if (lines < 0) throw Error(path, "'line skip' must be at least 0");
  for (int i = 0; i < lines; ++i) {
    while (offset < src.size() && src[offset] != '\n') ++offset;
    if (offset >= src.size())
      throw Error(path, "'line skip: " + std::to_string(lines) + "' skips past the end of the data (" +
                            std::to_string(i) + " lines)");
    ++offset;
  }
  return offset;
}
}  // namespace

std::string nrrdHeader(const volume::Volume& v, const std::string& dataFile) {
  std::ostringstream h;
  h.precision(9);
  const volume::Geometry& g = v.geometry;
  const glm::dmat4 a = g.indexToWorld();
  h << "NRRD0004\n# written by vislab\ntype: float\ndimension: 3\n"
    << (g.anatomical ? "space: right-anterior-superior\n" : "space dimension: 3\n") << "sizes: " << v.dims.x << " "
    << v.dims.y << " " << v.dims.z << "\nspace directions:";
  for (int c = 0; c < 3; ++c) h << " (" << a[c].x << "," << a[c].y << "," << a[c].z << ")";
  h << "\nspace origin: (" << g.origin.x << "," << g.origin.y << "," << g.origin.z
    << ")\nendian: little\nencoding: raw\n";
  if (!dataFile.empty()) h << "data file: " << dataFile << "\n";
  return h.str();
}

namespace {
struct NrrdHeader {
  std::map<std::string, std::string> kv;
  size_t dataStart = 0;
};
// Header: lines up to the first empty line (or the end for a detached header).
NrrdHeader parseHeader(ByteView bytes, const std::string& path) {
  if (bytes.size() < 8 || std::string(bytes.begin(), bytes.begin() + 4) != "NRRD")
    throw Error(path, "not a NRRD file (no NRRD magic)");
  size_t pos = 0;
  NrrdHeader h;
  h.dataStart = bytes.size();
  bool first = true;
  while (pos < bytes.size()) {
    size_t nl = pos;
    while (nl < bytes.size() && bytes[nl] != '\n') ++nl;
    std::string line(bytes.begin() + pos, bytes.begin() + nl);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = nl + 1;
    if (first) {
      first = false;
      continue;
    }
    if (line.empty()) {
      h.dataStart = pos;
      break;
    }
    if (line[0] == '#') continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = trim(line.substr(0, colon)), value = line.substr(colon + 1);
    if (!value.empty() && value[0] == '=') continue;  // key:=value pairs
    h.kv[key] = trim(value);
  }
  return h;
}

// The volumes of a header: 1 for a 3D file, the fourth size of a 4D one whose fourth axis is not spatial (kinds
// time, list or domain); anything else is refused.
int volumeCount(std::map<std::string, std::string>& kv, const std::string& path) {
  if (!kv.count("dimension")) throw Error(path, "NRRD header has no 'dimension' field");
  const long long d = parseInt(kv["dimension"], path, "dimension");
  if (d == 3) return 1;
  if (d != 4)
    throw Error(path, "only 3D NRRD volumes and 4D ones in time are supported (dimension " + std::to_string(d) + ")");
  const auto sizes = splitWords(kv.count("sizes") ? kv["sizes"] : "");
  if (sizes.size() != 4) throw Error(path, "sizes must list 4 numbers");
  if (kv.count("kinds")) {
    const auto kinds = splitWords(kv["kinds"]);
    const auto spatial = [](const std::string& k) { return k == "domain" || k == "space" || k == "???"; };
    const bool timeLast = kinds.size() == 4 && spatial(kinds[0]) && spatial(kinds[1]) && spatial(kinds[2]) &&
                          (kinds[3] == "time" || kinds[3] == "list" || kinds[3] == "domain" || kinds[3] == "???");
    if (!timeLast)
      throw Error(path,
                  "kinds '" + kv["kinds"] +
                      "': only volumes in time are read (three space axes, then one of kind time, list or domain)");
  }
  const long long n = parseInt(sizes[3], path, "sizes");
  if (n < 1 || n > 100000) throw Error(path, "the fourth size must be 1 to 100000, not " + sizes[3]);
  return static_cast<int>(n);
}
// The fourth word of a per-axis field, "" without one.
std::string fourth(std::map<std::string, std::string>& kv, const char* key) {
  if (!kv.count(key)) return "";
  auto w = splitWords(kv[key]);
  return w.size() == 4 ? w[3] : "";
}
}  // namespace

SeriesTimes nrrdTimes(ByteView bytes, const std::string& path) {
  NrrdHeader h = parseHeader(bytes, path);
  SeriesTimes t;
  t.count = volumeCount(h.kv, path);
  const std::string min = fourth(h.kv, "axis mins"), step = fourth(h.kv, "spacings");
  std::string unit = fourth(h.kv, "units");
  unit.erase(std::remove(unit.begin(), unit.end(), '"'), unit.end());
  const double m = min.empty() ? 0.0 : std::strtod(min.c_str(), nullptr),
               s = step.empty() ? 1.0 : std::strtod(step.c_str(), nullptr);
  t.offset = std::isfinite(m) ? m : 0.0;
  t.step = std::isfinite(s) && s > 0 ? s : 1.0;
  t.unit = unit == "???" ? "" : unit;
  return t;
}

volume::Volume readNrrd(ByteView bytes, const std::string& path, LoadProgress* p, std::optional<int> frame) {
  NrrdHeader header = parseHeader(bytes, path);
  auto& kv = header.kv;
  const size_t dataStart = header.dataStart;
  auto need = [&](const char* key) -> const std::string& {
    auto it = kv.find(key);
    if (it == kv.end()) throw Error(path, std::string("NRRD header has no '") + key + "' field");
    return it->second;
  };
  const int volumes = volumeCount(kv, path);
  if (frame && (*frame < 0 || *frame >= volumes))
    throw Error(path, "no volume " + std::to_string(*frame) + ": the file has " + std::to_string(volumes));
  const VoxelType t = nrrdType(need("type"), path);
  const auto sizes = splitWords(need("sizes"));
  if (sizes.size() != (volumes > 1 || kv["dimension"] == "4" ? 4u : 3u))
    throw Error(path, "sizes must list " + kv["dimension"] + " numbers");
  volume::Volume v;
  if (!frame && volumes > 1)
    v.warnings.push_back("a 4D NRRD of " + std::to_string(volumes) +
                         " volumes: the first is read (`vislab info` lists its time steps, --frame K reads another)");
  v.dims = {parseInt(sizes[0], path, "sizes"), parseInt(sizes[1], path, "sizes"), parseInt(sizes[2], path, "sizes")};
  const size_t count = detail::checkedVoxelCount(v.dims, path);
  v.geometry = nrrdGeometry(kv, path);
  const bool big = nrrdBigEndian(kv, t, path);
  const std::string enc = kv.count("encoding") ? kv["encoding"] : "raw";
  std::optional<MappedFile> external;
  ByteView src = bytes;
  size_t offset = dataStart;
  std::string dataFile = kv.count("data file") ? kv["data file"] : kv.count("datafile") ? kv["datafile"] : "";
  if (!dataFile.empty()) {
    external.emplace(siblingPath(path, dataFile));
    src = external->view();
    offset = 0;
  } else if (dataStart >= bytes.size() && count > 0) {
    throw Error(path, "no data after the header (and no 'data file')");
  }
  if (kv.count("line skip")) offset = skipLines(src, offset, parseInt(kv["line skip"], path, "line skip"), path);
  const long long skip = kv.count("byte skip") ? parseInt(kv["byte skip"], path, "byte skip") : 0;
  if (skip < -1)
    throw Error(path, "'byte skip' must be -1 (the data end the file) or at least 0, not " + kv["byte skip"]);
  // Volume k of a 4D file: k volumes into the data (x, y, z, then t, fastest first); the later ones after it.
  const size_t frameBytes = count * voxelTypeSize(t), k = static_cast<size_t>(frame.value_or(0));
  const size_t before = k * frameBytes, after = (static_cast<size_t>(volumes) - 1 - k) * frameBytes;
  if (enc == "raw") {
    const size_t need = frameBytes * static_cast<size_t>(volumes);
    if (skip == -1 && need > src.size() - std::min(offset, src.size()))
      throw Error(path, "truncated data: 'byte skip: -1' takes the last " + std::to_string(need) +
                            " bytes, the file has " + std::to_string(src.size() - std::min(offset, src.size())));
    decodeAt(src, (skip == -1 ? src.size() - need : offset + static_cast<size_t>(skip)) + before, count, t, big, v, p,
             path);
  } else if (enc == "gzip" || enc == "gz") {
    if (skip == -1 && volumes > 1) throw Error(path, "'byte skip: -1' with gzip is read for 3D files only");
    inflateAt(src, offset, count, t, big, v, p, path, skip == -1 ? -1 : skip + static_cast<long long>(before),
              after);  // the skip counts decompressed bytes
  } else {
    throw Error(path, "unsupported NRRD encoding '" + enc + "' (raw or gzip)");
  }
  return v;
}

std::vector<uint8_t> writeNrrd(const volume::Volume& v) {
  const std::string text = nrrdHeader(v, "") + "\n";
  std::vector<uint8_t> out(text.begin(), text.end());
  appendFloats(out, v.data.data(), v.data.size());
  return out;
}

}  // namespace vislab::io::formats
