#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vislab/util/default_init_allocator.h"
#include "vislab/volume/volume.h"

namespace vislab::io {

// Shared between a loading thread and its caller: how far the read is, a request to stop, and what the memory
// check before the voxels are allocated counts besides them.
struct LoadProgress {
  std::atomic<float> fraction{0.0f};         // 0..1
  std::atomic<bool> cancel{false};           // set by the GUI; the reader then throws vislab::Error("...", "cancelled")
  std::atomic<const char*> step{"reading"};  // what runs now, for a progress line ("reading", "gradients", ...)
  uint64_t available = 0;  // bytes the volume may use; 0: util::availableMemory() when the reader asks
  // The bytes the caller will allocate beside the voxels for a volume of these dims whose voxels take bytesPerVoxel
  // each as held (4: float32; 1 or 2: their native type), its helpers.
  std::function<uint64_t(glm::ivec3, size_t bytesPerVoxel)> helperBytes;
};

// Voxel types of the file formats.
enum class VoxelType { U8, I8, U16, I16, U32, I32, F32, F64 };
size_t voxelTypeSize(VoxelType t);
const char* voxelTypeName(VoxelType t);                // "uint8", "int16", "float32", ...
VoxelType voxelTypeFromName(const std::string& name);  // the names above; throws otherwise

// What the user says about a file beyond its path.
struct ReadOptions {
  std::string
      array;  // the array of a file with several (.vtk), or a DICOM folder's series UID; "": the first / largest
  std::optional<glm::dvec3> spacing;  // replaces the file's spacing (for .npy and raw, which have none)
  std::optional<glm::dvec3> origin;   // replaces the file's origin
  std::optional<int> frame;           // the volume of a file holding several (a 4D NIfTI's t index)
};

// Reads a volume by its format (io/volume_format.h: by extension), a DICOM series (a folder,
// a .dcm file or a file with the DICM magic: its folder's series), or "builtin:NAME[:SIZE]". Every size in a header is
// checked against overflow, the 2^31-voxel limit and the file size before anything is allocated. Errors:
// vislab::Error("<file>", "<why>").
volume::Volume readVolume(const std::string& path, LoadProgress* progress = nullptr, const ReadOptions& options = {});
// What writing g to `path` would lose ("" when the format keeps all of it): npy keeps no geometry, .fld and
// legacy .vtk no direction, .vti and .vtk no anatomical frame.
std::string geometryLoss(const std::string& path, const volume::Geometry& g);
// Raw voxels: dims and type given by the user (the GUI's raw dialog), starting at headerBytes.
volume::Volume readRaw(const std::string& path, glm::ivec3 dims, VoxelType type, bool bigEndian = false,
                       size_t headerBytes = 0, LoadProgress* progress = nullptr);
// Writes a volume by its format (the writable rows of io/volume_format.h; .fld stores byte or short when the values
// allow it, .npy 8- and 16-bit voxels in their type, the others float32). Written through a temporary file and rename.
void writeVolume(const std::string& path, const volume::Volume& v);
// The bytes writeVolume holds in memory beside a dims volume (bytesPerVoxel each as held) while it writes `path`: a
// float32 copy of native voxels, the file's image (float32 voxels), and its compressed copy for .nii.gz; for .npy,
// which keeps 8- and 16-bit voxels in their type, the file's image alone.
uint64_t writeBufferBytes(const std::string& path, glm::ivec3 dims, size_t bytesPerVoxel = sizeof(float));

// A ParaView parallel image: `pieces` slabs along z, each its own .vti next to the .pvti (<stem>_<k>.vti), which
// ParaView's readers spread over MPI ranks. Neighbouring slabs share one plane of points (as VTK's pieces do), so
// the cells are covered exactly once. readVolume reads .pvti back.
void writePvti(const std::string& path, const volume::Volume& v, int pieces);
// The z extents [first, last] of those slabs: the dimZ - 1 cell layers split as evenly as possible; vislab::Error
// when pieces is outside 1..dimZ - 1.
std::vector<glm::ivec2> pieceExtents(int dimZ, int pieces);

// Internal helpers shared by the readers (declared here for the tests and fuzzers).
namespace detail {
// dims.x * dims.y * dims.z, or an error when a dim is < 1 or the product exceeds 2^31 voxels.
size_t checkedVoxelCount(glm::ivec3 dims, const std::string& name);
// Before the voxels of a dims volume are allocated (bytesPerVoxel each: 4 as float32, or their native type's size):
// vislab::Error(name, "needs .., .. available") when they, the reader's own `transientBytes` (an inflated payload,
// say) and the caller's helpers (p->helperBytes) would not fit in p->available (or util::availableMemory()).
void requireVoxelMemory(glm::ivec3 dims, uint64_t transientBytes, const LoadProgress* p, const std::string& name,
                        size_t bytesPerVoxel = sizeof(float));
// Converts count voxels of type t (little- or big-endian) to float; reports progress, honours cancel. releaseSource:
// src is a mapped file, whose pages are given back as they are decoded.
void decodeVoxels(const uint8_t* src, size_t count, VoxelType t, bool bigEndian, float* dst, LoadProgress* progress,
                  const std::string& name, bool releaseSource = false);
// True for the types a volume keeps as they are (volume::NativeVoxels): 8- and 16-bit integers.
bool keptNative(VoxelType t);
// Storage for count voxels of such a type in out (with its zero padding), for a reader to fill with the file's
// bytes (an inflated payload, say); null for the other types.
uint8_t* nativeStorage(volume::NativeVoxels& out, VoxelType t, size_t count);
// After a reader filled that storage: the bytes swapped where the file is big-endian, v's type and range set.
void finishNative(volume::Volume& v, VoxelType t, bool bigEndian);
// Copies count voxels of such a type (byte-swapped where big-endian) into out, with its padding; as decodeVoxels.
void decodeNative(const uint8_t* src, size_t count, VoxelType t, bool bigEndian, volume::NativeVoxels& out,
                  LoadProgress* progress, const std::string& name, bool releaseSource = false);
// Inflates a zlib or gzip stream and keeps `expected` bytes of it at out: those after its first `skip` bytes, where
// the stream must end `after` bytes later (a broken, shorter or longer stream is an error; `after`: a 4D payload's
// later frames), or with skip -1 its last `expected` bytes, however many precede them (NRRD's "byte skip: -1").
void inflateInto(const uint8_t* src, size_t n, uint8_t* out, size_t expected, const std::string& name,
                 long long skip = 0, size_t after = 0);
// The same into a buffer of its own.
std::vector<uint8_t, util::DefaultInitAllocator<uint8_t>> inflateExactly(const uint8_t* src, size_t n, size_t expected,
                                                                         const std::string& name, long long skip = 0,
                                                                         size_t after = 0);
// Lower-cased file extension including ".nii.gz" as one.
std::string extensionOf(const std::string& path);
}  // namespace detail

}  // namespace vislab::io
