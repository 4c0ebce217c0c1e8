#include "vislab/io/shadertoy_volume.h"

#include <cstring>

#include "vislab/io/npy.h"
#include "vislab/util/error.h"

namespace vislab::io {

namespace {
uint32_t u32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}
void put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
constexpr size_t kHeader = 20;
}  // namespace

ChannelVolume parseShadertoyVolume(const std::vector<uint8_t>& b, const std::string& name) {
  if (b.size() < kHeader) throw Error(name, "not a shadertoy.com volume: shorter than its 20-byte header");
  ChannelVolume v;
  const uint32_t x = u32(&b[4]), y = u32(&b[8]), z = u32(&b[12]);
  v.channels = b[16];
  const unsigned format = b[18] | b[19] << 8;
  if (x < 1 || y < 1 || z < 1 || x > 4096 || y > 4096 || z > 4096)
    throw Error(name, "volume sizes " + std::to_string(x) + " x " + std::to_string(y) + " x " + std::to_string(z) +
                          " are not 1..4096 each");
  if (v.channels < 1 || v.channels > 4) throw Error(name, std::to_string(v.channels) + " channels (1 to 4 are read)");
  if (format != 0 && format != 10)
    throw Error(name, "texel format " + std::to_string(format) + " (0: 8-bit, 10: float32 are read)");
  v.isFloat = format == 10;
  v.dims = {static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)};
  const uint64_t values = static_cast<uint64_t>(x) * y * z * static_cast<uint64_t>(v.channels);
  const uint64_t need = values * (v.isFloat ? 4 : 1);
  if (b.size() - kHeader < need)
    throw Error(name, "truncated: the header promises " + std::to_string(need) + " bytes of texels, the file has " +
                          std::to_string(b.size() - kHeader));
  if (v.isFloat) {
    v.floats.resize(static_cast<size_t>(values));
    std::memcpy(v.floats.data(), b.data() + kHeader, static_cast<size_t>(need));  // little-endian, as x86 and ARM
  } else {
    v.bytes.assign(b.begin() + kHeader, b.begin() + static_cast<std::ptrdiff_t>(kHeader + need));
  }
  return v;
}

ChannelVolume readShadertoyVolume(const std::string& path) {
  return parseShadertoyVolume(readFileBytes(path), path);
}

std::vector<uint8_t> shadertoyVolumeBytes(const ChannelVolume& v) {
  std::vector<uint8_t> out = {'B', 'I', 'N', 0};
  put32(out, static_cast<uint32_t>(v.dims.x));
  put32(out, static_cast<uint32_t>(v.dims.y));
  put32(out, static_cast<uint32_t>(v.dims.z));
  out.push_back(static_cast<uint8_t>(v.channels));
  out.push_back(0);
  out.push_back(v.isFloat ? 10 : 0);
  out.push_back(0);
  if (v.isFloat) {
    const size_t at = out.size();
    out.resize(at + v.floats.size() * 4);
    std::memcpy(out.data() + at, v.floats.data(), v.floats.size() * 4);
  } else {
    out.insert(out.end(), v.bytes.begin(), v.bytes.end());
  }
  return out;
}

}  // namespace vislab::io
