// The CPU ray caster. The functions mirror the GLSL ray caster (shaders/lib/raycast.glsl):
// sampleVolume, classify, shade, and one composite function per mode.
#include "vislab/render/raycaster.h"
#include "vislab/render/visibility_histogram.h"
#include "vislab/util/pixel_hash.h"

#include "vislab/render/march_plan.h"
#include "vislab/render/ray_trace.h"
#include "vislab/render/scene_meshes.h"

#include "ray_packets.h"

#include "vislab/util/error.h"
#include "vislab/volume/bound_grid.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

namespace vislab::render {

namespace {

// Trilinear sample for positions already clipped to the box (the hot path): bilinear in XY on two
// slices, then linear in z (the course's construction), on voxels of any type (read as float).
template <typename T>
__attribute__((always_inline)) inline float trilinearInside(const T* voxels, glm::ivec3 dims, glm::vec3 p) {
  const int dx = dims.x, dy = dims.y, dz = dims.z;
  p = glm::clamp(p, glm::vec3(0.0f), glm::vec3(dx - 1, dy - 1, dz - 1));
  const int x0 = static_cast<int>(p.x), y0 = static_cast<int>(p.y), z0 = static_cast<int>(p.z);
  const float fx = p.x - x0, fy = p.y - y0, fz = p.z - z0;
  // Branch-free neighbour offsets (0 at the far border, where the weight is 0 anyway).
  const size_t sx = static_cast<size_t>(x0 < dx - 1), sy = static_cast<size_t>(y0 < dy - 1) * dx,
               sz = static_cast<size_t>(z0 < dz - 1) * static_cast<size_t>(dx) * dy;
  const T* d = voxels + (static_cast<size_t>(z0) * dy + y0) * dx + x0;
  const T* e = d + sz;
  const auto f = [](T x) { return static_cast<float>(x); };
  const float a0 = f(d[0]) + fx * (f(d[sx]) - f(d[0])), b0 = f(d[sy]) + fx * (f(d[sy + sx]) - f(d[sy]));
  const float lower = a0 + fy * (b0 - a0);
  const float a1 = f(e[0]) + fx * (f(e[sx]) - f(e[0])), b1 = f(e[sy]) + fx * (f(e[sy + sx]) - f(e[sy]));
  const float upper = a1 + fy * (b1 - a1);
  return lower + fz * (upper - lower);
}
// Native voxels by their type, out of line: the float path (Ctx::linear) stays small enough to inline.
__attribute__((noinline)) float sampleLinearInside(const volume::Volume& v, glm::vec3 p) {
  return volume::visitVoxels(v, [&](const auto* d) { return trilinearInside(d, v.dims, p); });
}

// The TF table read without the general lookup's checks: index = (v - lo) * scale, linear between entries.
struct FastTf {
  const glm::vec4* e;
  float lo, scale, last;
  explicit FastTf(const tf::TfTable& t)
      : e(t.entries.data()),
        lo(t.lo),
        scale(t.hi > t.lo ? (t.entries.size() - 1) / (t.hi - t.lo) : 0.0f),
        last(static_cast<float>(t.entries.size() - 1)) {}
  glm::vec4 operator()(float v) const {
    const float p = std::clamp((v - lo) * scale, 0.0f, last);
    const int i = std::min(static_cast<int>(p), static_cast<int>(last) - 1);
    const float f = p - static_cast<float>(i);
    return e[i] + f * (e[i + 1] - e[i]);
  }
};

struct Ctx {
  const Scene& sc;
  const RenderSettings& s;
  const volume::Volume& v;
  glm::vec3 hi;                        // box corner dims - 1
  GreyMapping grey;                    // MIP/average normalisation
  glm::vec3 lightDir;                  // fixed light (direction towards the light) when not at the eye
  glm::vec3 rayDirection{0.0f};        // the ray's world direction (castRay): the view of shading
  const glm::mat3* toWorld = nullptr;  // march-space vectors to world ones (MarchTransform::toWorld)
  // Scene::gradientsFromVoxels without stored gradients: the voxels' differences (made only then, once a ray).
  std::optional<volume::VoxelGradients> fromVoxels =
      sc.gradientsFromVoxels && !sc.gradients ? std::make_optional<volume::VoxelGradients>(v, s.gradientScheme)
                                              : std::nullopt;

  const float* floats = v.isNative() ? nullptr : v.data.data();  // float32 voxels: read without a switch per sample
  // Scene::keep where it matches the volume's grid: its voxels (bytes or 16-bit indices), else null (all count).
  const volume::Volume* keep = sc.keep && sc.keep->dims == v.dims ? sc.keep : nullptr;
  const uint8_t* keep8 = keep && std::holds_alternative<volume::VoxelVector<uint8_t>>(keep->native)
                             ? std::get<volume::VoxelVector<uint8_t>>(keep->native).data()
                             : nullptr;
  const uint16_t* keep16 = keep && std::holds_alternative<volume::VoxelVector<uint16_t>>(keep->native)
                               ? std::get<volume::VoxelVector<uint16_t>>(keep->native).data()
                               : nullptr;
  // Whether the sample at p counts: its nearest voxel is kept (or nothing is masked).
  bool kept(glm::vec3 p) const {
    if (!keep8 && !keep16) return true;
    const glm::ivec3 i = glm::clamp(glm::ivec3(glm::round(p)), glm::ivec3(0), v.dims - 1);
    const size_t at = (static_cast<size_t>(i.z) * v.dims.y + i.y) * v.dims.x + i.x;
    return keep8 ? keep8[at] != 0 : keep16[at] != 0;
  }

