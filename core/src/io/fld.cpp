// AVS field (.fld), the volume course's format: `key=value` text lines (`#` starts a comment) ending in
// two form feeds, then raw little-endian voxels, x fastest. `min_ext` / `max_ext` (the world box of the voxel
// centres) give origin and spacing where present.
#include <cmath>
#include <cstring>
#include <sstream>

#include "formats.h"
#include "vislab/util/error.h"

namespace vislab::io::formats {

volume::Volume readFld(ByteView bytes, const std::string& name, LoadProgress* p) {
  if (bytes.empty()) throw Error(name, "the file is empty: not an AVS .fld file");
  const char* b = reinterpret_cast<const char*>(bytes.data());
  const void* ff = bytes.size() >= 2 ? memmem(b, bytes.size(), "\f\f", 2) : nullptr;
  if (!ff) throw Error(name, "no end of header (two form feeds) found: not an AVS .fld file");
  const size_t headerEnd = static_cast<const char*>(ff) - b;
  std::istringstream in(std::string(b, headerEnd));
  std::map<std::string, std::string> kv;
  for (std::string line; std::getline(in, line);) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    kv[trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
  }
  auto need = [&](const char* key) -> const std::string& {
    auto it = kv.find(key);
    if (it == kv.end()) throw Error(name, std::string("header has no '") + key + "'");
    return it->second;
  };
  if (parseInt(need("ndim"), name, "ndim") != 3) throw Error(name, "only ndim=3 volumes are supported");
  if (kv.count("veclen") && parseInt(kv["veclen"], name, "veclen") != 1)
    throw Error(name, "only veclen=1 (scalar) fields are supported");
  if (kv.count("field") && kv["field"] != "uniform")
    throw Error(name, "only field=uniform is supported, got '" + kv["field"] + "'");
  const std::string& data = need("data");
  VoxelType t;
  if (data == "byte")
    t = VoxelType::U8;
  else if (data == "short")
    t = VoxelType::I16;
  else if (data == "float")
    t = VoxelType::F32;
  else
    throw Error(name, "unsupported data='" + data + "' (byte, short or float)");
  volume::Volume v;
  v.dims = {parseInt(need("dim1"), name, "dim1"), parseInt(need("dim2"), name, "dim2"),
            parseInt(need("dim3"), name, "dim3")};
  const size_t count = detail::checkedVoxelCount(v.dims, name);
  if (kv.count("min_ext") && kv.count("max_ext")) {
    const auto lo = splitWords(kv["min_ext"]), hi = splitWords(kv["max_ext"]);
    if (lo.size() != 3 || hi.size() != 3) throw Error(name, "min_ext and max_ext must list 3 numbers");
    glm::dvec3 origin, spacing;
    for (int i = 0; i < 3; ++i) {
      origin[i] = parseFloat(lo[i], name, "min_ext");
      const double span = parseFloat(hi[i], name, "max_ext") - origin[i];
      spacing[i] = v.dims[i] > 1 && span > 0 ? span / (v.dims[i] - 1) : 1.0;
    }
    v.geometry = volume::geometryFrom(spacing, glm::dmat3(1.0), origin, false, name);
  }
  decodeAt(bytes, headerEnd + 2, count, t, false, v, p, name);
  return v;
}

std::vector<uint8_t> writeFld(const volume::Volume& v, const std::string& name) {
  bool isByte = true, isShort = true;
  for (float x : v.data) {
    const bool integral = std::isfinite(x) && std::floor(x) == x;
    isByte = isByte && integral && x >= 0 && x <= 255;
    isShort = isShort && integral && x >= -32768 && x <= 32767;
  }
  if (!isShort)
    throw Error(name, "AVS .fld stores byte or short voxels; these values are not all integers in -32768..32767");
  std::ostringstream h;
  h.precision(9);
  h << "# AVS field file written by vislab\nndim=3\ndim1=" << v.dims.x << "\ndim2=" << v.dims.y << "\ndim3=" << v.dims.z
    << "\nnspace=3\nveclen=1\ndata=" << (isByte ? "byte" : "short") << "\nfield=uniform\n";
  const volume::Geometry& g = v.geometry;
  const glm::dvec3 hi = g.origin + g.spacing * (glm::dvec3(v.dims) - 1.0);
  h << "min_ext=" << g.origin.x << " " << g.origin.y << " " << g.origin.z << "\nmax_ext=" << hi.x << " " << hi.y << " "
    << hi.z << "\n\f\f";
  const std::string text = h.str();
  std::vector<uint8_t> out(text.begin(), text.end());
  for (float x : v.data) {
    if (isByte) {
      out.push_back(static_cast<uint8_t>(x));
    } else {
      const int16_t s = static_cast<int16_t>(x);
      out.push_back(static_cast<uint8_t>(s & 0xff));
      out.push_back(static_cast<uint8_t>((s >> 8) & 0xff));
    }
  }
  return out;
}

}  // namespace vislab::io::formats
