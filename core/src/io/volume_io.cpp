#include "vislab/io/volume_io.h"

#include <zlib.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "formats.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_format.h"
#include "vislab/util/error.h"
#include "vislab/volume/builtin.h"

namespace vislab::io {

namespace formats {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::vector<std::string> splitWords(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

int parseInt(const std::string& s, const std::string& name, const std::string& what) {
  const std::string t = trim(s);
  long long v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size() || v < -(1ll << 31) || v > (1ll << 31) - 1)
    throw Error(name, what + " is not an integer: '" + t + "'");
  return static_cast<int>(v);
}

float parseFloat(const std::string& s, const std::string& name, const std::string& what) {
  try {
    size_t used = 0;
    const std::string t = trim(s);
    const float v = std::stof(t, &used);
    if (used != t.size()) throw std::invalid_argument(t);
    return v;
  } catch (const std::exception&) {
    throw Error(name, what + " is not a number: '" + trim(s) + "'");
  }
}

void populate(ByteView bytes, size_t offset, size_t n) {
  if (!bytes.mapped || n == 0) return;
#ifndef MADV_POPULATE_READ
#define MADV_POPULATE_READ 22  // Linux 5.14; older kernels refuse it (EINVAL) and fault the pages in as they are read
#endif
  const uintptr_t page = 4096;
  const uintptr_t a = reinterpret_cast<uintptr_t>(bytes.data() + offset) & ~(page - 1);
  const uintptr_t e = reinterpret_cast<uintptr_t>(bytes.data() + offset + n);
  if (::madvise(reinterpret_cast<void*>(a), e - a, MADV_POPULATE_READ) != 0)
    ::madvise(reinterpret_cast<void*>(a), e - a, MADV_WILLNEED);
}

void decodeAt(ByteView bytes, size_t offset, size_t count, VoxelType t, bool bigEndian, volume::Volume& v,
              LoadProgress* p, const std::string& name) {
  const size_t need = count * voxelTypeSize(t);
  if (offset > bytes.size() || bytes.size() - offset < need)
    throw Error(name, "truncated data: the header promises " + std::to_string(need) +
                          " bytes of voxels, the file has " +
                          std::to_string(offset > bytes.size() ? 0 : bytes.size() - offset));
  // 8- and 16-bit voxels stay as they are; the rest become float32.
  const bool native = detail::keptNative(t);
  detail::requireVoxelMemory(v.dims, 0, p, name, native ? voxelTypeSize(t) : sizeof(float));
  populate(bytes, offset, need);  // only now that they fit: the payload's pages
  if (native) {
    detail::decodeNative(bytes.data() + offset, count, t, bigEndian, v.native, p, name, bytes.mapped);
  } else {
    v.data.resize(count);  // huge pages where large (util::DefaultInitAllocator)
    detail::decodeVoxels(bytes.data() + offset, count, t, bigEndian, v.data.data(), p, name, bytes.mapped);
    if (t != VoxelType::F32)
      v.warnings.push_back(std::string(voxelTypeName(t)) +
                           " voxels are held as float32 (integers beyond 2^24 and doubles are rounded)");
  }
  v.type = voxelTypeName(t);
  volume::updateRange(v);
}

void inflateAt(ByteView src, size_t offset, size_t count, VoxelType t, bool bigEndian, volume::Volume& v,
               LoadProgress* p, const std::string& name, long long skip, size_t after) {
  if (offset > src.size()) throw Error(name, "truncated file");
  const size_t bytes = count * voxelTypeSize(t);
  if (!detail::keptNative(t)) {
    detail::requireVoxelMemory(v.dims, bytes, p, name);  // the inflated payload too
    populate(src, offset, src.size() - offset);
    const auto raw = detail::inflateExactly(src.data() + offset, src.size() - offset, bytes, name, skip, after);
    decodeAt(raw, 0, count, t, bigEndian, v, p, name);
    return;
  }
  // 8- and 16-bit voxels are inflated straight into their storage: no second copy.
  detail::requireVoxelMemory(v.dims, 0, p, name, voxelTypeSize(t));
  populate(src, offset, src.size() - offset);
  detail::inflateInto(src.data() + offset, src.size() - offset, detail::nativeStorage(v.native, t, count), bytes, name,
                      skip, after);
  detail::finishNative(v, t, bigEndian);
}

std::string siblingPath(const std::string& header, const std::string& file) {
  const std::filesystem::path f(file);
  if (f.is_absolute()) return file;
  return (std::filesystem::path(header).parent_path() / f).string();
}

void appendFloats(std::vector<uint8_t>& out, const float* data, size_t n) {
  const size_t at = out.size();
  out.resize(at + n * 4);
  if (n) std::memcpy(out.data() + at, data, n * 4);
}

MappedFile::MappedFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path, "is a directory, not a file");
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw Error(path, std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    throw Error(path, "cannot determine the file size");
  }
  if (!S_ISREG(st.st_mode)) {  // a pipe or FIFO: no size to map, read to its end instead
    ::close(fd);
    owned_ = readFileBytes(path);
    addr_ = nullptr;
    size_ = owned_.size();
    return;
  }
  size_ = static_cast<size_t>(st.st_size);
  if (size_ > 0) {
    // Not populated here: a reader checks the memory its header asks for before any voxel page is touched
    // (populate() then maps the payload in one go instead of one page fault per 4 KiB).
    addr_ = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (addr_ == MAP_FAILED) {
      addr_ = nullptr;
      ::close(fd);
      throw Error(path, std::string("cannot map the file: ") + std::strerror(errno));
    }
    ::madvise(addr_, size_, MADV_SEQUENTIAL);
  }
  ::close(fd);
}