  // Trilinear inside the box (clamped to it).
  __attribute__((always_inline)) float linear(glm::vec3 p) const {
    return floats ? trilinearInside(floats, v.dims, p) : sampleLinearInside(v, p);
  }
  __attribute__((always_inline)) float sampleVolume(glm::vec3 p) const {
    return s.interpolation == volume::Interpolation::Linear ? linear(p) : volume::sample(v, p, s.interpolation);
  }
  // Gradients to shade with: stored, or differentiated from the voxels (Scene::gradientsFromVoxels).
  bool shadeable() const { return sc.gradients || fromVoxels; }
  glm::vec3 gradient(glm::vec3 p) const {
    if (sc.gradients) return volume::sampleGradient(*sc.gradients, p);
    return fromVoxels ? fromVoxels->sample(p) : glm::vec3(0.0f);
  }
  // Lighting of a sample with base colour c at p, seen along direction d.
  glm::vec3 shade(glm::vec3 c, glm::vec3 p, glm::vec3 d) const {
    if (s.shading == Shading::None || !shadeable()) return c;
    const glm::vec3 g = gradient(p);
    const float len = glm::length(g);
    if (len < 1e-6f) return c * (s.material.x + s.material.y);  // no surface: ambient + diffuse as if facing the light
    const glm::vec3 n = -g / len, view = -d;
    const glm::vec3 l = s.lightAtEye ? view : lightDir;
    if (s.shading == Shading::Gooch) return shadeGooch(c, n, l, view, s);
    if (s.shading == Shading::BlinnPhong) return shadeBlinnPhong(c, n, l, view, s.material);
    return shadePhong(c, n, l, view, s.material);
  }
  // RGBA of the 1D or 2D transfer function at p (value v).
  glm::vec4 classify(float val, glm::vec3 p) const {
    if (s.mode == Mode::Tf2d) {
      const float g = sc.gradients ? glm::length(volume::sampleGradient(*sc.gradients, p)) : 0.0f;  // stored only
      const bool third = sc.second && !sc.second->empty();
      return sc.tf2d.evaluate(val, g, sc.gradients ? sc.gradients->maxMagnitude : 0.0f,
                              third ? volume::sampleSecondDerivative(*sc.second, p) : 0.0f,
                              third ? sc.second->maxAbs : 0.0f);
    }
    return sc.tf.lookup(val);
  }
  bool occluded() const { return s.aoStrength > 0.0f && sc.occlusion && !sc.occlusion->empty(); }
  // Ambient occlusion darkening of a lit colour at p.
  glm::vec3 ambient(glm::vec3 c, glm::vec3 p) const {
    return c * (1.0f - std::min(s.aoStrength, 1.0f) * sc.occlusion->sample(p));
  }
};

// The ray recorder of the per-mode functions: NoTrace (every render) compiles to nothing; Tracer fills a
// RayTrace (traceRay, the ray inspector).
struct NoTrace {
  void sample(const Ctx&, float, glm::vec3, float, glm::vec4, float, glm::vec4, float = 1.0f) {}
  void skip(float, float) {}
  void bisect(float) {}
  void bracket(float, float) {}
  void stop(RayStop, float) {}
};

// The visibility histogram's recorder (render/visibility_histogram.h): each sample's share of the ray's opacity,
// acc.w after it less acc.w before, times what lies in front of the ray's part (1 - the meshes' and parts' A).
struct VisibilityRec {
  std::vector<double>& bins;
  float lo, scale;     // bin = (value - lo) * scale
  float front = 1.0f;  // the transmittance in front of this part of the ray
  float before = 0.0f;
  void sample(const Ctx&, float, glm::vec3, float value, glm::vec4, float, glm::vec4 acc, float = 1.0f) {
    const float share = acc.w - before;
    before = acc.w;
    if (!(share > 0.0f)) return;
    const int n = static_cast<int>(bins.size());
    const int b = std::clamp(static_cast<int>((value - lo) * scale), 0, n - 1);
    bins[static_cast<size_t>(b)] += static_cast<double>(front * share);
  }
  void skip(float, float) {}
  void bisect(float) {}
  void bracket(float, float) {}
  void stop(RayStop, float) {}
};

struct Tracer {
  RayTrace& out;
  bool pendingSkip = false, stopped = false;
  std::optional<volume::VoxelGradients> own;  // a mode that does not shade: the voxels' differences, for the record

