#include "vislab/util/memory.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>

#include "vislab/util/error.h"

namespace vislab::util {

std::optional<uint64_t> parseByteSize(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  double x = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  if (r.ec != std::errc() || !(x >= 0) || !std::isfinite(x)) return std::nullopt;
  std::string unit(r.ptr, s.data() + s.size());
  unit.erase(0, unit.find_first_not_of(' '));  // "3 GB"
  for (auto& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (unit.size() > 1 && unit.back() == 'B') unit.pop_back();  // "GB", "B"
  if (unit.size() > 1 && unit.back() == 'I') unit.pop_back();  // "GiB"
  static constexpr std::string_view kUnits = "KMGT";
  double scale = 1;
  if (unit == "B") unit.clear();
  if (!unit.empty()) {
    const auto at = unit.size() == 1 ? kUnits.find(unit[0]) : std::string_view::npos;
    if (at == std::string_view::npos) return std::nullopt;
    scale = std::ldexp(1.0, 10 * static_cast<int>(at + 1));
  }
  const double bytes = std::round(x * scale);
  if (bytes >= 1.8e19) return std::nullopt;
  return static_cast<uint64_t>(bytes);
}

std::string formatBytes(uint64_t bytes) {
  static const char* kUnits[] = {"KiB", "MiB", "GiB", "TiB"};
  if (bytes < 1024) return std::to_string(bytes) + " B";
  double x = static_cast<double>(bytes) / 1024;
  int u = 0;
  while (x >= 1024 && u < 3) x /= 1024, ++u;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %s", x, kUnits[u]);
  return buf;
}

namespace {
// The first number of a file such as /sys/fs/cgroup/memory.max ("max" and a missing file: nullopt).
std::optional<uint64_t> readNumber(const char* path) {
  std::ifstream f(path);
  uint64_t v = 0;
  if (f >> v) return v;
  return std::nullopt;
}

std::optional<uint64_t> memAvailable() {
  std::ifstream f("/proc/meminfo");
  std::string key;
  uint64_t kb = 0;
  std::string unit;
  while (f >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024;
  return std::nullopt;
}
}  // namespace

uint64_t availableMemory() {
  if (const char* limit = std::getenv("VISLAB_MEMORY_LIMIT"); limit && *limit) {
    const auto v = parseByteSize(limit);
    if (!v) throw Error("VISLAB_MEMORY_LIMIT=" + std::string(limit), "expected a size such as 2G, 512M or 64K");
    return *v;
  }
  uint64_t avail = memAvailable().value_or(std::numeric_limits<uint64_t>::max());
  const auto max = readNumber("/sys/fs/cgroup/memory.max"), used = readNumber("/sys/fs/cgroup/memory.current");
  if (max && used) avail = std::min(avail, *max > *used ? *max - *used : 0);
  return avail;
}

uint64_t availableBeside(uint64_t held) {
  const uint64_t available = availableMemory();
  const char* limit = std::getenv("VISLAB_MEMORY_LIMIT");
  if (!limit || !*limit) return available;
  return available > held ? available - held : 0;
}

void requireMemory(const std::string& what, uint64_t needed, uint64_t available) {
  if (needed > available)
    throw Error(what, "needs " + formatBytes(needed) + ", " + formatBytes(available) +
                          " available (VISLAB_MEMORY_LIMIT or the system's free memory)");
}

}  // namespace vislab::util
