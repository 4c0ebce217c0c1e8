#include "vislab/volume/sampling.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "vislab/util/error.h"

namespace vislab::volume {

namespace {
inline bool outside(const Volume& v, glm::vec3 p) {
  return !(p.x >= 0.0f && p.y >= 0.0f && p.z >= 0.0f && p.x <= v.dims.x - 1 && p.y <= v.dims.y - 1 &&
           p.z <= v.dims.z - 1);
}
// The voxels of v in their own type (Volume::visitVoxels), read as float at (x, y, z).
template <typename T>
struct Voxels {
  const T* d;
  glm::ivec3 dims;
  float at(int x, int y, int z) const {
    return static_cast<float>(d[(static_cast<size_t>(z) * dims.y + y) * dims.x + x]);
  }
};
// Bilinear interpolation in the XY plane of slice z at (x, y); x1/y1 are clamped at the far border.
template <typename T>
inline float bilinearXY(const Voxels<T>& v, int x0, int y0, int z, float fx, float fy) {
  const int x1 = std::min(x0 + 1, v.dims.x - 1), y1 = std::min(y0 + 1, v.dims.y - 1);
  const float a = v.at(x0, y0, z) + fx * (v.at(x1, y0, z) - v.at(x0, y0, z));
  const float b = v.at(x0, y1, z) + fx * (v.at(x1, y1, z) - v.at(x0, y1, z));
  return a + fy * (b - a);
}
template <typename T>
float trilinear(const Voxels<T>& v, glm::vec3 p) {
  const int x0 = static_cast<int>(p.x), y0 = static_cast<int>(p.y), z0 = static_cast<int>(p.z);
  const float fx = p.x - x0, fy = p.y - y0, fz = p.z - z0;
  const float lower = bilinearXY(v, x0, y0, z0, fx, fy);
  if (fz == 0.0f) return lower;
  const float upper = bilinearXY(v, x0, y0, std::min(z0 + 1, v.dims.z - 1), fx, fy);
  return lower + fz * (upper - lower);
}
// f(Voxels<T>) for v's own voxel type: one dispatch per sample, none per voxel read.
template <typename F>
float withVoxels(const Volume& v, F f) {
  return visitVoxels(v, [&](const auto* d) {
    return f(Voxels<std::remove_cv_t<std::remove_pointer_t<decltype(d)>>>{d, v.dims});
  });
}
// Catmull-Rom weights for the four neighbours at offsets -1, 0, 1, 2 (Catmull and Rom 1974).
inline void catmullRom(float t, float w[4]) {
  const float t2 = t * t, t3 = t2 * t;
  w[0] = 0.5f * (-t3 + 2 * t2 - t);
  w[1] = 0.5f * (3 * t3 - 5 * t2 + 2);
  w[2] = 0.5f * (-3 * t3 + 4 * t2 + t);
  w[3] = 0.5f * (t3 - t2);
}
}  // namespace

const fields::EnumNames& interpolationNames() {
  static constexpr const char* kNames[] = {"nearest", "linear", "cubic"};
  static_assert(std::size(kNames) == static_cast<size_t>(Interpolation::Cubic) + 1, "a name per value, in order");
  static constexpr const char* kLabels[] = {"nearest", "trilinear", "tricubic (Catmull-Rom)"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}

Interpolation interpolationFromName(std::string_view n) {
  const int i = interpolationNames().find(n);
  if (i < 0) throw Error("interpolation '" + std::string(n) + "'", "choose " + interpolationNames().choices());
  return static_cast<Interpolation>(i);
}

const char* interpolationName(Interpolation i) {
  return interpolationNames().name(static_cast<int>(i));
}

float sampleNearest(const Volume& v, glm::vec3 p) {
  if (v.empty() || outside(v, p)) return 0.0f;
  return v.at(static_cast<int>(p.x + 0.5f), static_cast<int>(p.y + 0.5f), static_cast<int>(p.z + 0.5f));
}

float sampleTrilinear(const Volume& v, glm::vec3 p) {
  if (v.empty() || outside(v, p)) return 0.0f;
  return withVoxels(v, [&](const auto& voxels) { return trilinear(voxels, p); });
}

float sampleTricubic(const Volume& v, glm::vec3 p) {
  if (v.empty() || outside(v, p)) return 0.0f;
  const int x0 = static_cast<int>(p.x), y0 = static_cast<int>(p.y), z0 = static_cast<int>(p.z);
  float wx[4], wy[4], wz[4];
  catmullRom(p.x - x0, wx);
  catmullRom(p.y - y0, wy);
  catmullRom(p.z - z0, wz);
  int xs[4], ys[4], zs[4];
  for (int k = 0; k < 4; ++k) {
    xs[k] = std::clamp(x0 - 1 + k, 0, v.dims.x - 1);
    ys[k] = std::clamp(y0 - 1 + k, 0, v.dims.y - 1);
    zs[k] = std::clamp(z0 - 1 + k, 0, v.dims.z - 1);
  }
  return withVoxels(v, [&](const auto& voxels) {
    float sum = 0.0f;
    for (int c = 0; c < 4; ++c) {
      float plane = 0.0f;
      for (int b = 0; b < 4; ++b) {
        float row = 0.0f;
        for (int a = 0; a < 4; ++a) row += wx[a] * voxels.at(xs[a], ys[b], zs[c]);
        plane += wy[b] * row;
      }
      sum += wz[c] * plane;
    }
    return sum;
  });
}

float sample(const Volume& v, glm::vec3 p, Interpolation i) {
  switch (i) {
    case Interpolation::Nearest:
      return sampleNearest(v, p);
    case Interpolation::Linear:
      return sampleTrilinear(v, p);
    case Interpolation::Cubic:
      return sampleTricubic(v, p);
  }
  return 0.0f;
}

void sampleMany(const Volume& v, const float* xyz, size_t n, Interpolation interp, float* out) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1 << 14), [&](const tbb::blocked_range<size_t>& r) {
    constexpr size_t kAhead = 16;
    const size_t sx = static_cast<size_t>(v.dims.x), sxy = sx * static_cast<size_t>(v.dims.y);
    for (size_t i = r.begin(); i != r.end(); ++i) {
      if (interp == Interpolation::Linear && i + kAhead < r.end() && !v.data.empty()) {
        const float* q = xyz + 3 * (i + kAhead);
        if (q[0] >= 0 && q[1] >= 0 && q[2] >= 0 && q[0] < v.dims.x && q[1] < v.dims.y && q[2] < v.dims.z) {
          const size_t base =
              static_cast<size_t>(q[2]) * sxy + static_cast<size_t>(q[1]) * sx + static_cast<size_t>(q[0]);
          const float* d = v.data.data();
          __builtin_prefetch(d + base);
          __builtin_prefetch(d + std::min(base + sx, v.data.size() - 1));
          __builtin_prefetch(d + std::min(base + sxy, v.data.size() - 1));
          __builtin_prefetch(d + std::min(base + sxy + sx, v.data.size() - 1));
        }
      }
      out[i] = sample(v, {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}, interp);
    }
  });
}

}  // namespace vislab::volume
