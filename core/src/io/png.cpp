#include "vislab/io/png.h"

#include <zlib.h>

#include <cstdlib>
#include <cstring>

#include "vislab/io/npy.h"
#include "vislab/util/error.h"

namespace vislab::io {

namespace {
void put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<uint8_t>(v >> s));
}
uint32_t get32(const uint8_t* p) {
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | p[3];
}

// A PNG chunk: length, type, data, CRC-32 over type and data (PNG spec, section 5.3).
void chunk(std::vector<uint8_t>& out, const char* type, const uint8_t* data, size_t n) {
  put32(out, static_cast<uint32_t>(n));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  if (n) out.insert(out.end(), data, data + n);
  put32(out, static_cast<uint32_t>(crc32(0, out.data() + start, static_cast<uInt>(n + 4))));
}
}  // namespace

std::vector<uint8_t> encodePng(int w, int h, int channels, const uint8_t* px) {
  if (w <= 0 || h <= 0 || (channels != 1 && channels != 3 && channels != 4))
    throw Error("png", "bad image size or channels");
  const size_t row = static_cast<size_t>(w) * channels;
  std::vector<uint8_t> raw((row + 1) * h);
  for (int y = 0; y < h; ++y) {
    raw[y * (row + 1)] = 0;  // filter type None
    std::memcpy(&raw[y * (row + 1) + 1], px + y * row, row);
  }
  uLongf zsize = compressBound(static_cast<uLong>(raw.size()));
  std::vector<uint8_t> z(zsize);
  if (compress2(z.data(), &zsize, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw Error("png", "deflate failed");
  std::vector<uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  uint8_t ihdr[13];
  const uint32_t W = static_cast<uint32_t>(w), H = static_cast<uint32_t>(h);
  for (int i = 0; i < 4; ++i) {
    ihdr[i] = static_cast<uint8_t>(W >> (24 - 8 * i));
    ihdr[4 + i] = static_cast<uint8_t>(H >> (24 - 8 * i));
  }
  ihdr[8] = 8;
  ihdr[9] = channels == 4 ? 6 : channels == 3 ? 2 : 0;
  ihdr[10] = ihdr[11] = ihdr[12] = 0;
  chunk(out, "IHDR", ihdr, 13);
  chunk(out, "IDAT", z.data(), zsize);
  chunk(out, "IEND", nullptr, 0);
  return out;
}

void writePng(const std::string& path, int w, int h, int channels, const uint8_t* px) {
  const auto bytes = encodePng(w, h, channels, px);
  writeFileAtomic(path, bytes.data(), bytes.size());
}

Image decodePng(const std::vector<uint8_t>& b, const std::string& name) {
  static const uint8_t sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 8 || std::memcmp(b.data(), sig, 8) != 0) throw Error(name, "not a PNG file");
  size_t pos = 8;
  int w = 0, h = 0, ctype = -1;
  std::vector<uint8_t> z;
  while (pos + 12 <= b.size()) {
    const uint32_t n = get32(&b[pos]);
    if (n > b.size() - pos - 12) throw Error(name, "truncated PNG chunk");
    const char* type = reinterpret_cast<const char*>(&b[pos + 4]);
    const uint8_t* d = &b[pos + 8];
    if (!std::memcmp(type, "IHDR", 4) && n >= 13) {
      w = static_cast<int>(get32(d));
      h = static_cast<int>(get32(d + 4));
      if (d[8] != 8 || d[12] != 0) throw Error(name, "only 8-bit non-interlaced PNGs are supported");
      ctype = d[9];
    } else if (!std::memcmp(type, "IDAT", 4)) {
      z.insert(z.end(), d, d + n);
    } else if (!std::memcmp(type, "IEND", 4)) {
      break;
    }
    pos += 12 + n;
  }
  const int ch = ctype == 6 ? 4 : ctype == 2 ? 3 : ctype == 0 ? 1 : 0;
  if (!ch || w <= 0 || h <= 0 || w > 65536 || h > 65536) throw Error(name, "unsupported PNG colour type or size");
  const size_t row = static_cast<size_t>(w) * ch;
  std::vector<uint8_t> raw((row + 1) * h);
  uLongf rawSize = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &rawSize, z.data(), static_cast<uLong>(z.size())) != Z_OK || rawSize != raw.size())
    throw Error(name, "corrupt PNG data");
  Image img{w, h, std::vector<uint8_t>(static_cast<size_t>(w) * h * 4)};
  std::vector<uint8_t> prev(row, 0), cur(row);
  for (int y = 0; y < h; ++y) {
    const uint8_t f = raw[y * (row + 1)];
    const uint8_t* src = &raw[y * (row + 1) + 1];
    for (size_t i = 0; i < row; ++i) {
      const int a = i >= static_cast<size_t>(ch) ? cur[i - ch] : 0, up = prev[i],
                c = i >= static_cast<size_t>(ch) ? prev[i - ch] : 0;
      int v = src[i];
      if (f == 1)
        v += a;
      else if (f == 2)
        v += up;
      else if (f == 3)
        v += (a + up) / 2;
      else if (f == 4) {  // Paeth predictor (PNG spec 9.4)
        const int p = a + up - c, pa = std::abs(p - a), pb = std::abs(p - up), pc = std::abs(p - c);
        v += (pa <= pb && pa <= pc) ? a : pb <= pc ? up : c;
      }
      cur[i] = static_cast<uint8_t>(v);
    }
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < 4; ++k)
        img.rgba[(static_cast<size_t>(y) * w + x) * 4 + k] = k < ch ? cur[x * ch + k] : (k == 3 ? 255 : cur[x * ch]);
    if (ch == 1)
      for (int x = 0; x < w; ++x) img.rgba[(static_cast<size_t>(y) * w + x) * 4 + 3] = 255;
    std::swap(prev, cur);
  }
  return img;
}

}  // namespace vislab::io
