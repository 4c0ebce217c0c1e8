#pragma once
// Private to core/src/io: one reader and writer per volume format.
#include <map>
#include <string>
#include <vector>

#include "vislab/io/volume_io.h"

namespace vislab::io::formats {

volume::Volume readFld(const std::vector<uint8_t>& bytes, const std::string& name, LoadProgress* p);
std::vector<uint8_t> writeFld(const volume::Volume& v, const std::string& name);
volume::Volume readNrrd(const std::vector<uint8_t>& bytes, const std::string& path, LoadProgress* p);
std::vector<uint8_t> writeNrrd(const volume::Volume& v);
volume::Volume readNifti(const std::string& path, LoadProgress* p);
std::vector<uint8_t> writeNifti(const volume::Volume& v);
volume::Volume readMeta(const std::vector<uint8_t>& bytes, const std::string& path, LoadProgress* p);
std::vector<uint8_t> writeMeta(const volume::Volume& v);
volume::Volume readVti(const std::vector<uint8_t>& bytes, const std::string& name, LoadProgress* p);
std::vector<uint8_t> writeVti(const volume::Volume& v);

// Helpers of the text headers.
std::string trim(const std::string& s);
std::vector<std::string> splitWords(const std::string& s);
int parseInt(const std::string& s, const std::string& name, const std::string& what);
float parseFloat(const std::string& s, const std::string& name, const std::string& what);
// Decodes `count` voxels from bytes[offset...], checking the size first.
void decodeAt(const std::vector<uint8_t>& bytes, size_t offset, size_t count, VoxelType t, bool bigEndian,
              volume::Volume& v, LoadProgress* p, const std::string& name);
// The raw file next to a header (.nhdr / .mhd data file), relative to the header's folder.
std::string siblingPath(const std::string& header, const std::string& file);
// Appends the bytes of a float32 little-endian array.
void appendFloats(std::vector<uint8_t>& out, const std::vector<float>& data);

}  // namespace vislab::io::formats