  void sample(const Ctx& c, float t, glm::vec3 p, float value, glm::vec4 tf, float alpha, glm::vec4 acc,
              float weight = 1.0f) {
    RaySample r;
    r.t = t;
    r.p = p;
    r.value = value;
    r.tf = tf;
    r.alpha = alpha;
    r.acc = acc;
    r.weight = weight;
    r.skippedBefore = pendingSkip;
    pendingSkip = false;
    if (c.shadeable()) {
      const glm::vec3 g = c.gradient(p);
      r.gradient = glm::length(g);
      r.terms = shadingTerms(c, g);
    } else {  // the gradient magnitude is recorded in every mode (the terms stay 0: nothing is lit)
      if (!own) own.emplace(c.v, c.s.gradientScheme);
      r.gradient = glm::length(own->sample(p));
    }
    out.samples.push_back(r);
  }
  // The factors shade() applies at a sample with gradient g (what the plot shows of the lighting).
  static glm::vec3 shadingTerms(const Ctx& c, glm::vec3 g) {
    const RenderSettings& s = c.s;
    const float len = glm::length(g);
    if (s.shading == Shading::None) return glm::vec3(0.0f);
    if (len < 1e-6f) return {s.material.x, s.material.y, 0.0f};
    const glm::vec3 view = -c.rayDirection, l = s.lightAtEye ? view : c.lightDir;
    glm::vec3 n = -g / len;
    if (glm::dot(n, view) < 0.0f) n = -n;
    const float diff = std::max(glm::dot(n, l), 0.0f);
    if (s.shading == Shading::Gooch) return {0.5f * (1.0f + glm::dot(n, l)), 0.0f, 0.0f};
    const float x =
        s.shading == Shading::BlinnPhong ? glm::dot(n, glm::normalize(l + view)) : glm::dot(glm::reflect(-l, n), view);
    const float spec = diff > 0.0f && x > 0.0f ? std::pow(x, s.material.w) : 0.0f;
    return {s.material.x, s.material.y * diff, s.material.z * spec};
  }
  void skip(float from, float to) {
    out.skipped.push_back({from, to});
    pendingSkip = true;
  }
  void bisect(float t) { out.bisection.push_back(t); }
  void bracket(float lo, float hi) {
    out.bracketLo = lo;
    out.bracketHi = hi;
  }
  void stop(RayStop why, float t) {
    if (stopped) return;
    stopped = true;
    out.stop = why;
    out.stopT = t;
  }
};

}  // namespace

glm::vec3 shadeGooch(glm::vec3 c, glm::vec3 n, glm::vec3 l, glm::vec3 v, const RenderSettings& s) {
  if (glm::dot(n, v) < 0.0f) n = -n;  // two-sided
  const float t = 0.5f * (1.0f + glm::dot(n, l));
  const glm::vec3 cool = glm::vec3(0.0f, 0.0f, s.goochBlue) + s.goochAlpha * c;
  const glm::vec3 warm = glm::vec3(s.goochYellow, s.goochYellow, 0.0f) + s.goochBeta * c;
  glm::vec3 out = t * warm + (1.0f - t) * cool;
  if (s.goochEdge > 0.0f) out *= std::min(1.0f, std::fabs(glm::dot(n, v)) / s.goochEdge);  // silhouettes go dark
  return out;
}

float illustrationOpacityFactor(const RenderSettings& s, float g, float gMax, float nDotV) {
  float f = 1.0f;
  if (s.boundaryK > 0.0f && gMax > 0.0f)
    f *= 1.0f + s.boundaryK * std::pow(std::clamp(g / gMax, 0.0f, 1.0f), s.boundaryExp);
  if (s.silhouetteK > 0.0f)
    f *= 1.0f + s.silhouetteK * std::pow(std::clamp(1.0f - std::fabs(nDotV), 0.0f, 1.0f), s.silhouetteExp);
  return f;
}

glm::vec3 depthCue(const RenderSettings& s, glm::vec3 c, float depth) {
  if (s.depthCueK <= 0.0f) return c;
  const float k = std::clamp(s.depthCueK * std::pow(std::clamp(depth, 0.0f, 1.0f), s.depthCueExp), 0.0f, 1.0f);
  return glm::mix(c, s.background, k);
}

float opacityExponent(const RenderSettings& s, const volume::Volume& v, float step) {
  return s.opacityUnitDistance > 0.0f ? step * static_cast<float>(v.geometry.minSpacing()) / s.opacityUnitDistance
                                      : step;
}

float correctOpacity(float a, float step) {
  if (a <= 0.0f) return 0.0f;
  if (a >= 1.0f) return 1.0f;
  return step == 1.0f ? a : 1.0f - std::pow(1.0f - a, step);
}

glm::vec3 shadePhong(glm::vec3 c, glm::vec3 n, glm::vec3 l, glm::vec3 v, glm::vec4 m) {
  if (glm::dot(n, v) < 0.0f) n = -n;  // two-sided
  const float diff = std::max(glm::dot(n, l), 0.0f);
  const glm::vec3 r = glm::reflect(-l, n);
  const float rv = glm::dot(r, v);
  // x^alpha is below 1/4096 for x < 4096^(-1/alpha): skip the pow where the highlight cannot show.
  const float spec = diff > 0.0f && rv > 0.0f && m.w * std::log2(rv) > -12.0f ? std::pow(rv, m.w) : 0.0f;
  return m.x * c + m.y * diff * c + m.z * spec * glm::vec3(1.0f);
}

glm::vec3 shadeBlinnPhong(glm::vec3 c, glm::vec3 n, glm::vec3 l, glm::vec3 v, glm::vec4 m) {
  if (glm::dot(n, v) < 0.0f) n = -n;  // two-sided
  const float diff = std::max(glm::dot(n, l), 0.0f);
  const glm::vec3 h = glm::normalize(l + v);
  const float nh = glm::dot(n, h);
  const float spec = diff > 0.0f && nh > 0.0f ? std::pow(nh, m.w) : 0.0f;
  return m.x * c + m.y * diff * c + m.z * spec * glm::vec3(1.0f);
}

namespace {
// The lowest and highest voxel of the brick from `at` to at + kSize on each axis (the next brick's first voxels
// included: a sample between two bricks reads both), NaNs left out; each row a contiguous run, in T (integers
// exact) and then as float.
template <typename T>
void brickRange(const T* d, glm::ivec3 dims, glm::ivec3 at, float& lo, float& hi) {
  const int k = BrickGrid::kSize;
  const glm::ivec3 end = glm::min(at + k, dims - 1);
  float l = 1e30f, h = -1e30f;
  for (int z = at.z; z <= end.z; ++z)
    for (int y = at.y; y <= end.y; ++y) {
      const T* row = d + (static_cast<size_t>(z) * dims.y + y) * dims.x + at.x;
      const int n = end.x - at.x + 1;
      T rl = row[0], rh = row[0];
      for (int x = 1; x < n; ++x) rl = std::min(rl, row[x]), rh = std::max(rh, row[x]);
      if constexpr (std::is_floating_point_v<T>) {
        if (std::isnan(rl) || std::isnan(rh)) {  // the row again, NaNs left out (std::min keeps its first argument)
          for (int x = 0; x < n; ++x)
            if (!std::isnan(row[x]))
              l = std::min(l, static_cast<float>(row[x])), h = std::max(h, static_cast<float>(row[x]));
          continue;
        }
      }
      l = std::min(l, static_cast<float>(rl));
      h = std::max(h, static_cast<float>(rh));
    }
  lo = l, hi = h;
}
}  // namespace

BrickGrid buildBricks(const volume::Volume& v) {
  BrickGrid b;
  const int k = BrickGrid::kSize;
  b.bricks = (v.dims + k - 1) / k;
  b.bricks = glm::max(b.bricks, glm::ivec3(1));
  const size_t n = static_cast<size_t>(b.bricks.x) * b.bricks.y * b.bricks.z;
  b.minV.assign(n, 0.0f);
  b.maxV.assign(n, 0.0f);
  if (v.empty()) return b;
  volume::visitVoxels(v, [&](const auto* d) {
    tbb::parallel_for(0, b.bricks.z, [&](int bz) {
      for (int by = 0; by < b.bricks.y; ++by)
        for (int bx = 0; bx < b.bricks.x; ++bx) {
          const size_t i = (static_cast<size_t>(bz) * b.bricks.y + by) * b.bricks.x + bx;
          brickRange(d, v.dims, glm::ivec3(bx, by, bz) * k, b.minV[i], b.maxV[i]);
        }
    });
  });
  return b;
}

void classifyBricks(BrickGrid& b, const tf::TfTable& t) {
  b.empty.resize(b.minV.size());
  if (t.entries.empty()) return std::fill(b.empty.begin(), b.empty.end(), uint8_t{1});
  // A brick is empty where no entry of its range is opaque (maxOpacity <= 0): counted from a prefix sum of the
  // opaque entries, so each brick costs two reads instead of a scan of its range (per render, per brick).
  std::vector<int> opaqueBefore(t.entries.size() + 1, 0);
  for (size_t k = 0; k < t.entries.size(); ++k) opaqueBefore[k + 1] = opaqueBefore[k] + (t.entries[k].w > 0.0f);
  for (size_t i = 0; i < b.minV.size(); ++i) {
    const auto [i0, i1] = t.entryRange(b.minV[i], b.maxV[i]);
    b.empty[i] = opaqueBefore[static_cast<size_t>(i1) + 1] == opaqueBefore[static_cast<size_t>(i0)] ? 1 : 0;
  }
}

namespace {
// One ray's march: the ray, its visible range [t0, t1] and the first sample's t (jittered).
struct March {
  const Ray& r;
  float t0, t1, t, step;
  float opacityStep;  // the step over the opacity's unit distance: the exponent of the opacity correction
};

// The slicer's plane through the box's centre (hi / 2), perpendicular in the world to the ray's world direction:
// the t of march ray r on it, dot(toWorld (centre - o), world) (the plane is perpendicular in the world).
float slicerPlaneT(const Ray& r, glm::vec3 world, const glm::mat3& toWorld, glm::vec3 hi) {
  return glm::dot(toWorld * (0.5f * hi - r.origin), world);
}

// The plane through the centre facing the viewer: perpendicular to the ray of the image centre; per ray, the
// point of the ray on the plane dot(p - centre, d) = 0.
template <class Rec>
glm::vec4 castSlicer(const Ctx& c, const March& m, glm::vec4 bg, Rec& rec) {
  const glm::vec3 d = m.r.direction;
  const float tp = slicerPlaneT(m.r, c.rayDirection, *c.toWorld, c.hi);
  if (tp < 0 || tp < m.t0 || tp > m.t1) {  // outside the (cropped, clipped) box
    rec.stop(RayStop::LeftBox, m.t1);
    return bg;
  }
  if (!c.kept(m.r.origin + tp * d)) {  // outside the labels shown
    rec.stop(RayStop::LeftBox, m.t1);
    return bg;
  }
  const float range = c.v.maxValue - c.v.minValue;
  const glm::vec3 p = m.r.origin + tp * d;
  const float val = c.sampleVolume(p), g = range > 0 ? (val - c.v.minValue) / range : 0.0f;
  rec.sample(c, tp, p, val, glm::vec4(0.0f), 1.0f, glm::vec4(g, g, g, 1.0f));
  rec.stop(RayStop::Hit, tp);
  if (!c.sc.sliceLabels) return {g, g, g, 1.0f};
  // The labels over the grey, outlined within the plane: its normal in voxels is toWorld^T times the world's.
  glm::vec3 u, w;
  planeSteps(glm::transpose(*c.toWorld) * c.rayDirection, u, w);
  const glm::vec4 l = sliceLabelColor(*c.sc.sliceLabels, p, u, w);
  return {glm::mix(glm::vec3(g), glm::vec3(l), l.w), 1.0f};
}

}  // namespace

GreyMapping greyMapping(float minValue, float maxValue) {
  GreyMapping m;
  m.lo = minValue < 0.0f && maxValue > 0.0f ? 0.0f : minValue;
  if (!(maxValue > m.lo)) m.lo = maxValue > 0.0f ? 0.0f : maxValue - 1.0f;  // a constant volume shows white
  m.scale = 1.0f / (maxValue - m.lo);
  return m;
}

namespace {
// A MIP's running maximum starts at the grey mapping's lo: grey() shows every maximum <= lo as black, so starting
// there draws the same picture and lets the bound skip the air of a CT (CT numbers near -1000) at once.
float mipFloor(const Ctx& c) {
  return c.grey.lo;
}

// A grey value over the grey mapping (MIP, average).
glm::vec4 grey(const Ctx& c, float value) {
  const float g = std::clamp((value - c.grey.lo) * c.grey.scale, 0.0f, 1.0f);
  return {g, g, g, 1.0f};
}

// The brick under p when the ray enters one: its index and the t where the ray leaves it.
size_t enterBrick(const BrickGrid& b, const Ray& r, glm::vec3 p, float t, float& exitT) {
  const glm::ivec3 bi = glm::min(glm::ivec3(glm::max(p, glm::vec3(0.0f))) >> 3, b.bricks - 1);
  const glm::vec3 lo = glm::vec3(bi * BrickGrid::kSize);
  float a0;
  if (!intersectBox(r, lo, lo + glm::vec3(static_cast<float>(BrickGrid::kSize)), a0, exitT)) exitT = t;
  return (static_cast<size_t>(bi.z) * b.bricks.y + bi.y) * b.bricks.x + bi.x;
}

// Skips a brick whole: t moves to the last sample of the lattice before exitT.
void skipBrick(const Ray& r, float step, float exitT, float& t, glm::vec3& p) {
  if (exitT <= t + step) return;
  t += std::floor((exitT - t) / step) * step;  // stay on the sample lattice
  p = r.origin + t * r.direction;
}

// MIP with the bound grid: the bound at the truncated position q covers voxels q - 4 to q + 5 (volume::kBoundBelow,
// kBoundAbove), every voxel that the samples of the next kBoundSkipVoxels voxels read: where it cannot raise the
// maximum, jump over them (as the GPU's BOUND_SKIP).
template <class Rec>
glm::vec4 castMipBound(const Ctx& c, const March& m, Rec& rec) {
  const volume::BoundGrid& bound = *c.sc.skipBound;
  const glm::vec3 dp = m.step * m.r.direction;
  const int jump = volume::boundJumpSamples(m.step);
  const glm::vec3 jumpP = static_cast<float>(jump) * dp;
  const float jumpT = static_cast<float>(jump) * m.step;
  float best = mipFloor(c), t = m.t;
  glm::vec3 p = m.r.origin + t * m.r.direction;
  while (t <= m.t1) {
    const glm::ivec3 q = glm::ivec3(glm::clamp(p, glm::vec3(0.0f), c.hi));
    if (bound.at(q) <= best) {
      rec.skip(t, t + jumpT);
      t += jumpT;
      p += jumpP;
      continue;
    }
    const float val = c.linear(p);
    if (c.kept(p)) best = std::max(best, val);
    rec.sample(c, t, p, val, glm::vec4(0.0f), 0.0f, grey(c, best));
    if (best >= c.v.maxValue) {
      rec.stop(RayStop::Max, t);
      break;
    }
    t += m.step;
    p += dp;
  }
  rec.stop(RayStop::LeftBox, m.t1);
  return grey(c, best);
}

// Maximum along the ray, normalised by the volume maximum (course). A brick whose maximum cannot raise the
// running maximum is skipped whole; a brick is looked up once, when the ray enters it.
template <class Rec>
glm::vec4 castMip(const Ctx& c, const March& m, const MarchPlan& plan, Rec& rec) {
  if (plan.boundJump) return castMipBound(c, m, rec);
  const bool linear = c.s.interpolation == volume::Interpolation::Linear;
  const glm::vec3 dp = m.step * m.r.direction;
  float best = mipFloor(c), t = m.t, brickExit = -1.0f;  // samples before brickExit lie in a brick worth sampling
  glm::vec3 p = m.r.origin + t * m.r.direction;
  for (; t <= m.t1; t += m.step, p += dp) {
    if (plan.brickSkip && t > brickExit) {
      float exitT;
      const size_t b = enterBrick(*c.sc.bricks, m.r, p, t, exitT);
      if (c.sc.bricks->maxV[b] <= best) {
        const float from = t;
        skipBrick(m.r, m.step, exitT, t, p);
        rec.skip(from, t + m.step);
        continue;
      }
      brickExit = exitT;
    }
    const float val = linear ? c.linear(p) : c.sampleVolume(p);
    if (c.kept(p)) best = std::max(best, val);
    rec.sample(c, t, p, val, glm::vec4(0.0f), 0.0f, grey(c, best));
    if (best >= c.v.maxValue) {  // nothing can exceed the volume maximum
      rec.stop(RayStop::Max, t);
      break;
    }
  }
  rec.stop(RayStop::LeftBox, m.t1);
  return grey(c, best);
}

template <class Rec>
glm::vec4 castAverage(const Ctx& c, const March& m, Rec& rec) {
  double sum = 0.0;
  int n = 0;
  for (float t = m.t; t <= m.t1; t += m.step) {
    const float val = c.sampleVolume(m.r.origin + t * m.r.direction);
    if (!c.kept(m.r.origin + t * m.r.direction)) continue;  // the mean of the samples that count
    sum += val;
    ++n;
    rec.sample(c, t, m.r.origin + t * m.r.direction, val, glm::vec4(0.0f), 0.0f, grey(c, static_cast<float>(sum / n)));
  }
  rec.stop(RayStop::LeftBox, m.t1);
  return n ? grey(c, static_cast<float>(sum / n)) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
}

// The iso crossing in [a, b] (f(a) < iso <= f(b)) by bisection, until |f - iso| < 0.01 or `steps` halvings.
template <typename F, class Rec>
float bisectIso(F f, float a, float b, float iso, int steps, Rec& rec) {
  for (int i = 0; i < steps; ++i) {
    const float mid = 0.5f * (a + b), fm = f(mid);
    rec.bisect(mid);
    if (std::fabs(fm - iso) < 0.01f) return mid;
    (fm >= iso ? b : a) = mid;
  }
  return b;
}

// First sample at or above the iso value, refined by bisection on [t - step, t].
template <class Rec>
[[gnu::always_inline]] inline glm::vec4 castIso(const Ctx& c, const March& m, float jitter, glm::vec4 bg, Rec& rec) {
  const RenderSettings& s = c.s;
  const glm::vec3 o = m.r.origin, d = m.r.direction;
  auto f = [&](float t) __attribute__((always_inline)) {
    return c.sampleVolume(o + t * d);
  };
  float prevT = m.t;
  for (float t = m.t; t <= m.t1; prevT = t, t += m.step) {
    const float val = f(t);
    const bool above = val >= s.isoValue && c.kept(o + t * d);
    rec.sample(c, t, o + t * d, val, glm::vec4(0.0f), above ? 1.0f : 0.0f,
               glm::vec4(0.0f, 0.0f, 0.0f, above ? 1.0f : 0.0f));
    if (!above) continue;
    const bool refine = s.bisection && t > m.t0 + jitter * m.step;
    rec.bracket(prevT, t);
    const float hitT = refine ? bisectIso(f, prevT, t, s.isoValue, s.bisectionSteps, rec) : t;
    const glm::vec3 hit = o + hitT * d;
    glm::vec3 col = c.shade(s.isoColor, hit, c.rayDirection);
    if (c.occluded()) col = c.ambient(col, hit);
    rec.stop(RayStop::Hit, hitT);
    return {col, 1.0f};
  }
  rec.stop(RayStop::LeftBox, m.t1);
  return bg;
}

// Bruckner and Groller 2009, maximum intensity difference accumulation. delta = the increase of the running
// maximum (normalised values); beta = 1 - delta (1 + gamma) for gamma <= 0; gamma > 0 blends towards MIP.
template <class Rec>
glm::vec4 castMida(const Ctx& c, const March& m, Rec& rec) {
  const RenderSettings& s = c.s;
  const volume::Volume& v = c.v;
  const float g = std::clamp(s.midaGamma, -1.0f, 1.0f), range = v.maxValue - v.minValue;
  const float inv = range > 0 ? 1.0f / range : 0.0f;
  glm::vec3 C(0.0f);
  float A = 0.0f, maxN = 0.0f;
  for (float t = m.t; t <= m.t1; t += m.step) {
    const glm::vec3 p = m.r.origin + t * m.r.direction;
    const float val = c.sampleVolume(p), n = std::clamp((val - v.minValue) * inv, 0.0f, 1.0f);
    glm::vec4 rgba = c.classify(val, p);
    if (!c.kept(p)) rgba.w = 0.0f;
    const float delta = n > maxN ? n - maxN : 0.0f;
    maxN = std::max(maxN, n);
    const glm::vec4 tfRgba = rgba;
    if (rgba.w <= 0.0f) {
      rec.sample(c, t, p, val, tfRgba, 0.0f, glm::vec4(C, A));
      continue;
    }
    rgba.w = s.opacityCorrection ? correctOpacity(rgba.w, m.opacityStep) : std::min(rgba.w, 1.0f);
    glm::vec3 col = c.shade(glm::vec3(rgba), p, c.rayDirection);
    if (c.occluded()) col = c.ambient(col, p);
    const float beta = 1.0f - delta * (1.0f + std::min(g, 0.0f));
    C = beta * C + (1.0f - beta * A) * rgba.w * col;
    A = beta * A + (1.0f - beta * A) * rgba.w;
    rec.sample(c, t, p, val, tfRgba, rgba.w, glm::vec4(C, A), beta);
    if (A > s.earlyTermination && g <= -1.0f) {
      rec.stop(RayStop::EarlyTermination, t);
      break;
    }
  }
  rec.stop(RayStop::LeftBox, m.t1);
  if (g > 0.0f) {
    // The MIP end: the TF's colour and opacity at the maximum (premultiplied), blended in by gamma.
    const glm::vec4 mip = c.classify(v.minValue + maxN * range, m.r.origin);
    const float aMax = std::clamp(mip.w, 0.0f, 1.0f);
    C = glm::mix(C, glm::vec3(mip) * aMax, g);
    A = glm::mix(A, aMax, g);
  }
  return {C + (1.0f - A) * s.background, A};
}

// What compositing reads per render besides the context: the terms that are on.
struct CompositeTerms {
  bool shaded, occluded, illustrate;
  float gMax, depthScale;  // largest gradient; 1 / the box diagonal in march units (depth 0..1 across it)
};

// One classified sample's premultiplied contribution: the opacity after the illustration factor and the
// step's correction, and its (lit, occluded, depth-cued) colour.
glm::vec4 compositeSample(const Ctx& c, const CompositeTerms& k, glm::vec4 rgba, glm::vec3 p, float depth, float step) {
  const RenderSettings& s = c.s;
  const glm::vec3 d = c.rayDirection;
  if (k.illustrate) {
    const glm::vec3 gv = c.gradient(p);
    const float gl = glm::length(gv);
    rgba.w =
        std::min(1.0f, rgba.w * illustrationOpacityFactor(s, gl, k.gMax, gl > 1e-6f ? glm::dot(gv / gl, d) : 1.0f));
  }
  const float a = step == 1.0f || !s.opacityCorrection ? std::min(rgba.w, 1.0f) : correctOpacity(rgba.w, step);
  glm::vec3 col = k.shaded ? c.shade(glm::vec3(rgba), p, d) : glm::vec3(rgba);
  if (k.occluded) col = c.ambient(col, p);
  if (s.depthCueK > 0.0f) col = depthCue(s, col, depth);
  return {col, a};
}

// Front to back: C += (1 - A) a_i C_i, A += (1 - A) a_i, stop when A > 0.99. The position advances
// incrementally; the brick is looked up only when the sample enters a new one. With the bound volume: jump
// where nothing within reach leaves the TF's leading transparent run (as MIP does); else whole transparent
// bricks.
template <class Rec>
glm::vec4 castComposite(const Ctx& c, const March& m, const MarchPlan& plan, Rec& rec) {
  const RenderSettings& s = c.s;
  const Scene& sc = c.sc;
  const FastTf tfFast(sc.tf);
  const bool linear = s.interpolation == volume::Interpolation::Linear;
  const float transparent = plan.transparentBelow, step = m.step;
  const volume::BoundGrid* bound = plan.boundJump && s.mode == Mode::Composite ? sc.skipBound : nullptr;
  const bool skip = plan.brickSkip && s.mode == Mode::Composite;
  const int jump = volume::boundJumpSamples(step);
  const CompositeTerms k{s.shading != Shading::None && c.shadeable(), c.occluded(),
                         (s.boundaryK > 0.0f || s.silhouetteK > 0.0f) && sc.gradients,
                         sc.gradients ? sc.gradients->maxMagnitude : 0.0f,
                         1.0f / std::max(1e-6f, glm::length(*c.toWorld * c.hi))};
  glm::vec3 C(0.0f);
  float A = 0.0f, t = m.t, brickExit = -1.0f;  // samples before brickExit lie in a brick found non-empty
  glm::vec3 p = m.r.origin + t * m.r.direction;
  const glm::vec3 dp = step * m.r.direction;
  // After a sample above the transparent run the bound is not read: one of that sample's corners is above the
  // run, within step + 2 voxels (per axis) of the next sample's voxel, so a read would seldom jump (the bound covers
  // 4 voxels below and 5 above), and sparing it saves a gather. A jump passes over transparent samples only, so the
  // picture is the same either way. The packets follow the same rule.
  constexpr float kSkipReach = static_cast<float>(volume::kBoundSkipVoxels);  // the bound's reach less 2
  bool checkBound = true;
  int recheckIn = 0;  // due samples until the bound is read again after a read that found no jump
  for (; t <= m.t1; t += step, p += dp) {
    if (bound && (checkBound || step > kSkipReach) && recheckIn-- <= 0) {
      const glm::ivec3 q = glm::ivec3(glm::clamp(p, glm::vec3(0.0f), c.hi));
      if (bound->at(q) <= transparent) {
        rec.skip(t, t + static_cast<float>(jump) * step);
        t += static_cast<float>(jump - 1) * step;  // the loop adds the last step
        p += static_cast<float>(jump - 1) * dp;
        continue;
      }
      recheckIn = volume::kBoundRecheckSamples;
    }
    if (skip && t > brickExit) {  // entering another brick: skip it whole when the TF makes it transparent
      float exitT;
      if (sc.bricks->empty[enterBrick(*sc.bricks, m.r, p, t, exitT)] != 0) {
        const float from = t;
        skipBrick(m.r, step, exitT, t, p);
        rec.skip(from, t + step);
        continue;
      }
      brickExit = exitT;
    }
    const float val = linear ? c.linear(p) : c.sampleVolume(p);
    checkBound = !(val > transparent);
    glm::vec4 rgba = s.mode == Mode::Tf2d ? c.classify(val, p) : tfFast(val);
    if (c.keep && !c.kept(p)) rgba.w = 0.0f;
    if (rgba.w <= 0.0f) {
      rec.sample(c, t, p, val, rgba, 0.0f, glm::vec4(C, A));
      continue;
    }
    const glm::vec4 ca =
        compositeSample(c, k, rgba, p, k.depthScale > 0 ? (t - m.t0) * k.depthScale : 0.0f, m.opacityStep);
    C += (1.0f - A) * ca.w * glm::vec3(ca);
    A += (1.0f - A) * ca.w;
    rec.sample(c, t, p, val, rgba, ca.w, glm::vec4(C, A));
    if (A > s.earlyTermination) {
      rec.stop(RayStop::EarlyTermination, t);
      break;
    }
  }
  rec.stop(RayStop::LeftBox, m.t1);
  return {C + (1.0f - A) * s.background, A};
}

// castRay with the render's plan and march transform (renderImage makes them once) and a recorder (NoTrace:
// none): the march ray r (marchRay) of the world direction `world`.
template <class Rec>
glm::vec4 castRayPlanned(const Scene& sc, const RenderSettings& s, const MarchPlan& plan, const MarchTransform& mt,
                         const Ray& r, glm::vec3 world, float jitter, Rec& rec) {
  const volume::Volume& v = *sc.volume;
  const glm::vec3 hi = glm::vec3(v.dims) - 1.0f;
  const glm::vec4 bg(s.background, 0.0f);
  float t0, t1;
  if (v.empty() || !visibleRange(r, s, hi, t0, t1)) return bg;
  const float step = marchStep(s);
  const Ctx c{sc, s, v, hi, greyMapping(v.minValue, v.maxValue), -glm::normalize(s.lightDirection), world, &mt.toWorld};
  const March m{r, t0, t1, t0 + jitter * step, step, opacityExponent(s, v, step)};
  switch (s.mode) {
    case Mode::Slicer:
      return castSlicer(c, m, bg, rec);
    case Mode::Mip:
      return castMip(c, m, plan, rec);
    case Mode::Average:
      return castAverage(c, m, rec);
    case Mode::Iso:
      return castIso(c, m, jitter, bg, rec);
    case Mode::Mida:
      return castMida(c, m, rec);
    case Mode::Composite:
    case Mode::Tf2d:
      return castComposite(c, m, plan, rec);
  }
  return bg;
}

glm::vec4 castVolume(const Scene& sc, const RenderSettings& s, const MarchPlan& plan, const MarchTransform& mt,
                     const Ray& world, float jitter) {
  NoTrace none;
  return castRayPlanned(sc, s, plan, mt, mt(world), world.direction, jitter, none);
}

// The volume in front of an opaque surface (a ray marched up to it) over that surface: castRayPlanned's loop for one
// layer that ends the ray.
glm::vec4 overOpaqueMesh(const Scene& sc, const RenderSettings& s, glm::vec4 front, const MeshHit& hit,
                         glm::vec3 direction) {
  const glm::vec4 v = volumeLayer(s.mode, front, s.background);
  if (v.w > s.earlyTermination) return {glm::vec3(v) + (1.0f - v.w) * s.background, v.w};  // as the loop stops
  const glm::vec4 m = shadeMeshHit(sc.meshes->meshes()[static_cast<size_t>(hit.mesh)], hit, s, direction);
  const glm::vec3 C = glm::vec3(v) + (1.0f - v.w) * glm::vec3(m);
  const float A = v.w + (1.0f - v.w) * m.w;
  return {C + (1.0f - A) * s.background, A};
}

// A ray through the meshes hit (n of them, nearest first): the volume from the ray's start to the first surface,
// that surface, the volume to the next, and so on, front to back (C += (1 - A) c, A += (1 - A) a for each part); each
// part of the volume marches from where the previous surface was. part(ray) gives a part's premultiplied colour
// (castVolume), seen(i, shaded, C, A) hears of each surface composited. shaders/raycast.frag's MESH_LAYERS does the
// same with the layers the GPU peels.
template <class Part, class Seen>
glm::vec4 throughMeshes(const Scene& sc, const RenderSettings& s, const Ray& world, const MeshHit* hits, int n,
                        Part&& part, Seen&& seen) {
  glm::vec3 C(0.0f);
  float A = 0.0f;
  Ray piece = world;
  for (int i = 0; i <= n; ++i) {
    piece.tMax = i < n ? std::min(hits[i].t, world.tMax) : world.tMax;
    const glm::vec4 v = volumeLayer(s.mode, part(piece), s.background);
    C += (1.0f - A) * glm::vec3(v);
    A += (1.0f - A) * v.w;
    if (i == n || A > s.earlyTermination) break;
    const glm::vec4 m =
        shadeMeshHit(sc.meshes->meshes()[static_cast<size_t>(hits[i].mesh)], hits[i], s, world.direction);
    C += (1.0f - A) * glm::vec3(m);
    A += (1.0f - A) * m.w;
    seen(i, m, C, A);
    if (m.w >= 1.0f) break;  // an opaque surface ends the ray (nothing behind it adds)
    piece.tMin = hits[i].t;
  }
  return {C + (1.0f - A) * s.background, A};
}

// The meshes a ray meets, nearest first (none without meshes).
int meshHits(const Scene& sc, const Ray& world, MeshHit (&hits)[kMaxMeshLayers]) {
  return sc.meshes ? sc.meshes->trace(world, std::span(hits, static_cast<size_t>(sc.meshes->layersNeeded()))) : 0;
}

glm::vec4 castRayPlanned(const Scene& sc, const RenderSettings& s, const MarchPlan& plan, const MarchTransform& mt,
                         const Ray& world, float jitter) {
  MeshHit hits[kMaxMeshLayers];
  const int n = meshHits(sc, world, hits);
  if (n == 0) return castVolume(sc, s, plan, mt, world, jitter);
  return throughMeshes(
      sc, s, world, hits, n, [&](const Ray& part) { return castVolume(sc, s, plan, mt, part, jitter); },
      [](int, glm::vec4, glm::vec3, float) {});
}

// traceRay's part of the volume: its samples recorded into out after the parts before (a compositing mode's
// accumulation continued over what lies in front: C + (1 - A) acc), its stop where it has one.
glm::vec4 traceVolumePart(const Scene& sc, const RenderSettings& s, const MarchPlan& plan, const MarchTransform& mt,
                          const Ray& part, float jitter, glm::vec4 front, RayTrace& out) {
  RayTrace piece;
  Tracer tracer{piece, false, false, std::nullopt};
  const glm::vec4 c = castRayPlanned(sc, s, plan, mt, mt(part), part.direction, jitter, tracer);
  const bool over = accumulatesOpacity(s.mode);
  for (RaySample r : piece.samples) {
    if (over)
      r.acc = glm::vec4(glm::vec3(front) + (1.0f - front.w) * glm::vec3(r.acc), front.w + (1.0f - front.w) * r.acc.w);
    out.samples.push_back(r);
  }
  out.skipped.insert(out.skipped.end(), piece.skipped.begin(), piece.skipped.end());
  out.bisection.insert(out.bisection.end(), piece.bisection.begin(), piece.bisection.end());
  if (piece.bracketLo >= 0.0f) out.bracketLo = piece.bracketLo, out.bracketHi = piece.bracketHi;
  if (piece.stop != RayStop::Missed) out.stop = piece.stop, out.stopT = piece.stopT;
  return c;
}

}  // namespace

glm::vec4 castRay(const Scene& sc, const RenderSettings& s, const Ray& world, float jitter) {
  if (!sc.volume) return glm::vec4(s.background, 0.0f);
  return castRayPlanned(sc, s, planMarch(sc, s), MarchTransform(sc.volume->geometry), world, jitter);
}

RayTrace traceRay(const Scene& sc, const RenderSettings& s, const Ray& world, float jitter) {
  RayTrace out;
  const MarchTransform mt(sc.volume ? sc.volume->geometry : volume::Geometry{});
  out.ray = mt(world);
  out.step = marchStep(s);
  if (sc.volume && !sc.volume->empty())
    visibleRange(out.ray, s, glm::vec3(sc.volume->dims) - 1.0f, out.t0, out.t1);  // Missed stays when it fails
  if (!sc.volume) return out;
  const MarchPlan plan = planMarch(sc, s);
  MeshHit hits[kMaxMeshLayers];
  const int n = meshHits(sc, world, hits);
  if (n == 0) {
    Tracer tracer{out, false, false, std::nullopt};
    out.color = castRayPlanned(sc, s, plan, mt, out.ray, world.direction, jitter, tracer);
    return out;
  }
  // Through the meshes: each part's samples, each surface composited; an opaque one ends the ray (RayStop::Mesh).
  glm::vec4 front(0.0f);
  out.color = throughMeshes(
      sc, s, world, hits, n,
      [&](const Ray& part) { return traceVolumePart(sc, s, plan, mt, part, jitter, front, out); },
      [&](int i, glm::vec4 m, glm::vec3 C, float A) {
        const float t = hits[i].t / mt.hmin;  // march units, as the samples'
        out.meshes.push_back({t, hits[i].mesh, m, glm::vec4(C, A)});
        front = glm::vec4(C, A);
        if (m.w >= 1.0f) out.stop = RayStop::Mesh, out.stopT = t;
      });
  return out;
}

std::string visibilityJson(const VisibilityHistogram& vh) {
  const nlohmann::json j = {{"lo", vh.lo},         {"hi", vh.hi},
                            {"pixels", vh.pixels}, {"total", vh.total()},
                            {"bins", vh.bins},     {"note", "per bin: opacity x transmittance, summed over pixels"}};
  return j.dump(1) + "\n";
}

double VisibilityHistogram::total() const {
  double t = 0.0;
  for (const double b : bins) t += b;
  return t;
}

// Here beside traceRay: its recorder is a parameter of the per-mode functions of this file.
VisibilityHistogram visibilityHistogram(const Scene& sc, const RenderSettings& s, const VolumeCamera& cam, int w, int h,
                                        int bins) {
  if (!accumulatesOpacity(s.mode))
    throw Error("visibility histogram", "the compositing modes alone (composite, tf2d, mida) accumulate opacity");
  if (bins < 1) throw Error("visibility histogram", "needs at least 1 bin");
  VisibilityHistogram out;
  out.lo = sc.tf.lo, out.hi = sc.tf.hi, out.pixels = std::max(w, 0) * std::max(h, 0);
  out.bins.assign(static_cast<size_t>(bins), 0.0);
  if (!sc.volume || sc.volume->empty() || out.pixels == 0) return out;
  const float scale = out.hi > out.lo ? static_cast<float>(bins) / (out.hi - out.lo) : 0.0f;
  const MarchPlan plan = planMarch(sc, s);
  const MarchTransform mt(sc.volume->geometry);
  const PixelRays camRays(cam, w, h);
  tbb::enumerable_thread_specific<std::vector<double>> local([&] { return std::vector<double>(out.bins.size()); });
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    std::vector<double>& mine = local.local();
    for (int y = rows.begin(); y < rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        const Ray world = camRays(static_cast<float>(x), static_cast<float>(y));
        const float jitter = s.jitter ? util::pixelHash(x, y, s.jitterSeed) : 0.0f;
        MeshHit hits[kMaxMeshLayers];
        const int n = meshHits(sc, world, hits);
        float front = 1.0f;
        auto part = [&](const Ray& piece) {
          VisibilityRec rec{mine, out.lo, scale, front};
          return castRayPlanned(sc, s, plan, mt, mt(piece), piece.direction, jitter, rec);
        };
        if (n == 0)
          part(world);
        else
          throughMeshes(sc, s, world, hits, n, part, [&](int, glm::vec4, glm::vec3, float A) { front = 1.0f - A; });
      }
  });
  for (const auto& l : local)
    for (size_t b = 0; b < l.size(); ++b) out.bins[b] += l[b];
  return out;
}

