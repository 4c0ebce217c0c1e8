// NIfTI-1 single-file images (.nii, and gzipped .nii.gz read through zlib's gzread): the 348-byte
// header (sizeof_hdr, dim[8], datatype, bitpix, pixdim[8], vox_offset, scl_slope, scl_inter, magic
// "n+1") then the voxels, x fastest. Geometry as nibabel reads it: the sform when sform_code > 0, else the
// qform (quaternion, qfac and offsets) when qform_code > 0, else nibabel's base affine from pixdim.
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
// The NIfTI-1 quaternion (b, c, d; a = sqrt(1 - b^2 - c^2 - d^2)) as a rotation matrix (nifti1.h, method 2).
glm::dmat3 quaternionMatrix(double b, double c, double d) {
  double a = 1.0 - (b * b + c * c + d * d);
  if (a < 1e-7) {  // a quaternion of length > 1: normalise (b, c, d), a = 0 (nifti1_io does the same)
    const double n = std::sqrt(b * b + c * c + d * d);
    b /= n, c /= n, d /= n, a = 0.0;
  } else {
    a = std::sqrt(a);
  }
  glm::dmat3 r;  // r[column][row]
  r[0] = {a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c)};
  r[1] = {2 * (b * c - a * d), a * a + c * c - b * b - d * d, 2 * (c * d + a * b)};
  r[2] = {2 * (b * d + a * c), 2 * (c * d - a * b), a * a + d * d - c * c - b * b};
  return r;
}
// The inverse for a proper rotation: (b, c, d) with a >= 0 (Shepperd's method, the largest pivot).
glm::dvec3 rotationQuaternion(const glm::dmat3& r) {
  auto m = [&](int row, int col) { return r[col][row]; };
  const double tr = m(0, 0) + m(1, 1) + m(2, 2);
  double a, b, c, d;
  if (tr > 0) {
    const double s = 2.0 * std::sqrt(1.0 + tr);
    a = 0.25 * s, b = (m(2, 1) - m(1, 2)) / s, c = (m(0, 2) - m(2, 0)) / s, d = (m(1, 0) - m(0, 1)) / s;
  } else if (m(0, 0) > m(1, 1) && m(0, 0) > m(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + m(0, 0) - m(1, 1) - m(2, 2));
    a = (m(2, 1) - m(1, 2)) / s, b = 0.25 * s, c = (m(0, 1) + m(1, 0)) / s, d = (m(0, 2) + m(2, 0)) / s;
  } else if (m(1, 1) > m(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + m(1, 1) - m(0, 0) - m(2, 2));
    a = (m(0, 2) - m(2, 0)) / s, b = (m(0, 1) + m(1, 0)) / s, c = 0.25 * s, d = (m(1, 2) + m(2, 1)) / s;
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m(2, 2) - m(0, 0) - m(1, 1));
    a = (m(1, 0) - m(0, 1)) / s, b = (m(0, 2) + m(2, 0)) / s, c = (m(1, 2) + m(2, 1)) / s, d = 0.25 * s;
  }
  return a < 0 ? glm::dvec3(-b, -c, -d) : glm::dvec3(b, c, d);
}
// The header's index-to-world affine, as nibabel's get_best_affine.
volume::Geometry niftiGeometry(const uint8_t* h, bool swap, glm::ivec3 dims, const std::string& path) {
  glm::dvec3 zoom;
  for (int i = 0; i < 3; ++i) {
    const double s = std::fabs(get<float>(h, 80 + 4 * i, swap));
    zoom[i] = std::isfinite(s) && s > 0 ? s : 1.0;
  }
  glm::dmat4 a(1.0);
  if (get<int16_t>(h, 254, swap) > 0) {  // sform: srow_x, srow_y, srow_z are the affine's rows
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 4; ++col) a[col][row] = get<float>(h, 280 + 16 * row + 4 * col, swap);
  } else if (get<int16_t>(h, 252, swap) > 0) {
    const glm::dmat3 r = quaternionMatrix(get<float>(h, 256, swap), get<float>(h, 260, swap), get<float>(h, 264, swap));
    const double qfac = get<float>(h, 76, swap) < 0 ? -1.0 : 1.0;
    for (int col = 0; col < 3; ++col) a[col] = glm::dvec4(r[col] * zoom[col] * (col == 2 ? qfac : 1.0), 0.0);
    a[3] = {get<float>(h, 268, swap), get<float>(h, 272, swap), get<float>(h, 276, swap), 1.0};
  } else {  // nibabel's base affine: x flipped, the centre voxel at the world origin
    a[0][0] = -zoom.x, a[1][1] = zoom.y, a[2][2] = zoom.z;
    a[3] = {(dims.x - 1) / 2.0 * zoom.x, -(dims.y - 1) / 2.0 * zoom.y, -(dims.z - 1) / 2.0 * zoom.z, 1.0};
  }
  return volume::geometryFromAffine(a, true, path);
}
struct GzCloser {
  void operator()(gzFile_s* f) const { gzclose(f); }
};
}  // namespace

