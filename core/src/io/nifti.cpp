// NIfTI-1 and NIfTI-2 single-file images (.nii, and gzipped .nii.gz read through zlib's gzread): the 348-byte
// NIfTI-1 header (sizeof_hdr, dim[8], datatype, bitpix, pixdim[8], vox_offset, scl_slope, scl_inter, magic "n+1") or
// the 540-byte NIfTI-2 one (the same fields in 64-bit integers and doubles, magic "n+2", as nibabel's nifti2.py lays
// it out), then the voxels, x fastest. The writer writes NIfTI-1. Geometry as nibabel reads it: the sform when
// sform_code > 0, else the qform (quaternion, qfac and offsets) when qform_code > 0, else nibabel's base affine from
// pixdim.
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
// The fields of a NIfTI-1 or NIfTI-2 header that the reader uses, in NIfTI-2's widths.
struct NiftiFields {
  int headerSize = 348;     // sizeof_hdr: 348 (NIfTI-1) or 540 (NIfTI-2)
  bool swap = false;        // the file's byte order is not this machine's
  bool singleFile = false;  // magic "n+1" / "n+2" (not a .hdr/.img pair's "ni1" / "ni2")
  int64_t dim[8] = {};
  int datatype = 0, bitpix = 0;
  double pixdim[8] = {};
  double voxOffset = 0, slope = 0, inter = 0, toffset = 0;
  int qformCode = 0, sformCode = 0, xyztUnits = 0;
  double quatern[3] = {}, qoffset[3] = {}, srow[3][4] = {};
};

// The header size h's first four bytes give (348 or 540, in either byte order), 0 when they give neither.
int niftiHeaderSize(const uint8_t* h, bool& swap) {
  for (const bool s : {false, true}) {
    const int32_t n = get<int32_t>(h, 0, s);
    if (n == 348 || n == 540) return swap = s, n;
  }
  return 0;
}

// NIfTI-1's fields (nifti1.h's offsets).
void niftiFields1(const uint8_t* h, NiftiFields& f) {
  const bool sw = f.swap;
  for (int i = 0; i < 8; ++i) f.dim[i] = get<int16_t>(h, 40 + 2 * i, sw), f.pixdim[i] = get<float>(h, 76 + 4 * i, sw);
  f.datatype = get<int16_t>(h, 70, sw), f.bitpix = get<int16_t>(h, 72, sw);
  f.voxOffset = get<float>(h, 108, sw), f.slope = get<float>(h, 112, sw), f.inter = get<float>(h, 116, sw);
  f.xyztUnits = h[123], f.toffset = get<float>(h, 136, sw);
  f.qformCode = get<int16_t>(h, 252, sw), f.sformCode = get<int16_t>(h, 254, sw);
  for (int i = 0; i < 3; ++i)
    f.quatern[i] = get<float>(h, 256 + 4 * i, sw), f.qoffset[i] = get<float>(h, 268 + 4 * i, sw);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) f.srow[r][c] = get<float>(h, 280 + 16 * r + 4 * c, sw);
  f.singleFile = std::memcmp(h + 344, "n+1", 4) == 0;
}

// NIfTI-2's fields (nibabel's nifti2.py offsets: the magic at 4, dim at 16, pixdim at 104, vox_offset at 168, ...).
void niftiFields2(const uint8_t* h, NiftiFields& f) {
  const bool sw = f.swap;
  for (int i = 0; i < 8; ++i) f.dim[i] = get<int64_t>(h, 16 + 8 * i, sw), f.pixdim[i] = get<double>(h, 104 + 8 * i, sw);
  f.datatype = get<int16_t>(h, 12, sw), f.bitpix = get<int16_t>(h, 14, sw);
  f.voxOffset = static_cast<double>(get<int64_t>(h, 168, sw));
  f.slope = get<double>(h, 176, sw), f.inter = get<double>(h, 184, sw), f.toffset = get<double>(h, 216, sw);
  f.qformCode = get<int32_t>(h, 344, sw), f.sformCode = get<int32_t>(h, 348, sw);
  for (int i = 0; i < 3; ++i)
    f.quatern[i] = get<double>(h, 352 + 8 * i, sw), f.qoffset[i] = get<double>(h, 376 + 8 * i, sw);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) f.srow[r][c] = get<double>(h, 400 + 32 * r + 8 * c, sw);
  f.xyztUnits = get<int32_t>(h, 500, sw);
  f.singleFile = std::memcmp(h + 4, "n+2", 4) == 0;
}

