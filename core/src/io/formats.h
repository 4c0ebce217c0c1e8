#pragma once
// Private to core/src/io: one reader and writer per volume format.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vislab/io/volume_io.h"
#include "vislab/util/default_init_allocator.h"

namespace vislab::io::formats {

// A read-only view of bytes (a mapped file, a vector, an inflated buffer).
struct ByteView {
  const uint8_t* ptr = nullptr;
  size_t n = 0;
  bool mapped = false;  // a mapped file's: pages may be given back once read (they would be read again)
  ByteView() = default;
  ByteView(const uint8_t* p, size_t size) : ptr(p), n(size) {}
  template <typename C>
  ByteView(const C& c) : ptr(reinterpret_cast<const uint8_t*>(c.data())), n(c.size()) {}  // NOLINT: implicit on purpose
  const uint8_t* data() const { return ptr; }
  size_t size() const { return n; }
  bool empty() const { return n == 0; }
  const uint8_t* begin() const { return ptr; }
  const uint8_t* end() const { return ptr + n; }
  uint8_t operator[](size_t i) const { return ptr[i]; }
};

// A whole file mapped read-only (mmap): no copy, no zero fill; the page cache serves it. A pipe or FIFO is read.
class MappedFile {
 public:
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ByteView view() const {
    if (!addr_) return ByteView(owned_.data(), owned_.size());  // a stream's bytes, read
    ByteView b{static_cast<const uint8_t*>(addr_), size_};
    b.mapped = true;
    return b;
  }

 private:
  void* addr_ = nullptr;
  size_t size_ = 0;
  std::vector<uint8_t> owned_;  // what a stream (a pipe, a FIFO) held: it cannot be mapped
};

using Bytes = std::vector<uint8_t, util::DefaultInitAllocator<uint8_t>>;

// A file's volumes and their data times: volume k at offset + k step, in `unit` ("" where the file names none).
struct SeriesTimes {
  int count = 1;
  double step = 1.0, offset = 0.0;
  std::string unit;
  std::vector<double> times;  // each frame's own time (a DICOM series' trigger times), else offset + k step
};

volume::Volume readFld(ByteView bytes, const std::string& name, LoadProgress* p);
std::vector<uint8_t> writeFld(const volume::Volume& v, const std::string& name);
// frame: volume k of a 4D NRRD (a fourth axis of kind time, list or domain); none: the first, with a warning.
volume::Volume readNrrd(ByteView bytes, const std::string& path, LoadProgress* p,
                        std::optional<int> frame = std::nullopt);
// A NRRD's volumes and their times (the fourth axis: axis mins + k spacings where given, else k; its unit), from the
// header alone. A 3D file: one.
SeriesTimes nrrdTimes(ByteView bytes, const std::string& path);
std::vector<uint8_t> writeNrrd(const volume::Volume& v);
// The header text (without the blank line that ends an attached header); dataFile "" for attached data.
std::string nrrdHeader(const volume::Volume& v, const std::string& dataFile);
// frame: volume k of a 4D image (an error past its last); none: the first, with a warning where there are more.
volume::Volume readNifti(const std::string& path, LoadProgress* p, std::optional<int> frame = std::nullopt);
// A NIfTI image's volumes and their times (toffset + k pixdim[4], pixdim[4] taken as 1 where it is not positive;
// the unit from xyzt_units: "s", "ms", "us" or ""), from the header alone.
SeriesTimes niftiTimes(const std::string& path);
std::vector<uint8_t> writeNifti(const volume::Volume& v);
// The 352 bytes before a float32 NIfTI-1 payload of `volumes` volumes of v's shape and geometry (a 4D image where
// volumes > 1: time step dt and first time toffset, in seconds).
std::vector<uint8_t> niftiHeader(const volume::Volume& v, int volumes, double toffset, double dt);
// gzip of the whole file (NIfTI's .nii.gz is a gzipped .nii).
std::vector<uint8_t> gzip(const std::vector<uint8_t>& bytes);
volume::Volume readMeta(ByteView bytes, const std::string& path, LoadProgress* p);
std::vector<uint8_t> writeMeta(const volume::Volume& v);
// The header text; dataFile is "LOCAL" for attached data.
std::string metaHeader(const volume::Volume& v, const std::string& dataFile);
volume::Volume readVti(ByteView bytes, const std::string& name, LoadProgress* p);
// The slab of planes z0..z1 (z1 < 0: the last) as its own file, its extent and origin those of the whole volume.
std::vector<uint8_t> writeVti(const volume::Volume& v, int z0 = 0, int z1 = -1);
// A parallel image (.pvti): its pieces' .vti files (relative to the .pvti's folder) assembled into one volume.
volume::Volume readPvti(ByteView bytes, const std::string& path, LoadProgress* p);
// Legacy .vtk: the array named `array`, or the first scalar point array when it is "".
volume::Volume readVtkLegacy(ByteView bytes, const std::string& name, const std::string& array, LoadProgress* p);
std::vector<uint8_t> writeVtkLegacy(const volume::Volume& v);
// A 3D .npy (Z, Y, X): 8- and 16-bit voxels kept in their type, the rest float32, either order and byte order.
volume::Volume readNpyVolume(const std::string& path, LoadProgress* p);
// Writes 8- and 16-bit voxels in their type, the others as float32.
void writeNpyVolume(const std::string& path, const volume::Volume& v);
// A DICOM series (a folder, or a file of it): the series `uid`, or the file's, or the largest. Not written.
// DICOM Part 10: "DICM" after a 128-byte preamble (files of a series often have no extension).
bool isDicomFile(const std::string& path);
// Frame `frame` of the series (a series in time: DICOM's temporal positions; 0 otherwise).
volume::Volume readDicom(const std::string& path, const std::string& uid, LoadProgress* p, int frame = 0);
// The frames in time of the folder's (or file's) series `uid` ("": the file's, else the largest): one unless slices
// share a position and a Temporal Position Identifier or Trigger Time tells them apart (times in ms from the
// latter).
SeriesTimes dicomTimes(const std::string& path, const std::string& uid);

// Helpers of the text headers.
std::string trim(const std::string& s);
std::vector<std::string> splitWords(const std::string& s);
int parseInt(const std::string& s, const std::string& name, const std::string& what);
float parseFloat(const std::string& s, const std::string& name, const std::string& what);
// Maps the n bytes at bytes[offset...] of a mapped file in one go (after the memory check: the header alone is
// read before it); nothing for other bytes.
void populate(ByteView bytes, size_t offset, size_t n);
// Decodes `count` voxels from bytes[offset...], checking the size and the memory first.
void decodeAt(ByteView bytes, size_t offset, size_t count, VoxelType t, bool bigEndian, volume::Volume& v,
              LoadProgress* p, const std::string& name);
// Inflates `count` voxels from the zlib or gzip stream at bytes[offset...] and decodes them (8- and 16-bit ones
// straight into the volume's storage): those after the decompressed data's first `skip` bytes, or its last ones
// with skip -1 (detail::inflateInto).
void inflateAt(ByteView bytes, size_t offset, size_t count, VoxelType t, bool bigEndian, volume::Volume& v,
               LoadProgress* p, const std::string& name, long long skip = 0, size_t after = 0);
// The raw file next to a header (.nhdr / .mhd data file), relative to the header's folder.
std::string siblingPath(const std::string& header, const std::string& file);
// Appends the bytes of a float32 little-endian array.
void appendFloats(std::vector<uint8_t>& out, const float* data, size_t n);

}  // namespace vislab::io::formats