namespace {
// The payload of a .nii.gz after `skip` bytes of extensions, inflated into a buffer and converted into v.
void readGzPayload(gzFile_s* f, size_t skip, size_t bytes, size_t count, VoxelType t, bool swap, volume::Volume& v,
                   LoadProgress* p, const std::string& path) {
  // Past the header's extensions (and a 4D image's earlier volumes): gzseek inflates what it passes, in its buffer.
  if (skip && gzseek(f, static_cast<z_off_t>(348 + skip), SEEK_SET) != static_cast<z_off_t>(348 + skip))
    throw Error(path, "truncated file");
  // 8- and 16-bit voxels are read straight into their storage: no second copy.
  const bool native = detail::keptNative(t);
  Bytes raw(native ? 0 : bytes);
  uint8_t* dst = native ? detail::nativeStorage(v.native, t, count) : raw.data();
  size_t done = 0;
  while (done < bytes) {
    if (p && p->cancel) throw Error(path, "cancelled");
    const unsigned chunk = static_cast<unsigned>(std::min<size_t>(bytes - done, 1u << 24));
    const int got = gzread(f, dst + done, chunk);
    if (got <= 0) {
      int err = 0;
      const char* msg = gzerror(f, &err);
      throw Error(path, err < 0
                            ? std::string("broken compressed data: ") + msg
                            : "truncated data: " + std::to_string(done) + " of " + std::to_string(bytes) + " bytes");
    }
    done += static_cast<size_t>(got);
    if (p) p->fraction = 0.5f * static_cast<float>(done) / static_cast<float>(bytes);
  }
  if (native)
    detail::finishNative(v, t, swap);
  else
    decodeAt(raw, 0, count, t, swap, v, p, path);
}
}  // namespace

namespace {
// The header's volumes after the first three axes (dim[4] x ... x dim[dim[0]]): a 4D image's time steps, saturated
// above kMaxVolumes (no header's product overflows).
constexpr int64_t kMaxVolumes = 100000;
int volumesOf(const int* dim, int nd) {
  int64_t n = 1;
  for (int i = 4; i <= nd; ++i) n = std::min<int64_t>(n * std::max(1, dim[i]), kMaxVolumes + 1);
  return static_cast<int>(n);
}
}  // namespace

SeriesTimes niftiTimes(const std::string& path) {
  std::unique_ptr<gzFile_s, GzCloser> f(gzopen(path.c_str(), "rb"));
  if (!f) throw Error(path, "cannot open");
  uint8_t h[348] = {};
  if (gzread(f.get(), h, 348) != 348) throw Error(path, "truncated NIfTI header (less than 348 bytes)");
  const bool swap = get<int32_t>(h, 0, false) != 348;
  SeriesTimes t;
  // Not a NIfTI-1 header (readNifti says why): one frame.
  if (get<int32_t>(h, 0, swap) != 348 || std::memcmp(h + 344, "n+1", 4) != 0) return t;
  const int nd = get<int16_t>(h, 40, swap);
  if (nd < 2 || nd > 7) return t;
  int dim[8];
  for (int i = 0; i < 8; ++i) dim[i] = get<int16_t>(h, 40 + 2 * i, swap);
  t.count = volumesOf(dim, nd);
  if (t.count > kMaxVolumes)
    throw Error(path, "the header promises more than " + std::to_string(kMaxVolumes) + " volumes");
  // A plain file holds every volume it promises (a .gz says so while a frame is read).
  const int64_t volumeBytes = static_cast<int64_t>(std::max(1, dim[1])) * std::max(1, dim[2]) * std::max(1, dim[3]) *
                              std::max<int>(1, get<int16_t>(h, 72, swap) / 8);
  const float voxOffset = get<float>(h, 108, swap);
  const int64_t start = voxOffset >= 348.0f && voxOffset < 1e9f ? static_cast<int64_t>(voxOffset) : 352;
  std::error_code ec;
  if (detail::extensionOf(path) == ".nii" && t.count > 1 &&
      static_cast<int64_t>(std::filesystem::file_size(path, ec)) < start + volumeBytes * t.count)
    throw Error(path, "truncated data: the header promises " + std::to_string(t.count) + " volumes of " +
                          std::to_string(volumeBytes) + " bytes");
  t.step = get<float>(h, 92, swap);  // pixdim[4]
  if (!std::isfinite(t.step) || t.step <= 0) t.step = 1.0;
  t.offset = get<float>(h, 136, swap);  // toffset
  if (!std::isfinite(t.offset)) t.offset = 0.0;
  switch (h[123] & 0x38) {  // xyzt_units: the time bits
    case 8:
      t.unit = "s";
      break;
    case 16:
      t.unit = "ms";
      break;
    case 24:
      t.unit = "us";
      break;
    default:
      t.unit = "";
  }
  return t;
}

