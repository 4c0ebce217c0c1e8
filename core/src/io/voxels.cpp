#include <sys/mman.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <limits>

#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"
#include "vislab/util/memory.h"

namespace vislab::io {

size_t voxelTypeSize(VoxelType t) {
  switch (t) {
    case VoxelType::U8:
    case VoxelType::I8:
      return 1;
    case VoxelType::U16:
    case VoxelType::I16:
      return 2;
    case VoxelType::U32:
    case VoxelType::I32:
    case VoxelType::F32:
      return 4;
    case VoxelType::F64:
      return 8;
  }
  return 1;
}

const char* voxelTypeName(VoxelType t) {
  static const char* names[] = {"uint8", "int8", "uint16", "int16", "uint32", "int32", "float32", "float64"};
  return names[static_cast<int>(t)];
}

VoxelType voxelTypeFromName(const std::string& n) {
  for (int i = 0; i < 8; ++i)
    if (n == voxelTypeName(static_cast<VoxelType>(i))) return static_cast<VoxelType>(i);
  throw Error("type '" + n + "'", "choose uint8, int8, uint16, int16, uint32, int32, float32 or float64");
}

namespace detail {

size_t checkedVoxelCount(glm::ivec3 d, const std::string& name) {
  if (d.x < 1 || d.y < 1 || d.z < 1)
    throw Error(name, "dimensions must be at least 1, got " + std::to_string(d.x) + " x " + std::to_string(d.y) +
                          " x " + std::to_string(d.z));
  const unsigned long long n = 1ull * d.x * d.y * d.z;  // each < 2^31: no overflow in 64 bits
  if (n > (1ull << 31)) throw Error(name, "more than 2^31 voxels (" + std::to_string(n) + ")");
  return static_cast<size_t>(n);
}

void requireVoxelMemory(glm::ivec3 dims, uint64_t transientBytes, const LoadProgress* p, const std::string& name,
                        size_t bytesPerVoxel) {
  const uint64_t voxels = static_cast<uint64_t>(dims.x) * dims.y * dims.z * bytesPerVoxel;
  const uint64_t helpers = p && p->helperBytes ? p->helperBytes(dims, bytesPerVoxel) : 0;
  util::requireMemory(name, voxels + transientBytes + helpers,
                      p && p->available > 0 ? p->available : util::availableMemory());
}

namespace {
template <typename T>
void convert(const uint8_t* src, size_t begin, size_t end, bool swap, float* dst) {
  for (size_t i = begin; i < end; ++i) {
    uint8_t b[sizeof(T)];
    std::memcpy(b, src + i * sizeof(T), sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    dst[i] = static_cast<float>(v);
  }
}

// Gives back the whole pages inside [from, to) of a mapped file: the copy made of them is what stays, and the
// mapping's pages would count in the resident set beside it until the file is closed (read again from the file
// if touched).
void releasePages(const uint8_t* from, const uint8_t* to) {
  const uintptr_t page = 4096;
  const uintptr_t a = (reinterpret_cast<uintptr_t>(from) + page - 1) & ~(page - 1);
  const uintptr_t e = reinterpret_cast<uintptr_t>(to) & ~(page - 1);
  if (e > a) ::madvise(reinterpret_cast<void*>(a), e - a, MADV_DONTNEED);
}

// Runs step(begin, end) over count voxels in chunks: cancel checked and progress reported between chunks, the
// source's pages released behind them where it is a mapped file.
template <typename Step>
void inChunks(const uint8_t* src, size_t count, size_t size, LoadProgress* progress, const std::string& name,
              bool releaseSource, Step step) {
  const size_t chunk = 1u << 20;
  for (size_t begin = 0; begin < count; begin += chunk) {
    if (progress && progress->cancel) throw Error(name, "cancelled");
    const size_t end = std::min(count, begin + chunk);
    step(begin, end);
    if (releaseSource) releasePages(src + begin * size, src + end * size);
    if (progress) progress->fraction = 0.5f + 0.5f * static_cast<float>(end) / static_cast<float>(count);
  }
}

template <typename T>
uint8_t* emplaceNative(volume::NativeVoxels& out, size_t count) {
  auto& d = out.emplace<volume::VoxelVector<T>>(count + volume::kNativePadding);
  std::fill(d.begin() + static_cast<std::ptrdiff_t>(count), d.end(), T{0});
  return reinterpret_cast<uint8_t*>(d.data());
}
template <typename T>
void swapInPlace(volume::NativeVoxels& out, size_t count) {
  auto& d = std::get<volume::VoxelVector<T>>(out);
  for (size_t i = 0; i < count; ++i) {
    const auto u = static_cast<uint16_t>(d[i]);
    d[i] = static_cast<T>(static_cast<uint16_t>((u << 8) | (u >> 8)));
  }
}
// The 16-bit voxels of a big-endian file in host order.
void swapNative(volume::NativeVoxels& out, VoxelType t, size_t count) {
  if (t == VoxelType::U16) swapInPlace<uint16_t>(out, count);
  if (t == VoxelType::I16) swapInPlace<int16_t>(out, count);
}
}  // namespace

uint8_t* nativeStorage(volume::NativeVoxels& out, VoxelType t, size_t count) {
  switch (t) {
    case VoxelType::U8:
      return emplaceNative<uint8_t>(out, count);
    case VoxelType::I8:
      return emplaceNative<int8_t>(out, count);
    case VoxelType::U16:
      return emplaceNative<uint16_t>(out, count);
    case VoxelType::I16:
      return emplaceNative<int16_t>(out, count);
    default:
      return nullptr;
  }
}

void finishNative(volume::Volume& v, VoxelType t, bool bigEndian) {
  if (bigEndian) swapNative(v.native, t, v.voxelCount());
  v.type = voxelTypeName(t);
  volume::updateRange(v);
}

bool keptNative(VoxelType t) {
  return t == VoxelType::U8 || t == VoxelType::I8 || t == VoxelType::U16 || t == VoxelType::I16;
}

void decodeNative(const uint8_t* src, size_t count, VoxelType t, bool bigEndian, volume::NativeVoxels& out,
                  LoadProgress* progress, const std::string& name, bool releaseSource) {
  uint8_t* dst = nativeStorage(out, t, count);
  if (!dst) throw Error(name, std::string("voxels of type ") + voxelTypeName(t) + " are held as float32");
  const size_t size = voxelTypeSize(t);
  inChunks(src, count, size, progress, name, releaseSource, [&](size_t begin, size_t end) {
    std::memcpy(dst + begin * size, src + begin * size, (end - begin) * size);
  });
  if (bigEndian) swapNative(out, t, count);
}

void decodeVoxels(const uint8_t* src, size_t count, VoxelType t, bool bigEndian, float* dst, LoadProgress* progress,
                  const std::string& name, bool releaseSource) {
  inChunks(src, count, voxelTypeSize(t), progress, name, releaseSource, [&](size_t begin, size_t end) {
    switch (t) {
      case VoxelType::U8:
        convert<uint8_t>(src, begin, end, false, dst);
        break;
      case VoxelType::I8:
        convert<int8_t>(src, begin, end, false, dst);
        break;
      case VoxelType::U16:
        convert<uint16_t>(src, begin, end, bigEndian, dst);
        break;
      case VoxelType::I16:
        convert<int16_t>(src, begin, end, bigEndian, dst);
        break;
      case VoxelType::U32:
        convert<uint32_t>(src, begin, end, bigEndian, dst);
        break;
      case VoxelType::I32:
        convert<int32_t>(src, begin, end, bigEndian, dst);
        break;
      case VoxelType::F32:
        convert<float>(src, begin, end, bigEndian, dst);
        break;
      case VoxelType::F64:
        convert<double>(src, begin, end, bigEndian, dst);
        break;
    }
  });
}

namespace {
// One zlib or gzip stream (32: either header) read through inflate; throws on a broken stream.
class Inflater {
 public:
  Inflater(const uint8_t* src, size_t n, const std::string& name) : src_(src), n_(n), name_(name) {
    if (inflateInit2(&zs_, 15 + 32) != Z_OK) throw Error(name, "zlib initialisation failed");
  }
  ~Inflater() { inflateEnd(&zs_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;
  // Inflates up to `room` bytes into out; returns how many (0 once the stream has ended or its input is used up).
  size_t read(uint8_t* out, size_t room) {
    size_t done = 0;
    while (!ended_ && done < room) {
      const uInt inChunk = static_cast<uInt>(std::min<size_t>(n_ - used_, 1u << 30));
      const uInt outChunk = static_cast<uInt>(std::min<size_t>(room - done, 1u << 30));
      zs_.next_in = const_cast<Bytef*>(src_ + used_);
      zs_.avail_in = inChunk;
      zs_.next_out = out + done;
      zs_.avail_out = outChunk;
      const int rc = inflate(&zs_, Z_NO_FLUSH);
      used_ += inChunk - zs_.avail_in;
      done += outChunk - zs_.avail_out;
      if (rc == Z_STREAM_END) ended_ = true;
      if (rc == Z_BUF_ERROR) ended_ = true;  // no progress possible: the input ends inside the stream
      if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR)
        throw Error(name_, "the compressed data is broken (zlib error " + std::to_string(rc) + ")");
    }
    return done;
  }

 private:
  z_stream zs_{};
  const uint8_t* src_;
  size_t n_, used_ = 0;
  const std::string& name_;
  bool ended_ = false;
};

std::string tooLong(size_t expected) {
  return "the decompressed data are longer than the " + std::to_string(expected) + " bytes the header's sizes say";
}
std::string tooShort(uint64_t got, size_t expected) {
  return "the decompressed data end after " + std::to_string(got) + " of " + std::to_string(expected) + " bytes";
}

// The last `expected` bytes of the stream, however long it is: a ring of expected bytes at out, turned in order at
// the end (memory: the voxels alone, whatever precedes them).
void inflateTail(Inflater& in, uint8_t* out, size_t expected, const std::string& name) {
  std::vector<uint8_t> chunk(1u << 20);
  uint64_t total = 0;
  for (;;) {
    const size_t got = in.read(chunk.data(), chunk.size());
    if (got == 0) break;
    const uint8_t* from = chunk.data();
    size_t left = got;
    if (left > expected) {  // only this chunk's last bytes can stay
      from += left - expected;
      total += left - expected;
      left = expected;
    }
    size_t at = static_cast<size_t>(total % expected);  // stream byte i lies at i % expected
    total += left;
    while (left > 0) {
      const size_t n = std::min(left, expected - at);
      std::memcpy(out + at, from, n);
      from += n;
      left -= n;
      at = (at + n) % expected;
    }
  }
  if (total < expected) throw Error(name, tooShort(total, expected));
  std::rotate(out, out + static_cast<size_t>(total % expected), out + expected);
}
}  // namespace

void inflateInto(const uint8_t* src, size_t n, uint8_t* out, size_t expected, const std::string& name, long long skip,
                 size_t after) {
  Inflater in(src, n, name);
  if (skip < 0) return inflateTail(in, out, expected, name);
  std::vector<uint8_t> scratch(static_cast<size_t>(std::min<long long>(skip, 1 << 20)) + 1);
  for (long long left = skip; left > 0;) {  // the bytes the header skips
    const size_t got = in.read(scratch.data(), static_cast<size_t>(std::min<long long>(left, scratch.size())));
    if (got == 0) throw Error(name, tooShort(static_cast<uint64_t>(skip - left), expected + skip));
    left -= static_cast<long long>(got);
  }
  const size_t got = in.read(out, expected);
  const size_t whole = expected + static_cast<size_t>(skip) + after;
  if (got < expected) throw Error(name, tooShort(got + skip, whole));
  for (size_t left = after; left > 0;) {  // the later frames of a 4D payload: there, but not kept
    const size_t more = in.read(scratch.data(), std::min(left, scratch.size()));
    if (more == 0) throw Error(name, tooShort(whole - left, whole));
    left -= more;
  }
  if (in.read(scratch.data(), 1) > 0) throw Error(name, tooLong(whole));
}

std::vector<uint8_t, util::DefaultInitAllocator<uint8_t>> inflateExactly(const uint8_t* src, size_t n, size_t expected,
                                                                         const std::string& name, long long skip,
                                                                         size_t after) {
  std::vector<uint8_t, util::DefaultInitAllocator<uint8_t>> out(expected);  // huge pages where large
  inflateInto(src, n, out.data(), expected, name, skip, after);
  return out;
}

std::string extensionOf(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower.size() >= 7 && lower.compare(lower.size() - 7, 7, ".nii.gz") == 0) return ".nii.gz";
  const auto dot = lower.find_last_of('.');
  const auto slash = lower.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return lower.substr(dot);
}

}  // namespace detail
}  // namespace vislab::io
