#pragma once
// shadertoy.com's volume inputs (the 3D textures its "volume" channels read, e.g. the 32^3 Grey and RGBA Noise3D):
// a 20-byte little-endian header (a 4-byte signature, the x, y and z sizes as uint32, the channel count as uint8, a
// layout byte, the format as uint16: 0 for 8-bit channels, 10 for float32), then the texels, x fastest.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace vislab::io {

// A volume of 1 to 4 channels per texel, as a 3D texture takes it.
struct ChannelVolume {
  glm::ivec3 dims{0};
  int channels = 1;
  bool isFloat = false;        // float32 channels (format 10), else 8-bit
  std::vector<uint8_t> bytes;  // 8-bit texels, dims x channels of them
  std::vector<float> floats;   // float texels
};

// Parses a .bin volume; throws vislab::Error(name, why) for a short or inconsistent file.
ChannelVolume parseShadertoyVolume(const std::vector<uint8_t>& bytes, const std::string& name);
ChannelVolume readShadertoyVolume(const std::string& path);
// The file's bytes for v (signature "BIN\0", layout 0).
std::vector<uint8_t> shadertoyVolumeBytes(const ChannelVolume& v);

}  // namespace vislab::io