volume::Volume readNifti(const std::string& path, LoadProgress* p, std::optional<int> frame) {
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
  volume::Volume v;
  const int volumes = volumesOf(dim, nd);
  if (frame && (*frame < 0 || *frame >= volumes))
    throw Error(path, "no volume " + std::to_string(*frame) + ": the image has " + std::to_string(volumes));
  if (!frame && volumes > 1)
    v.warnings.push_back("a " + std::to_string(nd) + "D image of " + std::to_string(volumes) +
                         " volumes: the first is read (`vislab info` lists its time steps, --frame K reads another)");
  v.dims = {dim[1], dim[2], nd >= 3 ? dim[3] : 1};
  const size_t count = detail::checkedVoxelCount(v.dims, path);
  const VoxelType t = niftiType(get<int16_t>(h, 70, swap), path);
  v.geometry = niftiGeometry(h, swap, v.dims, path);
  const float voxOffset = get<float>(h, 108, swap);
  if (!(voxOffset >= 348.0f && voxOffset < 1e9f)) throw Error(path, "bad vox_offset");
  const size_t bytes = count * voxelTypeSize(t);
  // Volume k of a 4D image starts k volumes after the first (x, y, z, then t, fastest first).
  const size_t skip = static_cast<size_t>(voxOffset) - 348 + static_cast<size_t>(frame.value_or(0)) * bytes;
  // A plain .nii must be large enough before anything is allocated (a .gz is checked while reading).
  if (detail::extensionOf(path) == ".nii" && std::filesystem::file_size(path, ec) < 348 + skip + bytes)
    throw Error(path, "truncated data: the header promises " + std::to_string(bytes) + " bytes of voxels");
  if (detail::extensionOf(path) == ".nii") {  // a plain file: its payload is mapped and converted, not read first
    const MappedFile file(path);
    decodeAt(file.view(), 348 + skip, count, t, swap, v, p, path);
  } else {
    // The payload is inflated into a buffer, then converted; 8- and 16-bit voxels are read into their storage.
    if (detail::keptNative(t))
      detail::requireVoxelMemory(v.dims, 0, p, path, voxelTypeSize(t));
    else
      detail::requireVoxelMemory(v.dims, bytes, p, path);
    readGzPayload(f.get(), skip, bytes, count, t, swap, v, p, path);
  }
  const float slope = get<float>(h, 112, swap), inter = get<float>(h, 116, swap);
  if (std::isfinite(slope) && slope != 0.0f && std::isfinite(inter) && (slope != 1.0f || inter != 0.0f)) {
    volume::toFloatStorage(v);
    for (float& x : v.data) x = x * slope + inter;
    volume::updateRange(v);
  }
  return v;
}

std::vector<uint8_t> niftiHeader(const volume::Volume& v, int volumes, double toffset, double dt) {
  std::vector<uint8_t> out(352, 0);
  uint8_t* h = out.data();
  put<int32_t>(h, 0, 348);
  const int16_t dims[8] = {static_cast<int16_t>(volumes > 1 ? 4 : 3),
                           static_cast<int16_t>(v.dims.x),
                           static_cast<int16_t>(v.dims.y),
                           static_cast<int16_t>(v.dims.z),
                           static_cast<int16_t>(volumes),
                           1,
                           1,
                           1};
  for (int i = 0; i < 8; ++i) put<int16_t>(h, 40 + 2 * i, dims[i]);
  put<int16_t>(h, 70, 16);  // float32
  put<int16_t>(h, 72, 32);
  // The affine as the sform and, for readers that use only the qform, as quaternion + qfac (code 2: aligned).
  const volume::Geometry& g = v.geometry;
  const double det = glm::determinant(g.direction);
  glm::dmat3 rot = g.direction;
  if (det < 0) rot[2] = -rot[2];  // qfac -1 flips k
  const float pix[8] = {det < 0 ? -1.0f : 1.0f,
                        static_cast<float>(g.spacing.x),
                        static_cast<float>(g.spacing.y),
                        static_cast<float>(g.spacing.z),
                        static_cast<float>(dt),
                        1,
                        1,
                        1};
  for (int i = 0; i < 8; ++i) put<float>(h, 76 + 4 * i, pix[i]);
  put<float>(h, 136, static_cast<float>(toffset));  // toffset (132 is slice_duration)
  put<int16_t>(h, 252, 2);
  put<int16_t>(h, 254, 2);
  const glm::dvec3 q = rotationQuaternion(rot);
  for (int i = 0; i < 3; ++i) put<float>(h, 256 + 4 * i, static_cast<float>(q[i]));
  for (int i = 0; i < 3; ++i) put<float>(h, 268 + 4 * i, static_cast<float>(g.origin[i]));
  const glm::dmat4 a = g.indexToWorld();
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 4; ++col) put<float>(h, 280 + 16 * row + 4 * col, static_cast<float>(a[col][row]));
  put<uint8_t>(h, 123, 2 | 8);  // xyzt_units: NIFTI_UNITS_MM (2) | NIFTI_UNITS_SEC (8)
  put<float>(h, 108, 352.0f);
  put<float>(h, 112, 1.0f);
  std::memcpy(h + 344, "n+1", 4);
  return out;
}

std::vector<uint8_t> writeNifti(const volume::Volume& v) {
  std::vector<uint8_t> out = niftiHeader(v, 1, 0.0, 1.0);
  appendFloats(out, v.data.data(), v.data.size());
  return out;
}

}  // namespace vislab::io::formats