MappedFile::~MappedFile() {
  if (addr_) ::munmap(addr_, size_);
}

}  // namespace formats

namespace {
// The numpy element types that are voxel types as they are (bool as uint8); float16 and 64-bit integers are not.
std::optional<VoxelType> npyVoxelType(const NpyHeader& h) {
  for (int i = 0; i < 8; ++i) {
    const auto t = static_cast<VoxelType>(i);
    if (voxelTypeName(t) == h.typeName()) return t;
  }
  return std::nullopt;
}

// A 3D .npy (Z, Y, X) mapped as the other formats are: 8- and 16-bit voxels kept in their type, the rest float32;
// Fortran-ordered arrays reordered (one transient copy of the payload), either byte order.
}  // namespace

volume::Volume formats::readNpyVolume(const std::string& path, LoadProgress* progress) {
  const formats::MappedFile file(path);
  const formats::ByteView bytes = file.view();
  const NpyHeader h = parseNpyHeader(bytes.data(), bytes.size(), path);
  if (h.shape.size() != 3)
    throw Error(path, "expected a 3D array (Z, Y, X), got " + std::to_string(h.shape.size()) + "D");
  for (size_t d : h.shape)
    if (d > (1u << 30)) throw Error(path, "dimension too large");
  volume::Volume v;
  v.dims = {static_cast<int>(h.shape[2]), static_cast<int>(h.shape[1]), static_cast<int>(h.shape[0])};
  const size_t count = detail::checkedVoxelCount(v.dims, path);
  const auto type = npyVoxelType(h);
  const size_t held = type && detail::keptNative(*type) ? h.itemSize : sizeof(float);
  detail::requireVoxelMemory(v.dims, h.fortranOrder ? count * h.itemSize : 0, progress, path, held);
  formats::ByteView elements(bytes.data() + h.dataOffset, count * h.itemSize);
  elements.mapped = true;
  formats::Bytes reordered;
  if (h.fortranOrder) {
    reordered.resize(count * h.itemSize);
    fortranToC(elements.data(), h.shape, h.itemSize, reordered.data());
    elements = formats::ByteView(reordered);
  }
  if (progress) progress->fraction = 0.5f;
  if (type) {
    formats::decodeAt(elements, 0, count, *type, h.bigEndian, v, progress, path);
    return v;
  }
  v.data.resize(count);
  const bool exact = npyToFloat(h, elements.data(), count, v.data.data());
  v.type = h.typeName();
  if (!exact) v.warnings.push_back(v.type + " voxels are held as float32: values beyond 2^24 were rounded");
  volume::updateRange(v);
  return v;
}

void formats::writeNpyVolume(const std::string& path, const volume::Volume& v) {
  const std::vector<size_t> zyx = {static_cast<size_t>(v.dims.z), static_cast<size_t>(v.dims.y),
                                   static_cast<size_t>(v.dims.x)};
  if (!v.isNative()) return writeNpy(path, zyx, v.data.data());
  volume::visitVoxels(v, [&](const auto* d) {  // 8- and 16-bit voxels in their type
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(d)>>;
    const std::string descr = std::string(std::is_signed_v<T> ? "i" : "u") + std::to_string(sizeof(T));
    writeNpyElements(path, zyx, (sizeof(T) == 1 ? "|" : "<") + descr, d, sizeof(T));
  });
}

