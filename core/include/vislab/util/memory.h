#pragma once
// How much memory a new volume may take, and byte counts as text.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace vislab::util {

// Bytes of "2G", "512M", "64K", "1.5G" or "12345" (K, M, G, T are powers of 1024; a trailing "B" or "iB" is
// allowed); nullopt for anything else.
std::optional<uint64_t> parseByteSize(std::string_view s);
// "31.2 GiB", "640.0 MiB", "12.0 KiB", "512 B": one decimal above a KiB.
std::string formatBytes(uint64_t bytes);
// The memory a volume about to be read may use: the environment's VISLAB_MEMORY_LIMIT when set (vislab::Error
// when it is not a size), else MemAvailable of /proc/meminfo, lowered to what the cgroup's memory.max leaves
// above memory.current where a limit is set. UINT64_MAX when neither can be read.
uint64_t availableMemory();
// What a volume that already holds `held` bytes may add: VISLAB_MEMORY_LIMIT less `held` when it is set (the limit
// stands for all the volume may use), else availableMemory() (the system's free memory has counted them already).
uint64_t availableBeside(uint64_t held);
// Throws vislab::Error(what, "needs 31.2 GiB, 22.1 GiB available") when needed > available.
void requireMemory(const std::string& what, uint64_t needed, uint64_t available);

}  // namespace vislab::util
