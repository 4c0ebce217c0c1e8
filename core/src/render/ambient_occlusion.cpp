#include "vislab/render/ambient_occlusion.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace vislab::render {

namespace {
// Trilinear opacity at p; zero outside the box [0, dims - 1].
float opacityAt(const std::vector<float>& a, glm::ivec3 d, glm::vec3 p) {
  if (!(p.x >= 0 && p.y >= 0 && p.z >= 0 && p.x <= d.x - 1 && p.y <= d.y - 1 && p.z <= d.z - 1)) return 0.0f;
  const glm::ivec3 i0 = glm::min(glm::ivec3(p), d - 1), i1 = glm::min(i0 + 1, d - 1);
  const glm::vec3 f = p - glm::vec3(i0);
  auto at = [&](int x, int y, int z) { return a[(static_cast<size_t>(z) * d.y + y) * d.x + x]; };
  auto lerp = [](float u, float v, float t) { return u + t * (v - u); };
  const float c0 = lerp(lerp(at(i0.x, i0.y, i0.z), at(i1.x, i0.y, i0.z), f.x),
                        lerp(at(i0.x, i1.y, i0.z), at(i1.x, i1.y, i0.z), f.x), f.y);
  const float c1 = lerp(lerp(at(i0.x, i0.y, i1.z), at(i1.x, i0.y, i1.z), f.x),
                        lerp(at(i0.x, i1.y, i1.z), at(i1.x, i1.y, i1.z), f.x), f.y);
  return lerp(c0, c1, f.z);
}
}  // namespace

float OcclusionVolume::sample(glm::vec3 p) const {
  if (empty()) return 0.0f;
  const glm::vec3 q = glm::clamp(p / static_cast<float>(stride), glm::vec3(0.0f), glm::vec3(dims - 1));
  const glm::ivec3 i0 = glm::min(glm::ivec3(q), dims - 1), i1 = glm::min(i0 + 1, dims - 1);
  const glm::vec3 f = q - glm::vec3(i0);
  auto lerp = [](float u, float v, float t) { return u + t * (v - u); };
  const float c0 = lerp(lerp(at(i0.x, i0.y, i0.z), at(i1.x, i0.y, i0.z), f.x),
                        lerp(at(i0.x, i1.y, i0.z), at(i1.x, i1.y, i0.z), f.x), f.y);
  const float c1 = lerp(lerp(at(i0.x, i0.y, i1.z), at(i1.x, i0.y, i1.z), f.x),
                        lerp(at(i0.x, i1.y, i1.z), at(i1.x, i1.y, i1.z), f.x), f.y);
  return lerp(c0, c1, f.z);
}

