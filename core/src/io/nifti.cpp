// NIfTI-1 single-file images (.nii, and gzipped .nii.gz read through zlib's gzread): the 348-byte
// header (sizeof_hdr, dim[8], datatype, bitpix, pixdim[8], vox_offset, scl_slope, scl_inter, magic
// "n+1") then the voxels, x fastest.
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>

#include "formats.h"
#include "vislab/util/error.h"

namespace vislab::io::formats {

namespace {
template <typename T>
T get(const uint8_t* h, size_t off, bool swap) {
  uint8_t b[sizeof(T)];
  std::memcpy(b, h + off, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}
template <typename T>
void put(uint8_t* h, size_t off, T v) {
  std::memcpy(h + off, &v, sizeof(T));
}
VoxelType niftiType(int code, const std::string& name) {
  switch (code) {
    case 2:
      return VoxelType::U8;
    case 4:
      return VoxelType::I16;
    case 8:
      return VoxelType::I32;
    case 16:
      return VoxelType::F32;
    case 64:
      return VoxelType::F64;
    case 256:
      return VoxelType::I8;
    case 512:
      return VoxelType::U16;
    case 768:
      return VoxelType::U32;
    default:
      throw Error(name, "unsupported NIfTI datatype " + std::to_string(code));
  }
}
struct GzCloser {
  void operator()(gzFile_s* f) const { gzclose(f); }
};
}  // namespace

volume::Volume readNifti(const std::string& path, LoadProgress* p) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "no such file");
  std::unique_ptr<gzFile_s, GzCloser> f(gzopen(path.c_str(), "rb"));
  if (!f) throw Error(path, "cannot open");
  uint8_t h[352] = {};
  if (gzread(f.get(), h, 348) != 348) throw Error(path, "truncated NIfTI header (less than 348 bytes)");
  bool swap = false;
  if (get<int32_t>(h, 0, false) != 348) {
    if (get<int32_t>(h, 0, true) != 348) throw Error(path, "not a NIfTI-1 file (sizeof_hdr is not 348)");
    swap = true;
  }
  if (std::memcmp(h + 344, "n+1", 4) != 0)
    throw Error(path, "only single-file NIfTI-1 (magic n+1) is supported; convert .hdr/.img pairs first");
  const int nd = get<int16_t>(h, 40, swap);
  int dim[8];
  for (int i = 0; i < 8; ++i) dim[i] = get<int16_t>(h, 40 + 2 * i, swap);
  if (nd < 2 || nd > 7) throw Error(path, "bad dim[0] = " + std::to_string(nd));
  for (int i = 4; i <= nd; ++i)
    if (dim[i] > 1)
      throw Error(path,
                  "only 3D volumes are supported (dim[" + std::to_string(i) + "] = " + std::to_string(dim[i]) + ")");
  volume::Volume v;
  v.dims = {dim[1], dim[2], nd >= 3 ? dim[3] : 1};
  const size_t count = detail::checkedVoxelCount(v.dims, path);
  const VoxelType t = niftiType(get<int16_t>(h, 70, swap), path);
  for (int i = 0; i < 3; ++i) {
    const float s = std::fabs(get<float>(h, 80 + 4 * i, swap));
    v.spacing[i] = std::isfinite(s) && s > 0 ? s : 1.0f;
  }
  const float voxOffset = get<float>(h, 108, swap);
  if (!(voxOffset >= 348.0f && voxOffset < 1e9f)) throw Error(path, "bad vox_offset");
  const size_t skip = static_cast<size_t>(voxOffset) - 348;
  const size_t bytes = count * voxelTypeSize(t);
  // A plain .nii must be large enough before anything is allocated (a .gz is checked while reading).
  if (detail::extensionOf(path) == ".nii" && std::filesystem::file_size(path, ec) < 348 + skip + bytes)
    throw Error(path, "truncated data: the header promises " + std::to_string(bytes) + " bytes of voxels");
  std::vector<uint8_t> skipBuf(skip);
  if (skip && gzread(f.get(), skipBuf.data(), static_cast<unsigned>(skip)) != static_cast<int>(skip))
    throw Error(path, "truncated file");
  Bytes raw(bytes);
  size_t done = 0;
  while (done < bytes) {
    if (p && p->cancel) throw Error(path, "cancelled");
    const unsigned chunk = static_cast<unsigned>(std::min<size_t>(bytes - done, 1u << 24));
    const int got = gzread(f.get(), raw.data() + done, chunk);
    if (got <= 0) {
      int err = 0;
      const char* msg = gzerror(f.get(), &err);
      throw Error(path, err < 0
                            ? std::string("broken compressed data: ") + msg
                            : "truncated data: " + std::to_string(done) + " of " + std::to_string(bytes) + " bytes");
    }
    done += static_cast<size_t>(got);
    if (p) p->fraction = 0.5f * static_cast<float>(done) / static_cast<float>(bytes);
  }
  decodeAt(raw, 0, count, t, swap, v, p, path);
  const float slope = get<float>(h, 112, swap), inter = get<float>(h, 116, swap);
  if (std::isfinite(slope) && slope != 0.0f && std::isfinite(inter) && (slope != 1.0f || inter != 0.0f)) {
    for (float& x : v.data) x = x * slope + inter;
    volume::updateRange(v);
  }
  return v;
}

std::vector<uint8_t> writeNifti(const volume::Volume& v) {
  std::vector<uint8_t> out(352, 0);
  uint8_t* h = out.data();
  put<int32_t>(h, 0, 348);
  const int16_t dims[8] = {
      3, static_cast<int16_t>(v.dims.x), static_cast<int16_t>(v.dims.y), static_cast<int16_t>(v.dims.z), 1, 1, 1, 1};
  for (int i = 0; i < 8; ++i) put<int16_t>(h, 40 + 2 * i, dims[i]);
  put<int16_t>(h, 70, 16);  // float32
  put<int16_t>(h, 72, 32);
  const float pix[8] = {1, v.spacing.x, v.spacing.y, v.spacing.z, 1, 1, 1, 1};
  for (int i = 0; i < 8; ++i) put<float>(h, 76 + 4 * i, pix[i]);
  put<float>(h, 108, 352.0f);
  put<float>(h, 112, 1.0f);
  std::memcpy(h + 344, "n+1", 4);
  appendFloats(out, v.data.data(), v.data.size());
  return out;
}

}  // namespace vislab::io::formats