namespace {
volume::Volume readByExtension(const std::string& path, LoadProgress* progress, const ReadOptions& options);
}  // namespace

volume::Volume readVolume(const std::string& path, LoadProgress* progress, const ReadOptions& options) {
  volume::Volume v = readByExtension(path, progress, options);
  if (options.spacing || options.origin) {
    volume::Geometry& g = v.geometry;
    const glm::dvec3 s = options.spacing.value_or(g.spacing);
    for (int i = 0; i < 3; ++i)
      if (!(s[i] > 0) || !std::isfinite(s[i])) throw Error("--spacing", "each spacing must be a positive number");
    g = volume::geometryFrom(s, g.direction, options.origin.value_or(g.origin), g.anatomical, path);
  }
  if (!options.array.empty() && v.arrayName != options.array)
    throw Error(path, "--array " + options.array + ": this format has one unnamed array");
  return v;
}

std::string geometryLoss(const std::string& path, const volume::Geometry& g) {
  const VolumeFormat* f = formatOf(path);
  if (!f) return "";
  const std::string ext = detail::extensionOf(path);
  if (!f->spacing && !g.isIdentity()) return ext + " stores no spacing, origin or direction";
  if (!f->direction && g.direction != glm::dmat3(1.0)) return ext + " stores no direction (only spacing and origin)";
  if (!f->anatomical && g.anatomical)
    return ext + " has no anatomical frame: the RAS world is stored as plain coordinates";
  return "";
}

namespace {
using formats::isDicomFile;

volume::Volume readByExtension(const std::string& path, LoadProgress* progress, const ReadOptions& options) {
  if (path.rfind("builtin:", 0) == 0) {
    // builtin:NAME or builtin:NAME:SIZE (voxels along the longest axis, default 64).
    const auto colon = path.find(':', 8);
    const int size = colon == std::string::npos ? 64 : formats::parseInt(path.substr(colon + 1), path, "size");
    detail::requireVoxelMemory(glm::ivec3(std::clamp(size, 8, 512)), 0, progress, path);  // at most a cube
    return volume::makeBuiltin(colon == std::string::npos ? path : path.substr(0, colon), size);
  }
  std::error_code ec;
  const VolumeFormat* f = formatOf(path);
  if (std::filesystem::is_directory(path, ec) || (!f && isDicomFile(path))) f = formatOf("series.dcm");
  if (!f)
    throw Error(path, "unknown volume format '" + detail::extensionOf(path) + "' (use " + extensionList(false) +
                          ", a DICOM folder, or raw)");
  volume::Volume v = f->read(path, progress, options);
  if (progress) progress->fraction = 1.0f;
  return v;
}
}  // namespace

volume::Volume readRaw(const std::string& path, glm::ivec3 dims, VoxelType type, bool bigEndian, size_t headerBytes,
                       LoadProgress* progress) {
  volume::Volume v;
  v.dims = dims;
  const size_t count = detail::checkedVoxelCount(dims, path);
  const formats::MappedFile file(path);
  formats::decodeAt(file.view(), headerBytes, count, type, bigEndian, v, progress, path);
  return v;
}

uint64_t writeBufferBytes(const std::string& path, glm::ivec3 dims, size_t bytesPerVoxel) {
  const std::string ext = detail::extensionOf(path);
  const uint64_t voxels = static_cast<uint64_t>(dims.x) * dims.y * dims.z;
  const uint64_t image = voxels * sizeof(float);
  const VolumeFormat* f = formatOf(path);
  if (f && f->nativeVoxels) return voxels * bytesPerVoxel;             // the file's image in the voxels' own type
  const uint64_t floats = bytesPerVoxel == sizeof(float) ? 0 : image;  // native voxels are written from a float copy
  return floats + (ext == ".nii.gz" ? 2 * image : image);
}

void writeVolume(const std::string& path, const volume::Volume& v) {
  if (v.empty()) throw Error(path, "nothing to write: the volume is empty");
  const VolumeFormat* f = formatOf(path);
  if (!f)
    throw Error(path, "unknown volume format '" + detail::extensionOf(path) + "' (use " + extensionList(true) + ")");
  if (!f->write) throw Error(path, std::string(f->name) + " is read, not written (use " + extensionList(true) + ")");
  if (v.isNative() && !f->nativeVoxels) return f->write(path, volume::withFloatVoxels(v));
  f->write(path, v);
}

}  // namespace vislab::io