bool firstHit(const Scene& sc, const RenderSettings& s, const Ray& world, float& tHit, float& value) {
  if (!sc.volume || sc.volume->empty()) return false;
  const volume::Volume& v = *sc.volume;
  const Ray r = marchRay(world, v.geometry);
  const glm::vec3 hi = glm::vec3(v.dims) - 1.0f;
  float t0, t1;
  if (!visibleRange(r, s, hi, t0, t1)) return false;
  const float step = marchStep(s);
  auto f = [&](float t) { return volume::sample(v, r.origin + t * r.direction, s.interpolation); };
  if (s.mode == Mode::Slicer) {  // the point on the slicer's plane
    tHit = slicerPlaneT(r, world.direction, MarchTransform(v.geometry).toWorld, hi);
    if (!(tHit >= t0 && tHit <= t1)) return false;
    value = f(tHit);
    return true;
  }
  float A = 0.0f, prev = t0;
  for (float t = t0; t <= t1; prev = t, t += step) {
    const float val = f(t);
    if (s.mode == Mode::Iso) {
      if (val < s.isoValue) continue;
      NoTrace none;
      tHit = s.bisection && t > t0 ? bisectIso(f, prev, t, s.isoValue, s.bisectionSteps, none) : t;
      value = f(tHit);
      return true;
    }
    const float tfa = sc.tf.lookup(val).w;
    const float a = s.opacityCorrection ? correctOpacity(tfa, opacityExponent(s, v, step)) : std::min(tfa, 1.0f);
    A += (1.0f - A) * a;
    if (A > 0.5f) {
      tHit = t;
      value = val;
      return true;
    }
  }
  return false;
}

