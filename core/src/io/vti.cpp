// VTK XML image data (.vti): <ImageData WholeExtent Origin Spacing Direction> (Direction row-major, as
// vtkImageData's direction matrix: its columns are the index axes; the world as stored, no anatomical frame), the first
// <DataArray> of <PointData>: format "ascii", "binary" (base64) or "appended" (<AppendedData encoding="raw"> or
// "base64"), uncompressed or zlib-compressed (compressor="vtkZLibDataCompressor": what VTK's and ParaView's writers
// write by default); the binary layouts in vtk_xml_data.h.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "formats.h"
#include "vislab/io/npy.h"
#include "vislab/util/error.h"
#include "vtk_xml_data.h"

namespace vislab::io::formats {

namespace {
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
  if (const auto sp = splitWords(xmlAttr(image, "Spacing")); sp.size() == 3)
    for (int i = 0; i < 3; ++i) spacing[i] = std::fabs(parseFloat(sp[i], name, "Spacing"));
  if (const auto o = splitWords(xmlAttr(image, "Origin")); o.size() == 3)
    for (int i = 0; i < 3; ++i) origin[i] = parseFloat(o[i], name, "Origin");
  if (const auto d = splitWords(xmlAttr(image, "Direction")); !d.empty()) {
    if (d.size() != 9) throw Error(name, "Direction must list 9 numbers");
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) dir[c][r] = parseFloat(d[3 * r + c], name, "Direction");
  }
  for (int i = 0; i < 3; ++i)
    if (!(spacing[i] > 0)) spacing[i] = 1.0;
  return volume::geometryFrom(spacing, dir, origin + dir * (spacing * glm::dvec3(e[0], e[2], e[4])), false, name);
}
// The text of <PointData ...> up to its </PointData>, with its first <DataArray>: the scalars of the points. Arrays
// of <CellData> (one value per cell, dims - 1 of them along each axis) are not points: refused with a message.
std::string pointDataSection(const std::string& head, const std::string& name) {
  const size_t pd = head.find("<PointData");
  const size_t tagEnd = pd == std::string::npos ? pd : head.find('>', pd);
  std::string section;
  if (tagEnd != std::string::npos && head[tagEnd - 1] != '/') {  // not an empty <PointData/>
    const size_t close = head.find("</PointData>", tagEnd);
    if (close == std::string::npos) throw Error(name, "<PointData> has no </PointData>");
    section = head.substr(pd, close - pd);
  }
  if (section.find("<DataArray") != std::string::npos) return section;
  const size_t cd = head.find("<CellData");
  if (cd != std::string::npos && head.find("<DataArray", cd) != std::string::npos)
    throw Error(name,
                "the file's arrays are cell data (<CellData>, one value per cell), not point data: convert them "
                "with ParaView's Cell Data to Point Data filter and save the result as .vti");
  throw Error(name, "no <DataArray> in <PointData>");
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
  const std::string file = xmlTag(head, "VTKFile", at);
  if (file.empty() || xmlAttr(file, "type") != "ImageData") throw Error(name, "not a VTK ImageData file");
  const std::string compressor = xmlAttr(file, "compressor");
  if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
    throw Error(name, "compressor " + compressor + " is not supported: save with zlib compression or none");
  const bool big = xmlAttr(file, "byte_order") == "BigEndian";
  const VtkBinaryLayout layout{xmlAttr(file, "header_type") == "UInt64" ? size_t{8} : size_t{4}, big,
                               !compressor.empty()};
  const size_t headerBytes = layout.headerBytes;
  const std::string image = xmlTag(head, "ImageData", at);
  const auto ext = splitWords(xmlAttr(image, "WholeExtent"));
  if (ext.size() != 6) throw Error(name, "ImageData has no WholeExtent of 6 numbers");
  volume::Volume v;
  int e[6];
  for (int i = 0; i < 6; ++i) e[i] = parseInt(ext[i], name, "WholeExtent");
  v.dims = {e[1] - e[0] + 1, e[3] - e[2] + 1, e[5] - e[4] + 1};
  const size_t count = detail::checkedVoxelCount(v.dims, name);
  v.geometry = vtiGeometry(image, e, name);
  const std::string rest = pointDataSection(head, name);
  const std::string array = xmlTag(rest, "DataArray", at);
  const VoxelType t = vtkType(xmlAttr(array, "type"), name);
  const std::string comps = xmlAttr(array, "NumberOfComponents");
  if (!comps.empty() && comps != "1") throw Error(name, "only scalar arrays (NumberOfComponents 1) are supported");
  const std::string format = xmlAttr(array, "format");
  if (format == "ascii") {
    const size_t open = rest.find('>', at) + 1, close = rest.find("</DataArray>", open);
    if (close == std::string::npos) throw Error(name, "unterminated ascii <DataArray>");
    std::istringstream in(rest.substr(open, close - open));
    detail::requireVoxelMemory(v.dims, 0, p, name);
    v.data.resize(count);
    for (size_t i = 0; i < count; ++i)
      if (!(in >> v.data[i])) throw Error(name, "ascii data has fewer than " + std::to_string(count) + " values");
    v.type = voxelTypeName(t);
    volume::updateRange(v);
    return v;
  }
  const size_t valueBytes = count * voxelTypeSize(t);
  if (format == "binary") {  // base64 between the tag and </DataArray>
    const size_t open = rest.find('>', at) + 1, close = rest.find("</DataArray>", open);
    if (close == std::string::npos) throw Error(name, "unterminated binary <DataArray>");
    detail::requireVoxelMemory(v.dims, 2 * valueBytes, p, name);
    const auto values = vtkArrayBytes(reinterpret_cast<const uint8_t*>(rest.data()) + open, close - open, true, layout,
                                      valueBytes, name);
    decodeAt(values, 0, count, t, big, v, p, name);
    return v;
  }
  if (format != "appended")
    throw Error(name, "DataArray format '" + format + "' is not supported (ascii, binary or appended)");
  if (!app) throw Error(name, "format=\"appended\" but no <AppendedData>");
  const std::string appTag(static_cast<const char*>(app), std::min<size_t>(200, bytes.size() - headLen));
  const std::string encoding = xmlAttr(appTag, "encoding");
  if (encoding != "raw" && encoding != "base64")
    throw Error(name, "appended data of encoding '" + encoding + "' (raw or base64 are read)");
  const void* underscore = memchr(app, '_', bytes.size() - headLen);
  if (!underscore) throw Error(name, "appended data has no '_' marker");
  const std::string off = xmlAttr(array, "offset");
  const size_t base = static_cast<const char*>(underscore) - b + 1 +
                      static_cast<size_t>(off.empty() ? 0 : std::max(0, parseInt(off, name, "offset")));
  if (base + headerBytes > bytes.size()) throw Error(name, "truncated appended data");
  if (encoding == "raw" && !layout.compressed) {  // the values straight from the file: no copy
    decodeAt(bytes, base + headerBytes, count, t, big, v, p, name);
    return v;
  }
  detail::requireVoxelMemory(v.dims, 2 * valueBytes, p, name);
  const auto values =
      vtkArrayBytes(bytes.data() + base, bytes.size() - base, encoding == "base64", layout, valueBytes, name);
  decodeAt(values, 0, count, t, big, v, p, name);
  return v;
}

