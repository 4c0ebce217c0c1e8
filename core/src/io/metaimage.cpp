// MetaImage (ITK): "Key = Value" lines; ElementDataFile = LOCAL (.mha, data follows) or a file name
// (.mhd + raw). CompressedData = True means a zlib stream. Geometry: ElementSpacing, TransformMatrix (the
// direction of each index axis in turn, as ITK writes it; also Rotation / Orientation) and Offset (also
// Position / Origin), in ITK's LPS world, turned into RAS.
#include <optional>
#include <sstream>

#include "formats.h"
#include "vislab/io/npy.h"
#include "vislab/util/error.h"

namespace vislab::io::formats {

namespace {
VoxelType metaType(const std::string& t, const std::string& name) {
  if (t == "MET_UCHAR") return VoxelType::U8;
  if (t == "MET_CHAR") return VoxelType::I8;
  if (t == "MET_USHORT") return VoxelType::U16;
  if (t == "MET_SHORT") return VoxelType::I16;
  if (t == "MET_UINT") return VoxelType::U32;
  if (t == "MET_INT") return VoxelType::I32;
  if (t == "MET_FLOAT") return VoxelType::F32;
  if (t == "MET_DOUBLE") return VoxelType::F64;
  throw Error(name, "unsupported ElementType '" + t + "'");
}
// The first of the keys that the header has, or "".
std::string firstOf(std::map<std::string, std::string>& kv, std::initializer_list<const char*> keys) {
  for (const char* k : keys)
    if (kv.count(k)) return kv[k];
  return "";
}
volume::Geometry metaGeometry(std::map<std::string, std::string>& kv, const std::string& path) {
  glm::dvec3 spacing(1.0), origin(0.0);
  glm::dmat3 dir(1.0);
  const std::string spacingKey = kv.count("ElementSpacing") ? "ElementSpacing" : "ElementSize";
  if (kv.count(spacingKey)) {
    const auto s = splitWords(kv[spacingKey]);
    if (s.size() == 3)
      for (int i = 0; i < 3; ++i) spacing[i] = parseFloat(s[i], path, spacingKey);
  }
  if (const auto m = splitWords(firstOf(kv, {"TransformMatrix", "Rotation", "Orientation"})); !m.empty()) {
    if (m.size() != 9) throw Error(path, "TransformMatrix must list 9 numbers");
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) dir[c][r] = parseFloat(m[3 * c + r], path, "TransformMatrix");
  }
  if (const auto o = splitWords(firstOf(kv, {"Offset", "Position", "Origin"})); !o.empty()) {
    if (o.size() != 3) throw Error(path, "Offset must list 3 numbers");
    for (int i = 0; i < 3; ++i) origin[i] = parseFloat(o[i], path, "Offset");
  }
  return volume::flipLpsRas(volume::geometryFrom(spacing, dir, origin, true, path));
}
}  // namespace

std::string metaHeader(const volume::Volume& v, const std::string& dataFile) {
  const volume::Geometry g = volume::flipLpsRas(v.geometry);  // ITK's LPS
  std::ostringstream h;
  h.precision(9);
  h << "ObjectType = Image\nNDims = 3\nDimSize = " << v.dims.x << " " << v.dims.y << " " << v.dims.z
    << "\nTransformMatrix =";
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) h << " " << g.direction[c][r];
  h << "\nOffset = " << g.origin.x << " " << g.origin.y << " " << g.origin.z << "\nElementSpacing = " << g.spacing.x
    << " " << g.spacing.y << " " << g.spacing.z
    << "\nElementType = MET_FLOAT\nBinaryData = True\nBinaryDataByteOrderMSB = False\nElementDataFile = " << dataFile
    << "\n";
  return h.str();
}

volume::Volume readMeta(ByteView bytes, const std::string& path, LoadProgress* p) {
  std::map<std::string, std::string> kv;
  size_t pos = 0, dataStart = bytes.size();
  while (pos < bytes.size()) {
    size_t nl = pos;
    while (nl < bytes.size() && bytes[nl] != '\n') ++nl;
    const std::string line(bytes.begin() + pos, bytes.begin() + nl);
    pos = nl + 1;
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = trim(line.substr(0, eq));
    kv[key] = trim(line.substr(eq + 1));
    if (key == "ElementDataFile") {
      dataStart = pos;
      break;
    }
  }
  auto need = [&](const char* key) -> const std::string& {
    auto it = kv.find(key);
    if (it == kv.end()) throw Error(path, std::string("MetaImage header has no '") + key + "'");
    return it->second;
  };
  if (parseInt(need("NDims"), path, "NDims") != 3) throw Error(path, "only NDims = 3 is supported");
  const auto d = splitWords(need("DimSize"));
  if (d.size() != 3) throw Error(path, "DimSize must list 3 numbers");
  volume::Volume v;
  v.dims = {parseInt(d[0], path, "DimSize"), parseInt(d[1], path, "DimSize"), parseInt(d[2], path, "DimSize")};
  const size_t count = detail::checkedVoxelCount(v.dims, path);
  const VoxelType t = metaType(need("ElementType"), path);
  v.geometry = metaGeometry(kv, path);
  const bool big = (kv.count("BinaryDataByteOrderMSB") && kv["BinaryDataByteOrderMSB"] == "True") ||
                   (kv.count("ElementByteOrderMSB") && kv["ElementByteOrderMSB"] == "True");
  const bool compressed = kv.count("CompressedData") && kv["CompressedData"] == "True";
  const std::string file = need("ElementDataFile");
  std::optional<MappedFile> external;
  ByteView src = bytes;
  size_t offset = dataStart;
  if (file != "LOCAL") {
    if (file.find('%') != std::string::npos || file == "LIST")
      throw Error(path, "multi-file MetaImage data is not supported");
    external.emplace(siblingPath(path, file));
    src = external->view();
    offset = 0;
  }
  if (kv.count("HeaderSize")) {
    const int hs = parseInt(kv["HeaderSize"], path, "HeaderSize");
    if (hs > 0) offset += static_cast<size_t>(hs);
  }
  if (compressed) {
    inflateAt(src, offset, count, t, big, v, p, path);
  } else {
    decodeAt(src, offset, count, t, big, v, p, path);
  }
  return v;
}

std::vector<uint8_t> writeMeta(const volume::Volume& v) {
  const std::string text = metaHeader(v, "LOCAL");
  std::vector<uint8_t> out(text.begin(), text.end());
  appendFloats(out, v.data.data(), v.data.size());
  return out;
}

}  // namespace vislab::io::formats