namespace {
// The pixels (x0, y0, x1, y1; row 0 at the top) whose rays can meet the (cropped) box: the rectangle around its
// projected corners plus a pixel of margin; the whole image when a corner is not in front of the eye. Rays outside
// it miss the box (it is convex), so their tiles are left at the background, as VTK's ray casters leave the
// pixels outside the volume's projection.
glm::ivec4 coveredPixels(const VolumeCamera& cam, const volume::Volume& v, const RenderSettings& s, int w, int h) {
  const glm::vec3 hi = glm::vec3(v.dims) - 1.0f;
  const glm::vec3 lo = glm::clamp(s.cropMin, 0.0f, 1.0f) * hi, up = glm::clamp(s.cropMax, 0.0f, 1.0f) * hi;
  glm::vec2 a(1e30f), b(-1e30f);
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 c((k & 1) ? up.x : lo.x, (k & 2) ? up.y : lo.y, (k & 4) ? up.z : lo.z);
    glm::vec2 px;
    if (!cam.project(glm::vec3(v.geometry.toWorld(c)), w, h, px)) return {0, 0, w, h};
    a = glm::min(a, px), b = glm::max(b, px);
  }
  return {std::max(0, static_cast<int>(std::floor(a.x)) - 1), std::max(0, static_cast<int>(std::floor(a.y)) - 1),
          std::min(w, static_cast<int>(std::ceil(b.x)) + 2), std::min(h, static_cast<int>(std::ceil(b.y)) + 2)};
}
}  // namespace