std::vector<uint8_t> writeVti(const volume::Volume& v, int z0, int z1) {
  if (z1 < 0) z1 = v.dims.z - 1;
  std::ostringstream h;
  h.precision(9);
  const volume::Geometry& g = v.geometry;
  const size_t slice = static_cast<size_t>(v.dims.x) * v.dims.y;
  const size_t count = slice * static_cast<size_t>(z1 - z0 + 1);
  const unsigned long long n = static_cast<unsigned long long>(count) * 4;
  const std::string extent = "0 " + std::to_string(v.dims.x - 1) + " 0 " + std::to_string(v.dims.y - 1) + " " +
                             std::to_string(z0) + " " + std::to_string(z1);
  h << "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n"
    << "  <ImageData WholeExtent=\"" << extent << "\" Origin=\"" << g.origin.x << " " << g.origin.y << " " << g.origin.z
    << "\" Spacing=\"" << g.spacing.x << " " << g.spacing.y << " " << g.spacing.z << "\" Direction=\"";
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) h << g.direction[c][r] << (r == 2 && c == 2 ? "" : " ");
  h << "\">\n"
    << "    <Piece Extent=\"" << extent << "\">\n"
    << "      <PointData Scalars=\"values\">\n"
    << "        <DataArray type=\"Float32\" Name=\"values\" format=\"appended\" offset=\"0\"/>\n"
    << "      </PointData>\n    </Piece>\n  </ImageData>\n  <AppendedData encoding=\"raw\">\n   _";
  const std::string text = h.str();
  std::vector<uint8_t> out(text.begin(), text.end());
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<uint8_t>(n >> (8 * i)));
  appendFloats(out, v.data.data() + slice * static_cast<size_t>(z0), count);
  const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
  out.insert(out.end(), tail.begin(), tail.end());
  return out;
}

namespace {
// Copies piece p (its dims at offset z0 of the whole) into v, counting how often each plane is written.
void placePiece(const volume::Volume& piece, int z0, volume::Volume& v, std::vector<int>& planes,
                const std::string& name) {
  if (piece.dims.x != v.dims.x || piece.dims.y != v.dims.y || z0 < 0 || z0 + piece.dims.z > v.dims.z)
    throw Error(name, "a piece's extent does not fit the WholeExtent (pieces split along z only are read)");
  const size_t slice = static_cast<size_t>(v.dims.x) * v.dims.y;
  const size_t at = slice * static_cast<size_t>(z0);
  volume::visitVoxels(piece, [&](const auto* d) { std::copy_n(d, piece.voxelCount(), v.data.begin() + at); });
  for (int z = 0; z < piece.dims.z; ++z) ++planes[z0 + z];
}
}  // namespace

