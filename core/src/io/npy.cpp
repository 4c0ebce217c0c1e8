#include "vislab/io/npy.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <regex>
#include <type_traits>

#include "vislab/util/error.h"

namespace vislab::io {

namespace {
// IEEE 754 binary16 to float (subnormals, infinities and NaN included).
float halfToFloat(uint16_t h) {
  const int sign = h >> 15, exponent = (h >> 10) & 0x1f, mantissa = h & 0x3ff;
  float v;
  if (exponent == 0)
    v = std::ldexp(static_cast<float>(mantissa), -24);
  else if (exponent == 31)
    v = mantissa ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
  else
    v = std::ldexp(static_cast<float>(mantissa + 1024), exponent - 25);
  return sign ? -v : v;
}

struct Half {  // a float16 element: its bits
  uint16_t bits;
};

template <typename T>
bool convert(const uint8_t* src, size_t n, bool swap, float* dst) {
  bool exact = true;
  for (size_t i = 0; i < n; ++i) {
    uint8_t b[sizeof(T)];
    std::memcpy(b, src + i * sizeof(T), sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    if constexpr (std::is_same_v<T, Half>) {
      dst[i] = halfToFloat(v.bits);
    } else {
      dst[i] = static_cast<float>(v);
      // 64-bit integers beyond 2^24 are rounded (the float's value compared as long double, which holds both)
      if constexpr (std::is_integral_v<T> && sizeof(T) == 8)
        exact = exact && static_cast<long double>(dst[i]) == static_cast<long double>(v);
    }
  }
  return exact;
}

// The dictionary's value of 'key' as written (up to the next comma outside parentheses), or "".
std::string headerValue(const std::string& header, const std::string& key) {
  const std::regex re("['\"]" + key + "['\"]\\s*:\\s*");
  std::smatch m;
  if (!std::regex_search(header, m, re)) return "";
  const size_t from = static_cast<size_t>(m.position(0) + m.length(0));
  int depth = 0;
  size_t i = from;
  for (; i < header.size(); ++i) {
    const char c = header[i];
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if ((c == ',' && depth == 0) || c == '}' || depth < 0) break;
  }
  return header.substr(from, i - from);
}

void parseDtype(const std::string& d, NpyHeader& h, const std::string& name) {
  static const std::regex re(R"(^([<>|=])([fiub])([1248])$)");
  std::smatch m;
  if (!std::regex_match(d, m, re))
    throw Error(name, "unsupported dtype '" + d + "' (float16/32/64, int8-64, uint8-64 or bool, either byte order)");
  h.kind = m[2].str()[0] == 'b' ? 'u' : m[2].str()[0];
  h.itemSize = static_cast<size_t>(m[3].str()[0] - '0');
  h.bigEndian = m[1] == ">" && h.itemSize > 1;
  if (h.kind == 'f' && h.itemSize == 1) throw Error(name, "unsupported dtype '" + d + "' (no 1-byte floats)");
  if (m[2] == "b" && h.itemSize != 1) throw Error(name, "unsupported dtype '" + d + "'");
}
}  // namespace

size_t NpyHeader::count() const {
  size_t n = 1;
  for (size_t d : shape) n *= d;
  return n;
}

std::string NpyHeader::typeName() const {
  const std::string bits = std::to_string(8 * itemSize);
  return kind == 'f' ? "float" + bits : kind == 'i' ? "int" + bits : "uint" + bits;
}

NpyHeader parseNpyHeader(const uint8_t* b, size_t n, const std::string& name) {
  if (n < 10 || std::memcmp(b, "\x93NUMPY", 6) != 0) throw Error(name, "not a .npy file (bad magic)");
  const int major = b[6];
  size_t headerLen = 0, start = 0;
  if (major == 1) {
    headerLen = b[8] | (b[9] << 8);
    start = 10;
  } else if (major == 2 || major == 3) {
    if (n < 12) throw Error(name, "truncated header");
    headerLen = b[8] | (b[9] << 8) | (b[10] << 16) | (static_cast<size_t>(b[11]) << 24);
    start = 12;
  } else {
    throw Error(name, "unsupported .npy version " + std::to_string(major));
  }
  if (headerLen > n - start) throw Error(name, "truncated header");
  const std::string header(reinterpret_cast<const char*>(b + start), headerLen);
  NpyHeader h;
  std::smatch m;
  if (!std::regex_search(header, m, std::regex(R"(['"]descr['"]\s*:\s*['"]([^'"]*)['"])")))
    throw Error(name, "header has no descr (structured dtypes are not read)");
  h.dtype = m[1];
  parseDtype(h.dtype, h, name);
  const std::string order = headerValue(header, "fortran_order");
  h.fortranOrder = order.find("True") != std::string::npos;
  const std::string shape = headerValue(header, "shape");
  if (shape.empty() || shape.find('(') == std::string::npos) throw Error(name, "header has no shape");
  size_t count = 1;
  static const std::regex digits(R"(\d+)");
  for (std::sregex_iterator it(shape.begin(), shape.end(), digits), end; it != end; ++it) {
    const std::string s = it->str();
    if (s.size() > 12) throw Error(name, "dimension too large");
    const size_t d = std::stoull(s);
    if (d != 0 && count > std::numeric_limits<size_t>::max() / 16 / d) throw Error(name, "array too large");
    h.shape.push_back(d);
    count *= d;
  }
  h.dataOffset = start + headerLen;
  if (count > (n - h.dataOffset) / h.itemSize)
    throw Error(name, "truncated data: header promises " + std::to_string(count * h.itemSize) + " bytes, file has " +
                          std::to_string(n - h.dataOffset));
  return h;
}

void fortranToC(const uint8_t* src, const std::vector<size_t>& shape, size_t itemSize, uint8_t* dst) {
  const size_t rank = shape.size();
  size_t count = 1;
  for (size_t d : shape) count *= d;
  if (count == 0) return;
  std::vector<size_t> stride(rank, 1), index(rank, 0);  // Fortran strides: the first index fastest
  for (size_t k = 1; k < rank; ++k) stride[k] = stride[k - 1] * shape[k - 1];
  size_t from = 0;
  for (size_t i = 0; i < count; ++i) {  // C order: the last index fastest, an odometer over the indices
    std::memcpy(dst + i * itemSize, src + from * itemSize, itemSize);
    for (size_t k = rank; k-- > 0;) {
      from += stride[k];
      if (++index[k] < shape[k]) break;
      from -= stride[k] * shape[k];
      index[k] = 0;
    }
  }
}

bool npyToFloat(const NpyHeader& h, const uint8_t* e, size_t n, float* dst) {
  const bool swap = h.bigEndian;
  switch (h.kind == 'f' ? 10 + h.itemSize : h.kind == 'i' ? 20 + h.itemSize : 30 + h.itemSize) {
    case 12:
      return convert<Half>(e, n, swap, dst);
    case 14:
      return convert<float>(e, n, swap, dst);
    case 18:
      return convert<double>(e, n, swap, dst);
    case 21:
      return convert<int8_t>(e, n, swap, dst);
    case 22:
      return convert<int16_t>(e, n, swap, dst);
    case 24:
      return convert<int32_t>(e, n, swap, dst);
    case 28:
      return convert<int64_t>(e, n, swap, dst);
    case 31:
      return convert<uint8_t>(e, n, swap, dst);
    case 32:
      return convert<uint16_t>(e, n, swap, dst);
    case 34:
      return convert<uint32_t>(e, n, swap, dst);
    default:
      return convert<uint64_t>(e, n, swap, dst);
  }
}

NpyArray parseNpy(const std::vector<uint8_t>& b, const std::string& name) {
  const NpyHeader h = parseNpyHeader(b.data(), b.size(), name);
  NpyArray a;
  a.dtype = h.dtype;
  a.shape = h.shape;
  const size_t count = h.count();
  const uint8_t* elements = b.data() + h.dataOffset;
  std::vector<uint8_t> reordered;
  if (h.fortranOrder && h.shape.size() > 1) {
    reordered.resize(count * h.itemSize);
    fortranToC(elements, h.shape, h.itemSize, reordered.data());
    elements = reordered.data();
  }
  a.data.resize(count);
  a.inexact = !npyToFloat(h, elements, count, a.data.data());
  return a;
}

NpyArray readNpy(const std::string& path) {
  return parseNpy(readFileBytes(path), path);
}

void writeNpyElements(const std::string& path, const std::vector<size_t>& shape, const std::string& descr,
                      const void* data, size_t itemSize) {
  std::string dims;
  size_t count = 1;
  for (size_t d : shape) {
    dims += std::to_string(d) + ", ";
    count *= d;
  }
  if (shape.size() > 1) dims.resize(dims.size() - 2);
  std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (" + dims + "), }";
  const size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header.push_back('\n');
  std::vector<uint8_t> out(10 + header.size() + count * itemSize);
  std::memcpy(out.data(), "\x93NUMPY\x01\x00", 8);
  out[8] = static_cast<uint8_t>(header.size() & 0xff);
  out[9] = static_cast<uint8_t>(header.size() >> 8);
  std::memcpy(out.data() + 10, header.data(), header.size());
  if (count) std::memcpy(out.data() + 10 + header.size(), data, count * itemSize);
  writeFileAtomic(path, out.data(), out.size());
}

void writeNpy(const std::string& path, const std::vector<size_t>& shape, const float* data) {
  writeNpyElements(path, shape, "<f4", data, sizeof(float));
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
