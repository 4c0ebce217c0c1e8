// VTK XML arrays' binary layouts (vtk_xml_data.h).
#include "vtk_xml_data.h"

#include <algorithm>
#include <cstring>
#include <regex>

#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

namespace vislab::io::formats {

namespace {
int base64Value(uint8_t c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

// Header word i of h (header_type wide, in the file's byte order).
uint64_t word(const std::vector<uint8_t>& h, size_t i, const VtkBinaryLayout& l) {
  uint8_t b[8] = {};
  std::memcpy(b, h.data() + i * l.headerBytes, l.headerBytes);
  if (l.bigEndian) std::reverse(b, b + l.headerBytes);
  uint64_t v = 0;
  for (size_t k = l.headerBytes; k-- > 0;) v = v << 8 | b[k];
  return v;
}

// `bytes` bytes at src: raw as they are (advancing `at`), or a base64 run decoded.
std::vector<uint8_t> take(const uint8_t* src, size_t n, bool base64, size_t& at, size_t bytes,
                          const std::string& name) {
  std::vector<uint8_t> out;
  if (base64) {
    size_t used = 0;
    if (!decodeBase64(src + at, n - at, bytes, out, used)) throw Error(name, "broken or truncated base64 data");
    at += used;
    return out;
  }
  if (n - at < bytes) throw Error(name, "truncated binary data");
  out.assign(src + at, src + at + bytes);
  at += bytes;
  return out;
}

// zlib blocks: the header's counts checked against the values expected, then each block inflated to its size.
std::vector<uint8_t> inflateBlocks(const uint8_t* src, size_t n, bool base64, const VtkBinaryLayout& l, size_t expected,
                                   const std::string& name) {
  size_t at = 0;
  const auto first = take(src, n, base64, at, 3 * l.headerBytes, name);  // blocks, block size, last block's size
  const uint64_t blocks = word(first, 0, l), blockSize = word(first, 1, l), last = word(first, 2, l);
  const uint64_t total = blocks == 0 ? 0 : (blocks - 1) * blockSize + (last ? last : blockSize);
  if (blocks > (1u << 24) || blockSize > (uint64_t{1} << 32) || total != expected)
    throw Error(name, "compressed array header says " + std::to_string(total) + " bytes, the array needs " +
                          std::to_string(expected));
  at = 0;  // base64: the header was encoded as one run, so decode it whole
  const auto header = take(src, n, base64, at, (3 + blocks) * l.headerBytes, name);
  std::vector<uint64_t> sizes(blocks);
  uint64_t packed = 0;
  for (uint64_t b = 0; b < blocks; ++b) packed += sizes[b] = word(header, 3 + b, l);
  if (!base64 && packed > n - at) throw Error(name, "truncated compressed data");
  const auto data = take(src, n, base64, at, packed, name);
  std::vector<uint8_t> out(expected);
  size_t from = 0, to = 0;
  for (uint64_t b = 0; b < blocks; ++b) {
    const size_t size = b + 1 == blocks && last ? last : blockSize;
    detail::inflateInto(data.data() + from, sizes[b], out.data() + to, size, name);
    from += sizes[b], to += size;
  }
  return out;
}
}  // namespace

bool decodeBase64(const uint8_t* text, size_t n, size_t bytes, std::vector<uint8_t>& out, size_t& used) {
  out.clear();
  out.reserve(bytes + 2);
  size_t i = 0;
  while (out.size() < bytes) {
    int group[4], got = 0;
    while (got < 4 && i < n) {
      const uint8_t c = text[i++];
      if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
      group[got++] = c == '=' ? -2 : base64Value(c);
      if (group[got - 1] == -1) return false;
    }
    if (got < 4 || group[0] < 0 || group[1] < 0) return false;
    out.push_back(static_cast<uint8_t>(group[0] << 2 | group[1] >> 4));
    if (group[2] >= 0) out.push_back(static_cast<uint8_t>((group[1] & 15) << 4 | group[2] >> 2));
    if (group[2] >= 0 && group[3] >= 0) out.push_back(static_cast<uint8_t>((group[2] & 3) << 6 | group[3]));
    if (group[2] < 0 || group[3] < 0) break;  // padding ends the run
  }
  used = i;
  if (out.size() < bytes) return false;
  out.resize(bytes);
  return true;
}

std::vector<uint8_t> vtkArrayBytes(const uint8_t* src, size_t n, bool base64, const VtkBinaryLayout& layout,
                                   size_t expected, const std::string& name) {
  if (layout.compressed) return inflateBlocks(src, n, base64, layout, expected, name);
  size_t at = 0;  // uncompressed, the byte count and the values are one base64 run
  auto all = take(src, n, base64, at, layout.headerBytes + expected, name);
  if (word(all, 0, layout) != expected)
    throw Error(name, "the array's byte count is " + std::to_string(word(all, 0, layout)) + ", its sizes need " +
                          std::to_string(expected));
  all.erase(all.begin(), all.begin() + static_cast<long>(layout.headerBytes));
  return all;
}

std::string xmlAttr(const std::string& tag, const std::string& name) {
  const std::regex re("\\b" + name + "\\s*=\\s*\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(tag, m, re) ? m[1].str() : "";
}

std::string xmlTag(const std::string& head, const std::string& name, size_t& at) {
  at = head.find("<" + name);
  if (at == std::string::npos) return "";
  const auto end = head.find('>', at);
  return end == std::string::npos ? "" : head.substr(at, end - at + 1);
}

}  // namespace vislab::io::formats
