#include "vislab/io/npy.h"

#include <cstring>
#include <limits>
#include <regex>

#include "vislab/util/error.h"

namespace vislab::io {

namespace {
template <typename T>
void convert(const uint8_t* src, size_t n, float* dst) {
  for (size_t i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, src + i * sizeof(T), sizeof(T));
    dst[i] = static_cast<float>(v);
  }
}

size_t dtypeSize(const std::string& d) {
  static const char* kinds[] = {"<f4", "<f8", "|i1", "|u1", "<i2", "<u2", "<i4", "<u4", "<i1", "<u1"};
  static const size_t sizes[] = {4, 8, 1, 1, 2, 2, 4, 4, 1, 1};
  for (size_t i = 0; i < std::size(kinds); ++i)
    if (d == kinds[i]) return sizes[i];
  return 0;
}

void convertAll(const std::string& d, const uint8_t* src, size_t n, float* dst) {
  if (d == "<f4")
    convert<float>(src, n, dst);
  else if (d == "<f8")
    convert<double>(src, n, dst);
  else if (d == "|i1" || d == "<i1")
    convert<int8_t>(src, n, dst);
  else if (d == "|u1" || d == "<u1")
    convert<uint8_t>(src, n, dst);
  else if (d == "<i2")
    convert<int16_t>(src, n, dst);
  else if (d == "<u2")
    convert<uint16_t>(src, n, dst);
  else if (d == "<i4")
    convert<int32_t>(src, n, dst);
  else
    convert<uint32_t>(src, n, dst);
}
}  // namespace

NpyArray parseNpy(const std::vector<uint8_t>& b, const std::string& name) {
  if (b.size() < 10 || std::memcmp(b.data(), "\x93NUMPY", 6) != 0) throw Error(name, "not a .npy file (bad magic)");
  const int major = b[6];
  size_t headerLen = 0, start = 0;
  if (major == 1) {
    headerLen = b[8] | (b[9] << 8);
    start = 10;
  } else if (major == 2 || major == 3) {
    if (b.size() < 12) throw Error(name, "truncated header");
    headerLen = b[8] | (b[9] << 8) | (b[10] << 16) | (static_cast<size_t>(b[11]) << 24);
    start = 12;
  } else {
    throw Error(name, "unsupported .npy version " + std::to_string(major));
  }
  if (headerLen > b.size() - start) throw Error(name, "truncated header");
  const std::string header(reinterpret_cast<const char*>(b.data() + start), headerLen);
  std::smatch m;
  NpyArray a;
  if (!std::regex_search(header, m, std::regex(R"('descr'\s*:\s*'([^']*)')"))) throw Error(name, "header has no descr");
  a.dtype = m[1];
  const size_t elem = dtypeSize(a.dtype);
  if (elem == 0)
    throw Error(name, "unsupported dtype '" + a.dtype + "' (use float32, float64 or a little-endian integer)");
  if (std::regex_search(header, m, std::regex(R"('fortran_order'\s*:\s*True)")))
    throw Error(name, "Fortran-ordered arrays are not supported (save with C order)");
  if (!std::regex_search(header, m, std::regex(R"('shape'\s*:\s*\(([^)]*)\))")))
    throw Error(name, "header has no shape");
  const std::string dims = m[1];
  size_t count = 1;
  static const std::regex digits(R"(\d+)");
  for (std::sregex_iterator it(dims.begin(), dims.end(), digits), end; it != end; ++it) {
    const std::string s = it->str();
    if (s.size() > 12) throw Error(name, "dimension too large");
    const size_t d = std::stoull(s);
    if (d != 0 && count > std::numeric_limits<size_t>::max() / 16 / d) throw Error(name, "array too large");
    a.shape.push_back(d);
    count *= d;
  }
  const size_t dataStart = start + headerLen;
  if (count > (b.size() - dataStart) / elem)
    throw Error(name, "truncated data: header promises " + std::to_string(count * elem) + " bytes, file has " +
                          std::to_string(b.size() - dataStart));
  a.data.resize(count);
  convertAll(a.dtype, b.data() + dataStart, count, a.data.data());
  return a;
}

NpyArray readNpy(const std::string& path) {
  return parseNpy(readFileBytes(path), path);
}

void writeNpy(const std::string& path, const std::vector<size_t>& shape, const float* data) {
  std::string dims;
  size_t count = 1;
  for (size_t d : shape) {
    dims += std::to_string(d) + ", ";
    count *= d;
  }
  if (shape.size() > 1) dims.resize(dims.size() - 2);
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + dims + "), }";
  const size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header.push_back('\n');
  std::vector<uint8_t> out(10 + header.size() + count * 4);
  std::memcpy(out.data(), "\x93NUMPY\x01\x00", 8);
  out[8] = static_cast<uint8_t>(header.size() & 0xff);
  out[9] = static_cast<uint8_t>(header.size() >> 8);
  std::memcpy(out.data() + 10, header.data(), header.size());
  if (count) std::memcpy(out.data() + 10 + header.size(), data, count * 4);
  writeFileAtomic(path, out.data(), out.size());
}

field::ScalarGrid gridFromNpy(const NpyArray& a, const std::string& name) {
  if (a.shape.size() != 2)
    throw Error(name, "expected a 2D array (rows, cols), got " + std::to_string(a.shape.size()) + "D");
  if (a.shape[0] == 0 || a.shape[1] == 0) throw Error(name, "the array is empty");
  if (a.shape[0] > (1u << 20) || a.shape[1] > (1u << 20)) throw Error(name, "array too large for a 2D field");
  field::ScalarGrid g(static_cast<int>(a.shape[1]), static_cast<int>(a.shape[0]));
  g.data = a.data;
  return g;
}

void writeGridNpy(const std::string& path, const field::ScalarGrid& g) {
  writeNpy(path, {static_cast<size_t>(g.height), static_cast<size_t>(g.width)}, g.data.data());
}

}  // namespace vislab::io
