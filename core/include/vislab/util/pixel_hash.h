#pragma once
// A deterministic value in [0, 1) per pixel (or cell) and seed: the ray caster's start jitter, the LIC's white noise.
#include <cstdint>

namespace vislab::util {

// A small integer hash of (x, y, seed) (Wang-style mixing; the multipliers of Teschner et al. 2003's spatial hash),
// its top 24 bits as a float in [0, 1).
inline float pixelHash(int x, int y, int seed) {
  uint32_t h = static_cast<uint32_t>(x) * 73856093u ^ static_cast<uint32_t>(y) * 19349663u ^
               static_cast<uint32_t>(seed) * 83492791u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return static_cast<float>(h >> 8) / 16777216.0f;
}

}  // namespace vislab::util