// The header at the start of f (NIfTI-1 or NIfTI-2); false where its size is neither (not a NIfTI file), an error
// where it is cut short.
bool readNiftiFields(gzFile_s* f, const std::string& path, NiftiFields& out) {
  uint8_t h[540] = {};
  if (gzread(f, h, 348) != 348) throw Error(path, "truncated NIfTI header (less than 348 bytes)");
  out.headerSize = niftiHeaderSize(h, out.swap);
  if (out.headerSize == 0) return false;
  if (out.headerSize == 348) {
    niftiFields1(h, out);
    return true;
  }
  if (gzread(f, h + 348, 540 - 348) != 540 - 348) throw Error(path, "truncated NIfTI-2 header (less than 540 bytes)");
  niftiFields2(h, out);
  return true;
}

// The header's index-to-world affine, as nibabel's get_best_affine.
volume::Geometry niftiGeometry(const NiftiFields& f, glm::ivec3 dims, const std::string& path) {
  glm::dvec3 zoom;
  for (int i = 0; i < 3; ++i) {
    const double s = std::fabs(f.pixdim[1 + i]);
    zoom[i] = std::isfinite(s) && s > 0 ? s : 1.0;
  }
  glm::dmat4 a(1.0);
  if (f.sformCode > 0) {  // sform: srow_x, srow_y, srow_z are the affine's rows
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 4; ++col) a[col][row] = f.srow[row][col];
  } else if (f.qformCode > 0) {
    const glm::dmat3 r = quaternionMatrix(f.quatern[0], f.quatern[1], f.quatern[2]);
    const double qfac = f.pixdim[0] < 0 ? -1.0 : 1.0;
    for (int col = 0; col < 3; ++col) a[col] = glm::dvec4(r[col] * zoom[col] * (col == 2 ? qfac : 1.0), 0.0);
    a[3] = {f.qoffset[0], f.qoffset[1], f.qoffset[2], 1.0};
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
void readGzPayload(gzFile_s* f, size_t start, size_t bytes, size_t count, VoxelType t, bool swap, volume::Volume& v,
                   LoadProgress* p, const std::string& path) {
  // Past the header, its extensions (and a 4D image's earlier volumes): gzseek inflates what it passes, in its buffer.
  if (gzseek(f, static_cast<z_off_t>(start), SEEK_SET) != static_cast<z_off_t>(start))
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
int volumesOf(const int64_t* dim, int nd) {
  int64_t n = 1;
  for (int i = 4; i <= nd; ++i) n = std::min<int64_t>(n * std::max<int64_t>(1, dim[i]), kMaxVolumes + 1);
  return static_cast<int>(n);
}
// vox_offset as a byte offset: at or after the header, below 1e9 (a header's own size, for a broken 0).
bool validOffset(const NiftiFields& f) {
  return f.voxOffset >= f.headerSize && f.voxOffset < 1e9;
}
}  // namespace

SeriesTimes niftiTimes(const std::string& path) {
  std::unique_ptr<gzFile_s, GzCloser> f(gzopen(path.c_str(), "rb"));
  if (!f) throw Error(path, "cannot open");
  NiftiFields h;
  SeriesTimes t;
  // Not a single-file NIfTI header (readNifti says why): one frame.
  if (!readNiftiFields(f.get(), path, h) || !h.singleFile) return t;
  const int nd = static_cast<int>(h.dim[0]);
  if (nd < 2 || nd > 7) return t;
  t.count = volumesOf(h.dim, nd);
  if (t.count > kMaxVolumes)
    throw Error(path, "the header promises more than " + std::to_string(kMaxVolumes) + " volumes");
  // A plain file holds every volume it promises (a .gz says so while a frame is read).
  const double volumeBytes = static_cast<double>(std::max<int64_t>(1, h.dim[1])) * std::max<int64_t>(1, h.dim[2]) *
                             std::max<int64_t>(1, h.dim[3]) * std::max(1, h.bitpix / 8);
  const double start = validOffset(h) ? h.voxOffset : h.headerSize + 4;
  std::error_code ec;
  if (detail::extensionOf(path) == ".nii" && t.count > 1 &&
      static_cast<double>(std::filesystem::file_size(path, ec)) < start + volumeBytes * t.count)
    throw Error(path, "truncated data: the header promises " + std::to_string(t.count) + " volumes of " +
                          std::to_string(static_cast<int64_t>(volumeBytes)) + " bytes");
  t.step = h.pixdim[4];
  if (!std::isfinite(t.step) || t.step <= 0) t.step = 1.0;
  t.offset = std::isfinite(h.toffset) ? h.toffset : 0.0;
  const int timeBits = h.xyztUnits & 0x38;  // xyzt_units: 8 s, 16 ms, 24 us (others are no time unit)
  t.unit = timeBits == 8 ? "s" : timeBits == 16 ? "ms" : timeBits == 24 ? "us" : "";
  return t;
}

namespace {
// The header's first three dims as the volume's, checked to fit an int (NIfTI-2's are 64-bit).
glm::ivec3 niftiDims(const NiftiFields& h, const std::string& path) {
  const int nd = static_cast<int>(h.dim[0]);
  for (int i = 1; i <= std::min(nd, 3); ++i)
    if (h.dim[i] < 1 || h.dim[i] > (int64_t{1} << 31) - 1) throw Error(path, "bad dim[" + std::to_string(i) + "]");
  return {static_cast<int>(h.dim[1]), static_cast<int>(h.dim[2]), nd >= 3 ? static_cast<int>(h.dim[3]) : 1};
}
}  // namespace

volume::Volume readNifti(const std::string& path, LoadProgress* p, std::optional<int> frame) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "no such file");
  std::unique_ptr<gzFile_s, GzCloser> f(gzopen(path.c_str(), "rb"));
  if (!f) throw Error(path, "cannot open");
  NiftiFields h;
  if (!readNiftiFields(f.get(), path, h)) throw Error(path, "not a NIfTI file (sizeof_hdr is neither 348 nor 540)");
  if (!h.singleFile)
    throw Error(path, "only single-file NIfTI (magic n+1 or n+2) is supported; convert .hdr/.img pairs first");
  const int nd = static_cast<int>(h.dim[0]);
  if (nd < 2 || nd > 7) throw Error(path, "bad dim[0] = " + std::to_string(nd));
  volume::Volume v;
  const int volumes = volumesOf(h.dim, nd);
  if (frame && (*frame < 0 || *frame >= volumes))
    throw Error(path, "no volume " + std::to_string(*frame) + ": the image has " + std::to_string(volumes));
  if (!frame && volumes > 1)
    v.warnings.push_back("a " + std::to_string(nd) + "D image of " + std::to_string(volumes) +
                         " volumes: the first is read (`vislab info` lists its time steps, --frame K reads another)");
  v.dims = niftiDims(h, path);
  const size_t count = detail::checkedVoxelCount(v.dims, path);
  const VoxelType t = niftiType(h.datatype, path);
  v.geometry = niftiGeometry(h, v.dims, path);
  if (!validOffset(h)) throw Error(path, "bad vox_offset");
  const size_t bytes = count * voxelTypeSize(t);
  // Volume k of a 4D image starts k volumes after the first (x, y, z, then t, fastest first).
  const size_t start = static_cast<size_t>(h.voxOffset) + static_cast<size_t>(frame.value_or(0)) * bytes;
  // A plain .nii must be large enough before anything is allocated (a .gz is checked while reading).
  if (detail::extensionOf(path) == ".nii" && std::filesystem::file_size(path, ec) < start + bytes)
    throw Error(path, "truncated data: the header promises " + std::to_string(bytes) + " bytes of voxels");
  if (detail::extensionOf(path) == ".nii") {  // a plain file: its payload is mapped and converted, not read first
    const MappedFile file(path);
    decodeAt(file.view(), start, count, t, h.swap, v, p, path);
  } else {
    // The payload is inflated into a buffer, then converted; 8- and 16-bit voxels are read into their storage.
    if (detail::keptNative(t))
      detail::requireVoxelMemory(v.dims, 0, p, path, voxelTypeSize(t));
    else
      detail::requireVoxelMemory(v.dims, bytes, p, path);
    readGzPayload(f.get(), start, bytes, count, t, h.swap, v, p, path);
  }
  const float slope = static_cast<float>(h.slope), inter = static_cast<float>(h.inter);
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