volume::Volume readPvti(ByteView bytes, const std::string& path, LoadProgress* p) {
  const std::string head(reinterpret_cast<const char*>(bytes.data()), std::min<size_t>(bytes.size(), 1 << 20));
  size_t at = 0;
  if (xmlAttr(xmlTag(head, "VTKFile", at), "type") != "PImageData") throw Error(path, "not a VTK PImageData file");
  const std::string image = xmlTag(head, "PImageData", at);
  const auto ext = splitWords(xmlAttr(image, "WholeExtent"));
  if (ext.size() != 6) throw Error(path, "PImageData has no WholeExtent of 6 numbers");
  int e[6];
  for (int i = 0; i < 6; ++i) e[i] = parseInt(ext[i], path, "WholeExtent");
  volume::Volume v;
  v.dims = {e[1] - e[0] + 1, e[3] - e[2] + 1, e[5] - e[4] + 1};
  const size_t count = detail::checkedVoxelCount(v.dims, path);
  detail::requireVoxelMemory(v.dims, 0, p, path);
  v.data.resize(count);
  v.geometry = vtiGeometry(image, e, path);
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  std::vector<int> planes(static_cast<size_t>(v.dims.z), 0);
  for (size_t pos = head.find("<Piece", at); pos != std::string::npos; pos = head.find("<Piece", pos + 6)) {
    const std::string tag = head.substr(pos, head.find('>', pos) - pos + 1);
    const auto pe = splitWords(xmlAttr(tag, "Extent"));
    const std::string source = xmlAttr(tag, "Source");
    if (pe.size() != 6 || source.empty()) throw Error(path, "a <Piece> needs an Extent and a Source");
    if (detail::extensionOf(source) != ".vti") throw Error(path, "piece '" + source + "' is not a .vti file");
    if (p && p->cancel) throw Error(path, "cancelled");
    const volume::Volume piece = readVolume(source[0] == '/' ? source : dir + source);
    placePiece(piece, parseInt(pe[4], path, "Extent") - e[4], v, planes, path + ": " + source);
    if (p)
      p->fraction = static_cast<float>(std::count_if(planes.begin(), planes.end(), [](int c) { return c > 0; })) /
                    static_cast<float>(v.dims.z);
  }
  for (int z = 0; z < v.dims.z; ++z)
    if (planes[z] == 0) throw Error(path, "no piece covers plane z = " + std::to_string(z + e[4]));
  v.type = "float32";
  v.arrayName = "values";
  volume::updateRange(v);
  return v;
}

}  // namespace vislab::io::formats

namespace vislab::io {

std::vector<glm::ivec2> pieceExtents(int dimZ, int pieces) {
  const int cells = dimZ - 1;
  if (pieces < 1 || pieces > std::max(cells, 1))
    throw Error("--pieces " + std::to_string(pieces),
                "must be in 1.." + std::to_string(std::max(cells, 1)) + " (one cell layer at least per piece along z)");
  std::vector<glm::ivec2> out;
  for (int k = 0; k < pieces; ++k) out.push_back({k * cells / pieces, (k + 1) * cells / pieces});
  if (cells == 0) out = {{0, 0}};
  return out;
}

void writePvti(const std::string& path, const volume::Volume& v, int pieces) {
  if (v.isNative()) return writePvti(path, volume::withFloatVoxels(v), pieces);  // pieces are written as float32
  const auto extents = pieceExtents(v.dims.z, pieces);
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  std::string stem = path.substr(dir.size());
  stem = stem.substr(0, stem.size() - std::min<size_t>(stem.size(), 5));  // without ".pvti"
  const volume::Geometry& g = v.geometry;
  std::ostringstream h;
  h.precision(9);
  h << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n  <PImageData WholeExtent=\"0 "
    << v.dims.x - 1 << " 0 " << v.dims.y - 1 << " 0 " << v.dims.z - 1 << "\" GhostLevel=\"0\" Origin=\"" << g.origin.x
    << " " << g.origin.y << " " << g.origin.z << "\" Spacing=\"" << g.spacing.x << " " << g.spacing.y << " "
    << g.spacing.z << "\" Direction=\"";
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) h << g.direction[c][r] << (r == 2 && c == 2 ? "" : " ");
  h << "\">\n    <PPointData Scalars=\"values\">\n      <PDataArray type=\"Float32\" Name=\"values\"/>\n"
       "    </PPointData>\n";
  for (size_t k = 0; k < extents.size(); ++k) {
    const std::string source = stem + "_" + std::to_string(k) + ".vti";
    const auto bytes = formats::writeVti(v, extents[k].x, extents[k].y);
    writeFileAtomic(dir + source, bytes.data(), bytes.size());
    h << "    <Piece Extent=\"0 " << v.dims.x - 1 << " 0 " << v.dims.y - 1 << " " << extents[k].x << " " << extents[k].y
      << "\" Source=\"" << source << "\"/>\n";
  }
  h << "  </PImageData>\n</VTKFile>\n";
  const std::string text = h.str();
  writeFileAtomic(path, text.data(), text.size());
}

}  // namespace vislab::io
