#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace vislab::io {

// Encodes 8-bit RGBA (channels = 4) or RGB (3) or grey (1) pixels, row 0 at the top, as PNG (zlib deflate).
std::vector<uint8_t> encodePng(int width, int height, int channels, const uint8_t* pixels);
// Writes a PNG through a temporary file and rename; throws vislab::Error on failure.
void writePng(const std::string& path, int width, int height, int channels, const uint8_t* pixels);

// A decoded PNG: 8-bit RGBA, row 0 at the top.
struct Image {
  int width = 0;              // pixels
  int height = 0;             // pixels
  std::vector<uint8_t> rgba;  // width * height * 4 bytes
};
// Decodes the PNGs this project writes (8-bit, colour types 0/2/6, no interlace); throws otherwise.
Image decodePng(const std::vector<uint8_t>& bytes, const std::string& name);

}  // namespace vislab::io
