// NRRD (teem): "NRRD000X" magic, "field: value" lines, a blank line, then the data (attached), or a
// detached .nhdr naming its "data file". Encodings raw and gzip.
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
}  // namespace

volume::Volume readNrrd(ByteView bytes, const std::string& path, LoadProgress* p) {
  if (bytes.size() < 8 || std::string(bytes.begin(), bytes.begin() + 4) != "NRRD")
    throw Error(path, "not a NRRD file (no NRRD magic)");
  // Header: lines up to the first empty line (or the end for a detached header).
  size_t pos = 0, dataStart = bytes.size();
  std::map<std::string, std::string> kv;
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
      dataStart = pos;
      break;
    }
    if (line[0] == '#') continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = trim(line.substr(0, colon)), value = line.substr(colon + 1);
    if (!value.empty() && value[0] == '=') continue;  // key:=value pairs
    kv[key] = trim(value);
  }
  auto need = [&](const char* key) -> const std::string& {
    auto it = kv.find(key);
    if (it == kv.end()) throw Error(path, std::string("NRRD header has no '") + key + "' field");
    return it->second;
  };
  if (parseInt(need("dimension"), path, "dimension") != 3) throw Error(path, "only 3D NRRD volumes are supported");
  const VoxelType t = nrrdType(need("type"), path);
  const auto sizes = splitWords(need("sizes"));
  if (sizes.size() != 3) throw Error(path, "sizes must list 3 numbers");
  volume::Volume v;
  v.dims = {parseInt(sizes[0], path, "sizes"), parseInt(sizes[1], path, "sizes"), parseInt(sizes[2], path, "sizes")};
  const size_t count = detail::checkedVoxelCount(v.dims, path);
  if (kv.count("spacings")) {
    const auto s = splitWords(kv["spacings"]);
    if (s.size() == 3)
      v.spacing = {parseFloat(s[0], path, "spacings"), parseFloat(s[1], path, "spacings"),
                   parseFloat(s[2], path, "spacings")};
  }
  const bool big = kv.count("endian") && kv["endian"] == "big";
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
  if (kv.count("byte skip")) offset += static_cast<size_t>(std::max(0, parseInt(kv["byte skip"], path, "byte skip")));
  if (enc == "raw") {
    decodeAt(src, offset, count, t, big, v, p, path);
  } else if (enc == "gzip" || enc == "gz") {
    if (offset > src.size()) throw Error(path, "truncated file");
    const auto raw = detail::inflateExactly(src.data() + offset, src.size() - offset, count * voxelTypeSize(t), path);
    decodeAt(raw, 0, count, t, big, v, p, path);
  } else {
    throw Error(path, "unsupported NRRD encoding '" + enc + "' (raw or gzip)");
  }
  return v;
}

std::vector<uint8_t> writeNrrd(const volume::Volume& v) {
  std::ostringstream h;
  h << "NRRD0004\n# written by vislab\ntype: float\ndimension: 3\nsizes: " << v.dims.x << " " << v.dims.y << " "
    << v.dims.z << "\nspacings: " << v.spacing.x << " " << v.spacing.y << " " << v.spacing.z
    << "\nendian: little\nencoding: raw\n\n";
  const std::string text = h.str();
  std::vector<uint8_t> out(text.begin(), text.end());
  appendFloats(out, v.data.data(), v.data.size());
  return out;
}

}  // namespace vislab::io::formats
