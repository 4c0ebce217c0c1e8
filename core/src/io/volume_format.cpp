#include "vislab/io/volume_format.h"

#include <zlib.h>

#include <algorithm>
#include <filesystem>

#include "formats.h"
#include "vislab/io/npy.h"
#include "vislab/util/error.h"

namespace vislab::io {

std::vector<uint8_t> formats::gzip(const std::vector<uint8_t>& bytes) {
  z_stream zs{};
  std::vector<uint8_t> z(compressBound(static_cast<uLong>(bytes.size())) + 64);
  deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  zs.next_in = const_cast<Bytef*>(bytes.data());
  zs.avail_in = static_cast<uInt>(bytes.size());
  zs.next_out = z.data();
  zs.avail_out = static_cast<uInt>(z.size());
  deflate(&zs, Z_FINISH);
  z.resize(zs.total_out);
  deflateEnd(&zs);
  return z;
}

namespace {
using Reader = volume::Volume (*)(formats::ByteView bytes, const std::string& path, LoadProgress* p);

// The readers that take the whole file's bytes: the file mapped (or a stream read), then read.
template <Reader kRead>
volume::Volume mapped(const std::string& path, LoadProgress* p, const ReadOptions&) {
  const formats::MappedFile file(path);
  if (p) p->fraction = 0.5f;
  return kRead(file.view(), path, p);
}

volume::Volume readVtk(const std::string& path, LoadProgress* p, const ReadOptions& options) {
  const formats::MappedFile file(path);
  if (p) p->fraction = 0.5f;
  return formats::readVtkLegacy(file.view(), path, options.array, p);
}

using Encoder = std::vector<uint8_t> (*)(const volume::Volume& v);

// The writers of one file of float32 voxels (writeVolume hands native voxels over as a float copy).
template <Encoder kEncode, bool kGzip = false>
void encoded(const std::string& path, const volume::Volume& v) {
  const std::vector<uint8_t> bytes = kGzip ? formats::gzip(kEncode(v)) : kEncode(v);
  writeFileAtomic(path, bytes.data(), bytes.size());
}

void writeFld(const std::string& path, const volume::Volume& v) {
  const std::vector<uint8_t> bytes = formats::writeFld(v, path);
  writeFileAtomic(path, bytes.data(), bytes.size());
}

// A detached header and the raw float32 file next to it (<stem>.raw).
template <std::string (*kHeader)(const volume::Volume&, const std::string&)>
void detached(const std::string& path, const volume::Volume& v) {
  const std::string raw = std::filesystem::path(path).replace_extension(".raw").string();
  std::vector<uint8_t> data;
  formats::appendFloats(data, v.data.data(), v.data.size());
  writeFileAtomic(raw, data.data(), data.size());
  const std::string text = kHeader(v, std::filesystem::path(raw).filename().string());
  writeFileAtomic(path, text.data(), text.size());
}

// Where a header names a detached file, which extension it has: .nhdr and .mhd are written detached.
void writeNrrd(const std::string& path, const volume::Volume& v) {
  if (detail::extensionOf(path) == ".nhdr") return detached<formats::nrrdHeader>(path, v);
  encoded<formats::writeNrrd>(path, v);
}
void writeMeta(const std::string& path, const volume::Volume& v) {
  if (detail::extensionOf(path) == ".mhd") return detached<formats::metaHeader>(path, v);
  encoded<formats::writeMeta>(path, v);
}
void writeNifti(const std::string& path, const volume::Volume& v) {
  if (detail::extensionOf(path) == ".nii.gz") return encoded<formats::writeNifti, true>(path, v);
  encoded<formats::writeNifti>(path, v);
}
std::vector<uint8_t> encodeVti(const volume::Volume& v) {
  return formats::writeVti(v);
}
}  // namespace

const std::vector<VolumeFormat>& volumeFormats() {
  // name, extensions, read, write, spacing, direction, anatomical frame, one file, native voxels
  static const std::vector<VolumeFormat> kFormats = {
      {"AVS field", {".fld"}, mapped<formats::readFld>, writeFld, true, false, false},
      {"NRRD",
       {".nrrd", ".nhdr"},
       [](const std::string& path, LoadProgress* p, const ReadOptions& o) {
         const formats::MappedFile file(path);
         if (p) p->fraction = 0.5f;
         return formats::readNrrd(file.view(), path, p, o.frame);
       },
       writeNrrd},
      {"NIfTI",
       {".nii", ".nii.gz"},
       [](const std::string& path, LoadProgress* p, const ReadOptions& o) {
         return formats::readNifti(path, p, o.frame);
       },
       writeNifti},
      {"MetaImage", {".mha", ".mhd"}, mapped<formats::readMeta>, writeMeta},
      {"VTK XML image", {".vti"}, mapped<formats::readVti>, encoded<encodeVti>, true, true, false},
      {"VTK parallel image", {".pvti"}, mapped<formats::readPvti>, nullptr, true, true, false, false},
      {"legacy VTK", {".vtk"}, readVtk, encoded<formats::writeVtkLegacy>, true, false, false},
      {"NumPy",
       {".npy"},
       [](const std::string& path, LoadProgress* p, const ReadOptions&) { return formats::readNpyVolume(path, p); },
       formats::writeNpyVolume,
       false,
       false,
       false,
       true,
       true},
      {"DICOM series",
       {".dcm"},
       [](const std::string& path, LoadProgress* p, const ReadOptions& options) {
         return formats::readDicom(path, options.array, p, options.frame.value_or(0));
       },
       nullptr,
       true,
       true,
       true,
       false},
  };
  return kFormats;
}

const VolumeFormat* formatOf(const std::string& path) {
  const std::string ext = detail::extensionOf(path);
  for (const VolumeFormat& f : volumeFormats())
    if (std::find(f.extensions.begin(), f.extensions.end(), ext) != f.extensions.end()) return &f;
  return nullptr;
}

std::vector<std::string> formatExtensions(bool writable) {
  std::vector<std::string> out;
  for (const VolumeFormat& f : volumeFormats())
    if (!writable || f.write) out.insert(out.end(), f.extensions.begin(), f.extensions.end());
  return out;
}

std::string extensionList(bool writable) {
  std::string s;
  for (const std::string& e : formatExtensions(writable)) s += (s.empty() ? "" : " ") + e;
  return s;
}

}  // namespace vislab::io