std::vector<glm::vec3> sphereDirections(int n) {
  std::vector<glm::vec3> d;
  n = std::max(n, 1);
  const float golden = 3.14159265f * (3.0f - std::sqrt(5.0f));
  for (int i = 0; i < n; ++i) {
    const float z = 1.0f - (2.0f * i + 1.0f) / static_cast<float>(n);  // equal-area bands
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = golden * static_cast<float>(i);
    d.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  return d;
}

std::vector<float> voxelOpacityIso(const volume::Volume& v, float isoValue) {
  std::vector<float> a(v.voxelCount());
  for (size_t i = 0; i < a.size(); ++i) a[i] = v.value(i) >= isoValue ? 1.0f : 0.0f;
  return a;
}

std::vector<float> voxelOpacity(const volume::Volume& v, const tf::TfTable& tf) {
  std::vector<float> a(v.voxelCount());
  tbb::parallel_for(size_t{0}, a.size(), [&](size_t i) { a[i] = std::clamp(tf.lookup(v.value(i)).w, 0.0f, 1.0f); });
  return a;
}

std::vector<float> voxelOpacity(const volume::Volume& v, const tf::TransferFunction2D& tf2d,
                                const volume::GradientVolume& g, const volume::SecondDerivativeVolume* second) {
  std::vector<float> a(v.voxelCount(), 0.0f);
  if (g.data.size() != a.size()) return a;
  const bool useSecond = second && second->data.size() == a.size();
  tbb::parallel_for(size_t{0}, a.size(), [&](size_t i) {
    a[i] = tf2d.evaluate(v.value(i), glm::length(g.data[i]), g.maxMagnitude, useSecond ? second->data[i] : 0.0f,
                         useSecond ? second->maxAbs : 0.0f)
               .w;
  });
  return a;
}

std::vector<float> occlusionOpacity(const RenderSettings& s, const volume::Volume& v, const tf::TfTable& tf,
                                    const tf::TransferFunction2D& tf2d, const volume::GradientVolume* g,
                                    const volume::SecondDerivativeVolume* second) {
  if (s.mode == Mode::Iso) return voxelOpacityIso(v, s.isoValue);
  if (s.mode == Mode::Tf2d && g) return voxelOpacity(v, tf2d, *g, second);
  return voxelOpacity(v, tf);
}

namespace {
// The mean opacity that short rays from grid point p collect over the directions (those out of the material
// only, when `out` is not zero).
float occlusionAt(const std::vector<float>& opacity, glm::ivec3 dims, glm::vec3 p, glm::vec3 out,
                  const std::vector<glm::vec3>& dirs, int steps) {
  const bool half = out != glm::vec3(0.0f);
  float sum = 0.0f;
  int used = 0;
  for (const glm::vec3& d : dirs) {
    if (half && glm::dot(d, out) <= 0.0f) continue;
    ++used;
    float transparency = 1.0f;
    for (int j = 1; j <= steps && transparency > 0.01f; ++j)
      transparency *= 1.0f - opacityAt(opacity, dims, p + static_cast<float>(j) * d);
    sum += 1.0f - transparency;
  }
  return used ? sum / static_cast<float>(used) : 0.0f;
}

// The direction out of the material at a voxel (down the gradient), or zero where the gradient vanishes.
glm::vec3 outward(const volume::GradientVolume* gradients, glm::ivec3 voxel) {
  if (!gradients) return glm::vec3(0.0f);
  const glm::vec3 g = gradients->at(voxel.x, voxel.y, voxel.z);
  const float len = glm::length(g);
  return len > 1e-6f * std::max(1.0f, gradients->maxMagnitude) ? -g / len : glm::vec3(0.0f);
}

size_t gridIndex(glm::ivec3 n, int x, int y, int z) {
  return (static_cast<size_t>(z) * n.y + y) * n.x + x;
}

// Grid points inside opaque material (opacity >= 0.5) take the mean of their neighbours seen from the
// outside, two layers deep: a surface between two grid points then interpolates (and is smoothed) between
// values seen from the outside, not towards a buried point's occlusion (which would band along the grid).
std::vector<float> fillBuried(const OcclusionVolume& o, const std::vector<float>& opacity, glm::ivec3 dims) {
  std::vector<uint8_t> known(o.data.size());
  for (int z = 0; z < o.dims.z; ++z)
    for (int y = 0; y < o.dims.y; ++y)
      for (int x = 0; x < o.dims.x; ++x) {
        const glm::ivec3 v = glm::min(glm::ivec3(x, y, z) * o.stride, dims - 1);
        known[gridIndex(o.dims, x, y, z)] = opacity[gridIndex(dims, v.x, v.y, v.z)] < 0.5f ? 1 : 0;
      }
  std::vector<float> filled = o.data;
  for (int layer = 0; layer < 2; ++layer) {
    std::vector<uint8_t> nowKnown = known;
    tbb::parallel_for(0, o.dims.z, [&](int z) {
      for (int y = 0; y < o.dims.y; ++y)
        for (int x = 0; x < o.dims.x; ++x) {
          const size_t i = gridIndex(o.dims, x, y, z);
          if (known[i]) continue;
          float sum = 0.0f;
          int n = 0;
          for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx) {
                const glm::ivec3 q(x + dx, y + dy, z + dz);
                if (glm::any(glm::lessThan(q, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(q, o.dims))) continue;
                const size_t j = gridIndex(o.dims, q.x, q.y, q.z);
                if (!known[j]) continue;
                sum += filled[j];
                ++n;
              }
          if (n) filled[i] = sum / static_cast<float>(n), nowKnown[i] = 1;
        }
    });
    known.swap(nowKnown);
  }
  return filled;
}

// One [1 2 1] / 4 pass per axis over `filled` smooths the lattice of the coarse grid points out of the
// picture; the result goes into o.data.
void smoothGrid(OcclusionVolume& o, std::vector<float> filled) {
  for (int axis = 0; axis < 3; ++axis) {
    const glm::ivec3 e(axis == 0, axis == 1, axis == 2);
    tbb::parallel_for(0, o.dims.z, [&](int z) {
      for (int y = 0; y < o.dims.y; ++y)
        for (int x = 0; x < o.dims.x; ++x) {
          const glm::ivec3 q(x, y, z), a = glm::max(q - e, glm::ivec3(0)), b = glm::min(q + e, o.dims - 1);
          auto f = [&](glm::ivec3 i) { return filled[gridIndex(o.dims, i.x, i.y, i.z)]; };
          o.data[gridIndex(o.dims, x, y, z)] = 0.25f * (f(a) + 2.0f * f(q) + f(b));
        }
    });
    filled.swap(o.data);
  }
  o.data = std::move(filled);
}
}  // namespace

OcclusionVolume computeOcclusion(glm::ivec3 dims, const std::vector<float>& opacity, float radius, int samples,
                                 int stride, const volume::GradientVolume* gradients, const std::atomic<bool>* cancel,
                                 std::atomic<float>* progress, const volume::Geometry& geometry) {
  OcclusionVolume o;
  if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0 || opacity.size() != static_cast<size_t>(dims.x) * dims.y * dims.z)
    return o;
  const int largest = std::max({dims.x, dims.y, dims.z});
  o.stride = stride > 0 ? stride : std::max(1, (largest + 127) / 128);
  o.dims = (dims - 1) / o.stride + 1;
  o.data.assign(static_cast<size_t>(o.dims.x) * o.dims.y * o.dims.z, 0.0f);
  const auto dirs = sphereDirections(samples);
  const int steps = std::max(1, static_cast<int>(std::floor(radius)));
  const bool hemisphere = gradients && gradients->dims == dims && !gradients->empty();
  // The gradients are world gradients; the rays march in index space. An index direction d points out of the
  // material where its world direction (R S d) does: dot(d, S R^T out) > 0.
  glm::dmat3 covector = glm::transpose(geometry.direction);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) covector[c][r] *= geometry.spacing[r];
  const glm::mat3 toIndex(covector);
  std::atomic<int> slicesDone{0};
  std::atomic<bool> stopped{false};
  tbb::parallel_for(0, o.dims.z, [&](int z) {
    if (stopped || (cancel && cancel->load(std::memory_order_relaxed))) {
      stopped = true;
      return;
    }
    for (int y = 0; y < o.dims.y; ++y)
      for (int x = 0; x < o.dims.x; ++x) {
        const glm::ivec3 voxel = glm::min(glm::ivec3(x, y, z) * o.stride, dims - 1);
        const glm::vec3 out = toIndex * outward(hemisphere ? gradients : nullptr, voxel);  // out of the material
        o.data[gridIndex(o.dims, x, y, z)] = occlusionAt(opacity, dims, glm::vec3(voxel), out, dirs, steps);
      }
    if (progress) progress->store(static_cast<float>(++slicesDone) / static_cast<float>(o.dims.z));
  });
  if (stopped) return {};
  smoothGrid(o, fillBuried(o, opacity, dims));
  return o;
}

}  // namespace vislab::render
