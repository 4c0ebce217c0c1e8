// VTK XML image data (.vti): <ImageData WholeExtent Origin Spacing Direction> (Direction row-major, as
// vtkImageData's direction matrix: its columns are the index axes; the world as stored, no anatomical frame), the first
// <DataArray> of <PointData>, format "appended" with <AppendedData encoding="raw"> (a byte-count header of header_type,
// then the values) or format "ascii". Compressed and base64 data are not read: save with raw appended data.
#include <cmath>
#include <cstring>
#include <regex>
#include <sstream>

#include "formats.h"
#include "vislab/util/error.h"

namespace vislab::io::formats {

namespace {
// The value of attribute `name` inside the tag text, or "".
std::string attr(const std::string& tag, const std::string& name) {
  const std::regex re("\\b" + name + "\\s*=\\s*\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(tag, m, re) ? m[1].str() : "";
}
// The text of the first opening tag <name ...>.
std::string tagText(const std::string& head, const std::string& name, size_t& at) {
  at = head.find("<" + name);
  if (at == std::string::npos) return "";
  const auto end = head.find('>', at);
  return end == std::string::npos ? "" : head.substr(at, end - at + 1);
}
VoxelType vtkType(const std::string& t, const std::string& name) {
  if (t == "UInt8") return VoxelType::U8;
  if (t == "Int8") return VoxelType::I8;
  if (t == "UInt16") return VoxelType::U16;
  if (t == "Int16") return VoxelType::I16;
  if (t == "UInt32") return VoxelType::U32;
  if (t == "Int32") return VoxelType::I32;
  if (t == "Float32") return VoxelType::F32;
  if (t == "Float64") return VoxelType::F64;
  throw Error(name, "unsupported DataArray type '" + t + "'");
}
// Origin, Spacing and Direction of the <ImageData> tag; voxel 0 of the volume is extent e[0], e[2], e[4].
volume::Geometry vtiGeometry(const std::string& image, const int* e, const std::string& name) {
  glm::dvec3 spacing(1.0), origin(0.0);
  glm::dmat3 dir(1.0);
  if (const auto sp = splitWords(attr(image, "Spacing")); sp.size() == 3)
    for (int i = 0; i < 3; ++i) spacing[i] = std::fabs(parseFloat(sp[i], name, "Spacing"));
  if (const auto o = splitWords(attr(image, "Origin")); o.size() == 3)
    for (int i = 0; i < 3; ++i) origin[i] = parseFloat(o[i], name, "Origin");
  if (const auto d = splitWords(attr(image, "Direction")); !d.empty()) {
    if (d.size() != 9) throw Error(name, "Direction must list 9 numbers");
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) dir[c][r] = parseFloat(d[3 * r + c], name, "Direction");
  }
  for (int i = 0; i < 3; ++i)
    if (!(spacing[i] > 0)) spacing[i] = 1.0;
  return volume::geometryFrom(spacing, dir, origin + dir * (spacing * glm::dvec3(e[0], e[2], e[4])), false, name);
}
}  // namespace

volume::Volume readVti(ByteView bytes, const std::string& name, LoadProgress* p) {
  if (bytes.empty()) throw Error(name, "not a VTK ImageData file (the file is empty)");
  const char* b = reinterpret_cast<const char*>(bytes.data());
  // The XML part ends where raw appended data begins (after "<AppendedData ...>" and its "_").
  const void* app = memmem(b, bytes.size(), "<AppendedData", 13);
  const size_t headLen = app ? static_cast<const char*>(app) - b : bytes.size();
  const std::string head(b, headLen);
  size_t at = 0;
  const std::string file = tagText(head, "VTKFile", at);
  if (file.empty() || attr(file, "type") != "ImageData") throw Error(name, "not a VTK ImageData file");
  if (!attr(file, "compressor").empty())
    throw Error(name, "compressed .vti is not supported; save without compression");
  const bool big = attr(file, "byte_order") == "BigEndian";
  const size_t headerBytes = attr(file, "header_type") == "UInt64" ? 8 : 4;
  const std::string image = tagText(head, "ImageData", at);
  const auto ext = splitWords(attr(image, "WholeExtent"));
  if (ext.size() != 6) throw Error(name, "ImageData has no WholeExtent of 6 numbers");
  volume::Volume v;
  int e[6];
  for (int i = 0; i < 6; ++i) e[i] = parseInt(ext[i], name, "WholeExtent");
  v.dims = {e[1] - e[0] + 1, e[3] - e[2] + 1, e[5] - e[4] + 1};
  const size_t count = detail::checkedVoxelCount(v.dims, name);
  v.geometry = vtiGeometry(image, e, name);
  size_t pd = head.find("<PointData");
  if (pd == std::string::npos) throw Error(name, "no <PointData>");
  const std::string rest = head.substr(pd);
  const std::string array = tagText(rest, "DataArray", at);
  if (array.empty()) throw Error(name, "no <DataArray> in <PointData>");
  const VoxelType t = vtkType(attr(array, "type"), name);
  const std::string comps = attr(array, "NumberOfComponents");
  if (!comps.empty() && comps != "1") throw Error(name, "only scalar arrays (NumberOfComponents 1) are supported");
  const std::string format = attr(array, "format");
  if (format == "ascii") {
    const size_t open = rest.find('>', at) + 1, close = rest.find("</DataArray>", open);
    if (close == std::string::npos) throw Error(name, "unterminated ascii <DataArray>");
    std::istringstream in(rest.substr(open, close - open));
    v.data.resize(count);
    for (size_t i = 0; i < count; ++i)
      if (!(in >> v.data[i])) throw Error(name, "ascii data has fewer than " + std::to_string(count) + " values");
    v.type = voxelTypeName(t);
    volume::updateRange(v);
    return v;
  }
  if (format != "appended")
    throw Error(name, "DataArray format '" + format + "' is not supported (raw appended or ascii)");
  if (!app) throw Error(name, "format=\"appended\" but no <AppendedData>");
  const std::string appTag(static_cast<const char*>(app), std::min<size_t>(200, bytes.size() - headLen));
  if (attr(appTag, "encoding") != "raw") throw Error(name, "only encoding=\"raw\" appended data is supported");
  const void* underscore = memchr(app, '_', bytes.size() - headLen);
  if (!underscore) throw Error(name, "appended data has no '_' marker");
  const std::string off = attr(array, "offset");
  const size_t base = static_cast<const char*>(underscore) - b + 1 +
                      static_cast<size_t>(off.empty() ? 0 : std::max(0, parseInt(off, name, "offset")));
  if (base + headerBytes > bytes.size()) throw Error(name, "truncated appended data");
  decodeAt(bytes, base + headerBytes, count, t, big, v, p, name);
  return v;
}

std::vector<uint8_t> writeVti(const volume::Volume& v) {
  std::ostringstream h;
  h.precision(9);
  const volume::Geometry& g = v.geometry;
  const unsigned long long n = static_cast<unsigned long long>(v.data.size()) * 4;
  h << "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n"
    << "  <ImageData WholeExtent=\"0 " << v.dims.x - 1 << " 0 " << v.dims.y - 1 << " 0 " << v.dims.z - 1
    << "\" Origin=\"" << g.origin.x << " " << g.origin.y << " " << g.origin.z << "\" Spacing=\"" << g.spacing.x << " "
    << g.spacing.y << " " << g.spacing.z << "\" Direction=\"";
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) h << g.direction[c][r] << (r == 2 && c == 2 ? "" : " ");
  h << "\">\n"
    << "    <Piece Extent=\"0 " << v.dims.x - 1 << " 0 " << v.dims.y - 1 << " 0 " << v.dims.z - 1 << "\">\n"
    << "      <PointData Scalars=\"values\">\n"
    << "        <DataArray type=\"Float32\" Name=\"values\" format=\"appended\" offset=\"0\"/>\n"
    << "      </PointData>\n    </Piece>\n  </ImageData>\n  <AppendedData encoding=\"raw\">\n   _";
  const std::string text = h.str();
  std::vector<uint8_t> out(text.begin(), text.end());
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<uint8_t>(n >> (8 * i)));
  appendFloats(out, v.data.data(), v.data.size());
  const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
  out.insert(out.end(), tail.begin(), tail.end());
  return out;
}

}  // namespace vislab::io::formats
