#pragma once
// Bytes of files written by hand for the reader tests: a gzip stream, a .npy as np.save writes it, the 3 x 2 x 2
// int16 voxels x + 10 y + 100 z.
#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

namespace vislab::test {

// in as one gzip member (zlib's deflate, level 6).
inline std::vector<uint8_t> gzipBytes(const std::vector<uint8_t>& in) {
  z_stream zs{};
  std::vector<uint8_t> out(compressBound(static_cast<uLong>(in.size())) + 64);
  deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  zs.next_in = const_cast<Bytef*>(in.data());
  zs.avail_in = static_cast<uInt>(in.size());
  zs.next_out = out.data();
  zs.avail_out = static_cast<uInt>(out.size());
  deflate(&zs, Z_FINISH);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

// A .npy v1.0 file: the header dict padded to 64 bytes (numpy's format), then the n bytes at data.
inline std::vector<uint8_t> handNpy(const std::string& descr, const std::string& shape, const void* data, size_t n,
                                    bool fortran = false) {
  std::string h =
      "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") + ", 'shape': " + shape + ", }";
  while ((10 + h.size() + 1) % 64) h += ' ';
  h += '\n';
  std::vector<uint8_t> b = {
      0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, static_cast<uint8_t>(h.size() & 255), static_cast<uint8_t>(h.size() >> 8)};
  b.insert(b.end(), h.begin(), h.end());
  const auto* d = static_cast<const uint8_t*>(data);
  b.insert(b.end(), d, d + n);
  return b;
}

// 3 x 2 x 2 voxels of value x + 10 y + 100 z, as int16 little-endian bytes.
inline std::vector<uint8_t> int16Voxels() {
  std::vector<uint8_t> b;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) {
        const auto v = static_cast<uint16_t>(x + 10 * y + 100 * z);
        b.push_back(static_cast<uint8_t>(v & 0xff));
        b.push_back(static_cast<uint8_t>(v >> 8));
      }
  return b;
}

}  // namespace vislab::test
