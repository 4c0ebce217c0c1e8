#pragma once
// The volume file formats, one row each: the one place a format is declared. readVolume's and writeVolume's
// dispatch, geometryLoss, the file browser's filter, the command line's help, the fuzz targets and the robustness
// tests' inputs all come from this table.
#include <string>
#include <vector>

#include "vislab/io/volume_io.h"

namespace vislab::io {

struct VolumeFormat {
  using Read = volume::Volume (*)(const std::string& path, LoadProgress* progress, const ReadOptions& options);
  using Write = void (*)(const std::string& path, const volume::Volume& v);
  const char* name;                     // "NRRD"
  std::vector<std::string> extensions;  // lower case, ".nii.gz" as one
  Read read;
  Write write = nullptr;      // null: read only (writeVolume refuses it)
  bool spacing = true;        // keeps spacing and origin
  bool direction = true;      // keeps the index axes' direction
  bool anatomical = true;     // keeps the anatomical frame (the world is RAS or LPS, not plain coordinates)
  bool singleFile = true;     // one file holds everything (the fuzz targets write one): no folder, no pieces
  bool nativeVoxels = false;  // writes 8- and 16-bit voxels in their type (the others get a float32 copy)
};

// Every format, in the order help texts list them.
const std::vector<VolumeFormat>& volumeFormats();
// The format whose extensions hold path's (detail::extensionOf), or null.
const VolumeFormat* formatOf(const std::string& path);
// The endings of the formats readVolume reads, or (writable) of those writeVolume writes, in table order.
std::vector<std::string> formatExtensions(bool writable);
// The same as one line: ".fld .nrrd .nhdr ...", for help texts and messages.
std::string extensionList(bool writable);

}  // namespace vislab::io
