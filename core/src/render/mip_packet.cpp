#include "mip_packet.h"

#include <cmath>
#include <limits>

#include "vislab/volume/dilated_max.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define VISLAB_MIP_AVX2 1
#endif

namespace vislab::render::detail {

#ifdef VISLAB_MIP_AVX2
namespace {
bool hasAvx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}

struct Vec8 {
  __m256 x, y, z;
};

__attribute__((target("avx2"))) inline __m256 gather(const float* base, __m256i idx, __m256 mask) {
  return _mm256_mask_i32gather_ps(_mm256_setzero_ps(), base, idx, mask, 4);
}

__attribute__((target("avx2"))) inline __m256 lerp8(__m256 a, __m256 b, __m256 f) {
  return _mm256_add_ps(a, _mm256_mul_ps(f, _mm256_sub_ps(b, a)));
}

// One slice of the trilinear sample: bilinear over the corners d, d + sx, d + sy, d + sy + sx.
__attribute__((target("avx2"))) inline __m256 slice8(const float* data, __m256i d, __m256i sx, __m256i sy, __m256 fx,
                                                      __m256 fy, __m256 mask) {
  const __m256 d00 = gather(data, d, mask), d10 = gather(data, _mm256_add_epi32(d, sx), mask);
  const __m256 d01 = gather(data, _mm256_add_epi32(d, sy), mask);
  const __m256 d11 = gather(data, _mm256_add_epi32(_mm256_add_epi32(d, sy), sx), mask);
  return lerp8(lerp8(d00, d10, fx), lerp8(d01, d11, fx), fy);
}

// castRay's sampleLinearInside, lane by lane: bilinear in x and y on two slices, then linear in z, the
// neighbour offsets 0 at the far border. base: (z0 dy + y0) dx + x0 of the clamped position pc.
__attribute__((target("avx2"))) inline __m256 trilinear8(const float* data, glm::ivec3 dims, const Vec8& pc, __m256i x0,
                                                         __m256i y0, __m256i z0, __m256i base, __m256 mask) {
  const __m256i one = _mm256_set1_epi32(1);
  const __m256i sx = _mm256_and_si256(_mm256_cmpgt_epi32(_mm256_set1_epi32(dims.x - 1), x0), one);
  const __m256i sy = _mm256_and_si256(_mm256_cmpgt_epi32(_mm256_set1_epi32(dims.y - 1), y0), _mm256_set1_epi32(dims.x));
  const __m256i sz =
      _mm256_and_si256(_mm256_cmpgt_epi32(_mm256_set1_epi32(dims.z - 1), z0), _mm256_set1_epi32(dims.x * dims.y));
  const __m256 fx = _mm256_sub_ps(pc.x, _mm256_cvtepi32_ps(x0)), fy = _mm256_sub_ps(pc.y, _mm256_cvtepi32_ps(y0));
  const __m256 fz = _mm256_sub_ps(pc.z, _mm256_cvtepi32_ps(z0));
  const __m256 lower = slice8(data, base, sx, sy, fx, fy, mask);
  const __m256 upper = slice8(data, _mm256_add_epi32(base, sz), sx, sy, fx, fy, mask);
  return lerp8(lower, upper, fz);
}

__attribute__((target("avx2"))) void castMipPacketAvx2(const Scene& sc, const RenderSettings& s, const Ray* rays,
                                                       const float* jitter, glm::vec4* out) {
  const volume::Volume& v = *sc.volume;
  const glm::vec3 hi = glm::vec3(v.dims) - 1.0f;
  const float step = s.step > 1e-4f ? s.step : 1.0f;
  const int jump = static_cast<int>(std::floor(static_cast<float>(volume::kMipSkipVoxels) / step)) + 1;
  const float jumpT = static_cast<float>(jump) * step;
  alignas(32) float t[8], t1[8], px[8], py[8], pz[8], dx[8], dy[8], dz[8], jx[8], jy[8], jz[8];
  bool visible[8];
  for (int k = 0; k < 8; ++k) {
    float a = 0.0f, b = 0.0f;
    visible[k] = visibleRange(rays[k], s, hi, a, b);
    const glm::vec3 d = rays[k].direction, dp = step * d, jp = static_cast<float>(jump) * dp;
    t[k] = a + jitter[k] * step;
    t1[k] = visible[k] ? b : -std::numeric_limits<float>::infinity();
    const glm::vec3 p = rays[k].origin + t[k] * d;
    px[k] = p.x, py[k] = p.y, pz[k] = p.z, dx[k] = dp.x, dy[k] = dp.y, dz[k] = dp.z, jx[k] = jp.x, jy[k] = jp.y, jz[k] = jp.z;
  }
  __m256 T = _mm256_load_ps(t);
  const __m256 T1 = _mm256_load_ps(t1);
  Vec8 P{_mm256_load_ps(px), _mm256_load_ps(py), _mm256_load_ps(pz)};
  const Vec8 DP{_mm256_load_ps(dx), _mm256_load_ps(dy), _mm256_load_ps(dz)};
  const Vec8 JP{_mm256_load_ps(jx), _mm256_load_ps(jy), _mm256_load_ps(jz)};
  const __m256 zero = _mm256_setzero_ps(), hx = _mm256_set1_ps(hi.x), hy = _mm256_set1_ps(hi.y), hz = _mm256_set1_ps(hi.z);
  const __m256 stepV = _mm256_set1_ps(step), jumpV = _mm256_set1_ps(jumpT), maxV = _mm256_set1_ps(v.maxValue);
  const __m256i dxI = _mm256_set1_epi32(v.dims.x), dyI = _mm256_set1_epi32(v.dims.y);
  const float* bound = sc.mipBound->data.data();
  __m256 best = _mm256_set1_ps(-1e30f);
  __m256 active = _mm256_cmp_ps(T, T1, _CMP_LE_OQ);
  while (_mm256_movemask_ps(active)) {
    const Vec8 pc{_mm256_min_ps(_mm256_max_ps(P.x, zero), hx), _mm256_min_ps(_mm256_max_ps(P.y, zero), hy),
                  _mm256_min_ps(_mm256_max_ps(P.z, zero), hz)};
    const __m256i x0 = _mm256_cvttps_epi32(pc.x), y0 = _mm256_cvttps_epi32(pc.y), z0 = _mm256_cvttps_epi32(pc.z);
    const __m256i base = _mm256_add_epi32(_mm256_mullo_epi32(_mm256_add_epi32(_mm256_mullo_epi32(z0, dyI), y0), dxI), x0);
    // The bound at the truncated position (castRay's MIP: the jump needs no sample).
    const __m256 skip = _mm256_and_ps(active, _mm256_cmp_ps(gather(bound, base, active), best, _CMP_LE_OQ));
    const __m256 take = _mm256_andnot_ps(skip, active);
    if (_mm256_movemask_ps(take)) {
      const __m256 val = trilinear8(v.data.data(), v.dims, pc, x0, y0, z0, base, take);
      best = _mm256_blendv_ps(best, _mm256_max_ps(best, val), take);
    }
    const __m256 dt = _mm256_blendv_ps(stepV, jumpV, skip);
    T = _mm256_blendv_ps(T, _mm256_add_ps(T, dt), active);
    P.x = _mm256_blendv_ps(P.x, _mm256_add_ps(P.x, _mm256_blendv_ps(DP.x, JP.x, skip)), active);
    P.y = _mm256_blendv_ps(P.y, _mm256_add_ps(P.y, _mm256_blendv_ps(DP.y, JP.y, skip)), active);
    P.z = _mm256_blendv_ps(P.z, _mm256_add_ps(P.z, _mm256_blendv_ps(DP.z, JP.z, skip)), active);
    // Lanes end past t1, or once the maximum reaches the volume's (castRay breaks there).
    active = _mm256_and_ps(active, _mm256_cmp_ps(T, T1, _CMP_LE_OQ));
    active = _mm256_andnot_ps(_mm256_cmp_ps(best, maxV, _CMP_GE_OQ), active);
  }
  alignas(32) float b[8];
  _mm256_store_ps(b, best);
  const float scale = v.maxValue > 0 ? 1.0f / v.maxValue : 1.0f;
  for (int k = 0; k < 8; ++k) {
    if (!visible[k]) {
      out[k] = glm::vec4(s.background, 0.0f);
      continue;
    }
    const float g = std::fmin(std::fmax(b[k] * scale, 0.0f), 1.0f);
    out[k] = {g, g, g, 1.0f};
  }
}
}  // namespace
#endif

bool mipPacketApplies(const Scene& sc, const RenderSettings& s) {
#ifdef VISLAB_MIP_AVX2
  return hasAvx2() && s.mode == Mode::Mip && s.interpolation == volume::Interpolation::Linear && s.emptySpaceSkipping &&
         sc.volume && !sc.volume->empty() && sc.mipBound && sc.mipBound->dims == sc.volume->dims &&
         sc.volume->voxelCount() < (size_t{1} << 31);
#else
  (void)sc;
  (void)s;
  return false;
#endif
}

void castMipPacket(const Scene& sc, const RenderSettings& s, const Ray* rays, const float* jitter, glm::vec4* out) {
#ifdef VISLAB_MIP_AVX2
  castMipPacketAvx2(sc, s, rays, jitter, out);
#else
  (void)sc, (void)s, (void)rays, (void)jitter, (void)out;
#endif
}

}  // namespace vislab::render::detail