bool renderImage(const Scene& sc, const RenderSettings& s, const VolumeCamera& cam, int w, int h, Image& out,
                 const std::atomic<bool>* cancel) {
  out.width = w;
  out.height = h;
  const glm::vec4 background(s.background, 0.0f);
  if (!sc.volume || sc.volume->empty() || w <= 0 || h <= 0) {
    out.pixels.assign(static_cast<size_t>(std::max(w, 0)) * std::max(h, 0), background);
    return true;
  }
  // Every pixel is written by its tile (the background where no ray meets the box), so a frame of the same size
  // does not fill the image first: a serial pass over it was 2% of a frame.
  out.pixels.resize(static_cast<size_t>(w) * h);
  constexpr int kTile = 16;
  const MarchPlan plan = planMarch(sc, s);       // once per render: skipping and packets
  const MarchTransform mt(sc.volume->geometry);  // world rays into index space
  const PixelRays camRays(cam, w, h);
  // With meshes every pixel may show one. Opaque ones end the rays: the packets march up to them (the ray's tMax)
  // and the surface goes behind; translucent ones take castRay's path, which marches on behind them.
  const bool withMeshes = sc.meshes && !sc.meshes->empty();
  const bool opaqueMeshes = withMeshes && sc.meshes->layersNeeded() == 1;
  const bool mipPackets = plan.mipPackets;
  const bool packets = (!withMeshes || opaqueMeshes) && (plan.mipPackets || plan.compositePackets);
  const int tx = (w + kTile - 1) / kTile, ty = (h + kTile - 1) / kTile;
  const glm::ivec4 covered = withMeshes ? glm::ivec4(0, 0, w, h) : coveredPixels(cam, *sc.volume, s, w, h);
  std::atomic<bool> stopped{false};
  tbb::parallel_for(0, tx * ty, [&](int tile) {
    const int x0 = (tile % tx) * kTile, y0 = (tile / tx) * kTile, x1 = std::min(x0 + kTile, w);
    const int yEnd = std::min(y0 + kTile, h);
    const bool cancelled = cancel && cancel->load(std::memory_order_relaxed);
    if (cancelled) stopped = true;
    if (cancelled || x1 <= covered.x || x0 >= covered.z || y0 + kTile <= covered.y || y0 >= covered.w) {
      for (int y = y0; y < yEnd; ++y) std::fill_n(&out.at(x0, y), x1 - x0, background);
      return;
    }
    // Packets: rows of a tile, kPacketRays / kTile at a time (they give each pixel castRay's colour). A tile cut
    // by the image's right edge repeats its last pixel in the spare lanes (not written), so narrow images and
    // their edges stay on the fast path.
    static_assert(detail::kPacketRays % kTile == 0);
    constexpr int kRows = detail::kPacketRays / kTile;
    for (int y = y0; y < yEnd;) {
      if (packets && y + kRows <= yEnd) {
        Ray rays[detail::kPacketRays];
        glm::vec3 views[detail::kPacketRays];
        float jitter[detail::kPacketRays];
        glm::vec4 colours[detail::kPacketRays];
        MeshHit hits[detail::kPacketRays];
        bool hit[detail::kPacketRays] = {};
        for (int k = 0; k < detail::kPacketRays; ++k) {
          const int px = std::min(x0 + k % kTile, x1 - 1), py = y + k / kTile;
          Ray world = camRays(static_cast<float>(px), static_cast<float>(py));
          if (opaqueMeshes && (hit[k] = sc.meshes->trace(world, std::span(&hits[k], 1)) == 1))
            world.tMax = std::min(world.tMax, hits[k].t);
          rays[k] = mt(world);
          views[k] = world.direction;
          jitter[k] = s.jitter ? util::pixelHash(px, py, s.jitterSeed) : 0.0f;
        }
        if (mipPackets)
          detail::castMipPackets(sc, s, rays, jitter, colours);
        else
          detail::castCompositePackets(sc, s, rays, views, jitter, colours);
        for (int k = 0; k < detail::kPacketRays; ++k) {
          if (x0 + k % kTile >= x1) continue;
          out.at(x0 + k % kTile, y + k / kTile) =
              hit[k] ? overOpaqueMesh(sc, s, colours[k], hits[k], views[k]) : colours[k];
        }
        y += kRows;
        continue;
      }
      for (int x = x0; x < x1; ++x) {
        const Ray r = camRays(static_cast<float>(x), static_cast<float>(y));
        out.at(x, y) = castRayPlanned(sc, s, plan, mt, r, s.jitter ? util::pixelHash(x, y, s.jitterSeed) : 0.0f);
      }
      ++y;
    }
  });
  return !stopped;
}

uint8_t channelByte(float x) {
  return static_cast<uint8_t>(std::clamp(x, 0.0f, 1.0f) * 255.0f + 0.5f);
}

std::vector<uint8_t> toRgba8(const Image& img) {
  std::vector<uint8_t> px(img.pixels.size() * 4);
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    const glm::vec4 p = img.pixels[i];
    for (int k = 0; k < 3; ++k) px[4 * i + k] = channelByte(p[k]);
    px[4 * i + 3] = 255;
  }
  return px;
}

}  // namespace vislab::render
