// MetaImage (ITK): "Key = Value" lines; ElementDataFile = LOCAL (.mha, data follows) or a file name
// (.mhd + raw). CompressedData = True means a zlib stream.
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
}  // namespace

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
  const std::string spacingKey = kv.count("ElementSpacing") ? "ElementSpacing" : "ElementSize";
  if (kv.count(spacingKey)) {
    const auto s = splitWords(kv[spacingKey]);
    if (s.size() == 3)
      v.spacing = {parseFloat(s[0], path, spacingKey), parseFloat(s[1], path, spacingKey),
                   parseFloat(s[2], path, spacingKey)};
  }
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
    if (offset > src.size()) throw Error(path, "truncated file");
    const auto raw = detail::inflateExactly(src.data() + offset, src.size() - offset, count * voxelTypeSize(t), path);
    decodeAt(raw, 0, count, t, big, v, p, path);
  } else {
    decodeAt(src, offset, count, t, big, v, p, path);
  }
  return v;
}

std::vector<uint8_t> writeMeta(const volume::Volume& v) {
  std::ostringstream h;
  h << "ObjectType = Image\nNDims = 3\nDimSize = " << v.dims.x << " " << v.dims.y << " " << v.dims.z
    << "\nElementSpacing = " << v.spacing.x << " " << v.spacing.y << " " << v.spacing.z
    << "\nElementType = MET_FLOAT\nBinaryData = True\nBinaryDataByteOrderMSB = False\nElementDataFile = LOCAL\n";
  const std::string text = h.str();
  std::vector<uint8_t> out(text.begin(), text.end());
  appendFloats(out, v.data.data(), v.data.size());
  return out;
}

}  // namespace vislab::io::formats
