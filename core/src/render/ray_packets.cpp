#include "ray_packets.h"

#include "vislab/render/settings_fields.h"

#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>
#include <variant>

#include "approx_math.h"
#include "vislab/util/cpu.h"
#include "vislab/volume/bound_grid.h"
#include "vislab/volume/gradient.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define VISLAB_PACKETS_AVX2 1
#endif

namespace vislab::render::detail {

#ifdef VISLAB_PACKETS_AVX2
namespace {
struct Vec8 {
  __m256 x, y, z;
};

// A position clamped to the box, its truncated voxel and that voxel's index (z0 dy + y0) dx + x0: where the
// bound is read and the trilinear corners start (castRay: the clamped p and sampleLinearInside's x0, y0, z0).
struct Cell8 {
  Vec8 pc;
  __m256i x0, y0, z0, base;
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

// Corners (d, d + 1) of eight lanes as 64-bit pairs: half the gathered elements of two 32-bit gathers each.
// Only where every sampled lane has x0 < dx - 1, so d + 1 is its own neighbour (and inside the volume).
__attribute__((target("avx2"))) inline void gatherPairs8(const float* data, __m256i d, __m256 mask, __m256& left,
                                                         __m256& right) {
  const auto* base = reinterpret_cast<const double*>(data);
  const __m256i m = _mm256_castps_si256(mask);
  const __m256d mLo = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm256_castsi256_si128(m)));
  const __m256d mHi = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm256_extracti128_si256(m, 1)));
  const __m256d zero = _mm256_setzero_pd();
  const __m256 lo = _mm256_castpd_ps(_mm256_mask_i32gather_pd(zero, base, _mm256_castsi256_si128(d), mLo, 4));
  const __m256 hi = _mm256_castpd_ps(_mm256_mask_i32gather_pd(zero, base, _mm256_extracti128_si256(d, 1), mHi, 4));
  // lo = a0 b0 a1 b1 | a2 b2 a3 b3, hi = a4 b4 a5 b5 | a6 b6 a7 b7
  left = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(lo, hi, 0x88)), 0xD8));
  right = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(lo, hi, 0xDD)), 0xD8));
}

__attribute__((target("avx2"))) inline __m256 slicePairs8(const float* data, __m256i d, __m256i sy, __m256 fx,
                                                          __m256 fy, __m256 mask) {
  __m256 d00, d10, d01, d11;
  gatherPairs8(data, d, mask, d00, d10);
  gatherPairs8(data, _mm256_add_epi32(d, sy), mask, d01, d11);
  return lerp8(lerp8(d00, d10, fx), lerp8(d01, d11, fx), fy);
}

// The weights and neighbour offsets of castRay's sampleLinearInside, lane by lane: fx, fy, fz and the +x, +y, +z
// offsets, 0 at the far border (where the weight is 0 anyway).
struct Weights8 {
  __m256i sx, sy, sz;
  __m256 fx, fy, fz;
};

__attribute__((target("avx2"))) inline Weights8 weights8(glm::ivec3 dims, const Cell8& q) {
  const __m256i one = _mm256_set1_epi32(1);
  Weights8 w;
  w.sx = _mm256_and_si256(_mm256_cmpgt_epi32(_mm256_set1_epi32(dims.x - 1), q.x0), one);
  w.sy = _mm256_and_si256(_mm256_cmpgt_epi32(_mm256_set1_epi32(dims.y - 1), q.y0), _mm256_set1_epi32(dims.x));
  w.sz = _mm256_and_si256(_mm256_cmpgt_epi32(_mm256_set1_epi32(dims.z - 1), q.z0), _mm256_set1_epi32(dims.x * dims.y));
  w.fx = _mm256_sub_ps(q.pc.x, _mm256_cvtepi32_ps(q.x0));
  w.fy = _mm256_sub_ps(q.pc.y, _mm256_cvtepi32_ps(q.y0));
  w.fz = _mm256_sub_ps(q.pc.z, _mm256_cvtepi32_ps(q.z0));
  return w;
}

// castRay's sampleLinearInside, lane by lane: bilinear in x and y on two slices, then linear in z.
__attribute__((target("avx2"))) inline __m256 trilinear8(const float* data, glm::ivec3 dims, const Cell8& q,
                                                         __m256 mask) {
  const Weights8 w = weights8(dims, q);
  const __m256 border = _mm256_and_ps(mask, _mm256_castsi256_ps(_mm256_cmpeq_epi32(w.sx, _mm256_setzero_si256())));
  if (!_mm256_movemask_ps(border)) {
    const __m256 lower = slicePairs8(data, q.base, w.sy, w.fx, w.fy, mask);
    return lerp8(lower, slicePairs8(data, _mm256_add_epi32(q.base, w.sz), w.sy, w.fx, w.fy, mask), w.fz);
  }
  const __m256 lower = slice8(data, q.base, w.sx, w.sy, w.fx, w.fy, mask);
  const __m256 upper = slice8(data, _mm256_add_epi32(q.base, w.sz), w.sx, w.sy, w.fx, w.fy, mask);
  return lerp8(lower, upper, w.fz);
}

// 32-bit elements at 16-bit voxel indices: voxel idx in the low half, voxel idx + 1 in the high half.
__attribute__((target("avx2"))) inline __m256i gather16(const uint16_t* data, __m256i idx, __m256 mask) {
  return _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), reinterpret_cast<const int*>(data), idx,
                                     _mm256_castps_si256(mask), 2);
}
// The halves as unsigned or (kSigned) as signed 16-bit integers: sign-extended by arithmetic shifts.
template <bool kSigned>
__attribute__((target("avx2"))) inline __m256 lowHalf(__m256i g) {
  if constexpr (kSigned)
    return _mm256_cvtepi32_ps(_mm256_srai_epi32(_mm256_slli_epi32(g, 16), 16));
  else
    return _mm256_cvtepi32_ps(_mm256_and_si256(g, _mm256_set1_epi32(0xFFFF)));
}
template <bool kSigned>
__attribute__((target("avx2"))) inline __m256 highHalf(__m256i g) {
  if constexpr (kSigned)
    return _mm256_cvtepi32_ps(_mm256_srai_epi32(g, 16));
  else
    return _mm256_cvtepi32_ps(_mm256_srli_epi32(g, 16));
}

template <bool kSigned>
__attribute__((target("avx2"))) inline __m256 slice16(const uint16_t* data, __m256i d, __m256i sy, __m256 fx, __m256 fy,
                                                      __m256 mask) {
  const __m256i g0 = gather16(data, d, mask), g1 = gather16(data, _mm256_add_epi32(d, sy), mask);
  return lerp8(lerp8(lowHalf<kSigned>(g0), highHalf<kSigned>(g0), fx),
               lerp8(lowHalf<kSigned>(g1), highHalf<kSigned>(g1), fx), fy);
}

// trilinear8 on the compact volume (volume::CompactVolume): the same values as integers, so the same result.
// At the +x border the high half is some other voxel (or the padding), but its weight fx is exactly 0 there
// (the position is clamped to dims.x - 1), and d + 0 (e - d) = d, as castRay's offset 0 gives.
template <bool kSigned>
__attribute__((target("avx2"))) inline __m256 trilinear16(const uint16_t* data, glm::ivec3 dims, const Cell8& q,
                                                          __m256 mask) {
  const Weights8 w = weights8(dims, q);
  const __m256 lower = slice16<kSigned>(data, q.base, w.sy, w.fx, w.fy, mask);
  return lerp8(lower, slice16<kSigned>(data, _mm256_add_epi32(q.base, w.sz), w.sy, w.fx, w.fy, mask), w.fz);
}

// The constants of a render's MIP loop.
struct PacketParams {
  const volume::Volume* v;
  const float* bound;  // volume::BoundGrid::max
  glm::ivec3 cells;    // the bound grid's
  glm::vec3 hi;
  float step, jumpT;
  int jump;
  const uint16_t* value16;  // the 16-bit voxels (native or the compact copy), or null
  bool signed16;            // value16 holds int16 bit patterns
};

// Where the packets read voxels: the float volume, or 16-bit voxels unsigned or signed.
enum VoxelLanes : int { kFloatLanes, kU16Lanes, kS16Lanes };

// The volume's own 16-bit voxels, else its compact copy's, else null (a float volume: its floats are gathered).
const uint16_t* sixteenBits(const Scene& sc, bool& isSigned) {
  const volume::Volume& v = *sc.volume;
  isSigned = false;
  if (const auto* u = std::get_if<volume::VoxelVector<uint16_t>>(&v.native)) return u->data();
  if (const auto* i = std::get_if<volume::VoxelVector<int16_t>>(&v.native)) {
    isSigned = true;
    return reinterpret_cast<const uint16_t*>(i->data());  // the same bits, sign-extended when read
  }
  if (sc.compact && !sc.compact->empty() && sc.compact->dims == v.dims) {
    isSigned = sc.compact->isSigned;
    return sc.compact->value.data();
  }
  return nullptr;
}

// The constants of a packet render: the compact arrays where the scene has them.
PacketParams packetParams(const Scene& sc, const RenderSettings& s) {
  PacketParams m{sc.volume,
                 sc.skipBound->max.data(),
                 sc.skipBound->cells,
                 glm::vec3(sc.volume->dims) - 1.0f,
                 marchStep(s),
                 0,
                 0,
                 nullptr,
                 false};
  m.jump = volume::boundJumpSamples(m.step);
  m.jumpT = static_cast<float>(m.jump) * m.step;
  m.value16 = sixteenBits(sc, m.signed16);
  return m;
}

// The bound at a cell's voxel (volume::BoundGrid::at): its bound cell's entry, a gather from a grid small enough
// to stay in cache.
__attribute__((target("avx2"))) inline __m256 boundAt(const PacketParams& m, const Cell8& q, __m256 mask) {
  constexpr int s = volume::BoundGrid::kShift;
  const __m256i cx = _mm256_srli_epi32(q.x0, s), cy = _mm256_srli_epi32(q.y0, s), cz = _mm256_srli_epi32(q.z0, s);
  const __m256i i =
      _mm256_add_epi32(_mm256_mullo_epi32(_mm256_add_epi32(_mm256_mullo_epi32(cz, _mm256_set1_epi32(m.cells.y)), cy),
                                          _mm256_set1_epi32(m.cells.x)),
                       cx);
  return gather(m.bound, i, mask);
}
// The sample at a cell, from the 16-bit voxels or the float ones.
template <int kVox>
__attribute__((target("avx2"))) inline __m256 sampleAt(const PacketParams& m, const Cell8& q, __m256 mask) {
  if constexpr (kVox != kFloatLanes)
    return trilinear16<kVox == kS16Lanes>(m.value16, m.v->dims, q, mask);
  else
    return trilinear8(m.v->data.data(), m.v->dims, q, mask);
}

__attribute__((target("avx2"))) inline Cell8 locate(const PacketParams& m, const Vec8& p) {
  const __m256 zero = _mm256_setzero_ps();
  Cell8 q;
  q.pc = {_mm256_min_ps(_mm256_max_ps(p.x, zero), _mm256_set1_ps(m.hi.x)),
          _mm256_min_ps(_mm256_max_ps(p.y, zero), _mm256_set1_ps(m.hi.y)),
          _mm256_min_ps(_mm256_max_ps(p.z, zero), _mm256_set1_ps(m.hi.z))};
  q.x0 = _mm256_cvttps_epi32(q.pc.x), q.y0 = _mm256_cvttps_epi32(q.pc.y), q.z0 = _mm256_cvttps_epi32(q.pc.z);
  const glm::ivec3 d = m.v->dims;
  q.base = _mm256_add_epi32(_mm256_mullo_epi32(_mm256_add_epi32(_mm256_mullo_epi32(q.z0, _mm256_set1_epi32(d.y)), q.y0),
                                               _mm256_set1_epi32(d.x)),
                            q.x0);
  return q;
}

// Eight rays' state: per lane t, end t1, position, step and jump vectors, running maximum, and the lanes
// still marching.
struct RayPacket {
  __m256 T, T1, best, active;
  Vec8 P, DP, JP;
  bool visible[8];
};

__attribute__((target("avx2"))) void startPacket(const PacketParams& m, const RenderSettings& s, const Ray* rays,
                                                 const float* jitter, RayPacket& k) {
  alignas(32) float t[8], t1[8], px[8], py[8], pz[8], dx[8], dy[8], dz[8], jx[8], jy[8], jz[8];
  for (int i = 0; i < 8; ++i) {
    float a = 0.0f, b = 0.0f;
    k.visible[i] = visibleRange(rays[i], s, m.hi, a, b);
    const glm::vec3 d = rays[i].direction, dp = m.step * d, jp = static_cast<float>(m.jump) * dp;
    t[i] = a + jitter[i] * m.step;
    t1[i] = k.visible[i] ? b : -std::numeric_limits<float>::infinity();
    const glm::vec3 p = rays[i].origin + t[i] * d;
    px[i] = p.x, py[i] = p.y, pz[i] = p.z, dx[i] = dp.x, dy[i] = dp.y, dz[i] = dp.z, jx[i] = jp.x, jy[i] = jp.y,
    jz[i] = jp.z;
  }
  k.T = _mm256_load_ps(t);
  k.T1 = _mm256_load_ps(t1);
  k.P = {_mm256_load_ps(px), _mm256_load_ps(py), _mm256_load_ps(pz)};
  k.DP = {_mm256_load_ps(dx), _mm256_load_ps(dy), _mm256_load_ps(dz)};
  k.JP = {_mm256_load_ps(jx), _mm256_load_ps(jy), _mm256_load_ps(jz)};
  k.best = _mm256_set1_ps(greyMapping(m.v->minValue, m.v->maxValue).lo);  // castRay's mipFloor: <= lo is black
  k.active = _mm256_cmp_ps(k.T, k.T1, _CMP_LE_OQ);
}

// How many steps ahead the rows of a lane's sample are asked for: a volume's rows do not stay in cache, and on an
// AVX2 core the out-of-order window does not reach the next step's loads; on the stent CT's Phong frame 1, 2, 3, 4
// and 6 steps ahead took 1, 0.91, 0.90, 0.88 and 0.88 of the time (asking 1 step ahead saved 8% already). A Zen 5
// core (AVX-512) reaches them itself: there the requests cost 13% of the stent's Phong frame and 16% of the MRI
// head's and gain nothing, so they are made only without AVX-512 (CompositeParams::prefetch).
constexpr int kPrefetchSteps = 4;

// The row addresses (d, d + sy, d + sz, d + sy + sz) of the cells kPrefetchSteps steps ahead of the lanes in
// `lanes` (those that sampled this step: they are likely to sample again), in an array of `bytes` a voxel, asked
// for (the position is only a hint: a jump on the way makes it wrong, never unsafe, since locate clamps it).
__attribute__((target("avx2"))) inline void prefetchRows(const PacketParams& m, const void* data, int bytes,
                                                         const RayPacket& r, int lanes) {
  if (!lanes) return;
  const __m256 ahead = _mm256_set1_ps(static_cast<float>(kPrefetchSteps - 1));
  const Vec8 p = {_mm256_add_ps(r.P.x, _mm256_mul_ps(ahead, r.DP.x)),
                  _mm256_add_ps(r.P.y, _mm256_mul_ps(ahead, r.DP.y)),
                  _mm256_add_ps(r.P.z, _mm256_mul_ps(ahead, r.DP.z))};
  const Cell8 q = locate(m, p);
  const Weights8 w = weights8(m.v->dims, q);
  alignas(32) int base[8], sy[8], sz[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(base), q.base);
  _mm256_store_si256(reinterpret_cast<__m256i*>(sy), w.sy);
  _mm256_store_si256(reinterpret_cast<__m256i*>(sz), w.sz);
  for (int bits = lanes; bits; bits &= bits - 1) {
    const int k = __builtin_ctz(static_cast<unsigned>(bits));
    const char* c = static_cast<const char*>(data) + static_cast<size_t>(bytes) * static_cast<size_t>(base[k]);
    const size_t oy = static_cast<size_t>(bytes) * static_cast<size_t>(sy[k]);
    const size_t oz = static_cast<size_t>(bytes) * static_cast<size_t>(sz[k]);
    _mm_prefetch(c, _MM_HINT_T0);
    _mm_prefetch(c + oy, _MM_HINT_T0);
    _mm_prefetch(c + oz, _MM_HINT_T0);
    _mm_prefetch(c + oy + oz, _MM_HINT_T0);
  }
}

// One step of every marching lane: the bound at the truncated position decides between a jump and a sample.
template <int kVox>
__attribute__((target("avx2"))) inline void advancePacket(const PacketParams& m, RayPacket& k) {
  const volume::Volume& v = *m.v;
  const Cell8 q = locate(m, k.P);
  const __m256 skip = _mm256_and_ps(k.active, _mm256_cmp_ps(boundAt(m, q, k.active), k.best, _CMP_LE_OQ));
  const __m256 take = _mm256_andnot_ps(skip, k.active);
  if (_mm256_movemask_ps(take)) {
    const __m256 val = sampleAt<kVox>(m, q, take);
    k.best = _mm256_blendv_ps(k.best, _mm256_max_ps(k.best, val), take);
  }
  const __m256 dt = _mm256_blendv_ps(_mm256_set1_ps(m.step), _mm256_set1_ps(m.jumpT), skip);
  k.T = _mm256_blendv_ps(k.T, _mm256_add_ps(k.T, dt), k.active);
  k.P.x = _mm256_blendv_ps(k.P.x, _mm256_add_ps(k.P.x, _mm256_blendv_ps(k.DP.x, k.JP.x, skip)), k.active);
  k.P.y = _mm256_blendv_ps(k.P.y, _mm256_add_ps(k.P.y, _mm256_blendv_ps(k.DP.y, k.JP.y, skip)), k.active);
  k.P.z = _mm256_blendv_ps(k.P.z, _mm256_add_ps(k.P.z, _mm256_blendv_ps(k.DP.z, k.JP.z, skip)), k.active);
  // Lanes end past t1, or once the maximum reaches the volume's (castRay breaks there).
  k.active = _mm256_and_ps(k.active, _mm256_cmp_ps(k.T, k.T1, _CMP_LE_OQ));
  k.active = _mm256_andnot_ps(_mm256_cmp_ps(k.best, _mm256_set1_ps(v.maxValue), _CMP_GE_OQ), k.active);
}

__attribute__((target("avx2"))) void finishPacket(const PacketParams& m, const RenderSettings& s, const RayPacket& k,
                                                  glm::vec4* out) {
  alignas(32) float b[8];
  _mm256_store_ps(b, k.best);
  const GreyMapping grey = greyMapping(m.v->minValue, m.v->maxValue);
  for (int i = 0; i < 8; ++i) {
    const float g = std::fmin(std::fmax((b[i] - grey.lo) * grey.scale, 0.0f), 1.0f);
    out[i] = k.visible[i] ? glm::vec4(g, g, g, 1.0f) : glm::vec4(s.background, 0.0f);
  }
}

// kPackets packets marched in one loop: each step is a chain of dependent gathers, and the other packets'
// chains fill the wait.
constexpr int kPackets = kPacketRays / 8;

template <int kVox>
__attribute__((target("avx2"))) void castMipPacketsAvx2(const PacketParams& m, const RenderSettings& s, const Ray* rays,
                                                        const float* jitter, glm::vec4* out) {
  RayPacket k[kPackets];
  for (int j = 0; j < kPackets; ++j) startPacket(m, s, rays + 8 * j, jitter + 8 * j, k[j]);
  for (;;) {
    __m256 any = _mm256_setzero_ps();
    for (int j = 0; j < kPackets; ++j) any = _mm256_or_ps(any, k[j].active);
    if (!_mm256_movemask_ps(any)) break;
    for (int j = 0; j < kPackets; ++j) advancePacket<kVox>(m, k[j]);
  }
  for (int j = 0; j < kPackets; ++j) finishPacket(m, s, k[j], out + 8 * j);
}

// Compositing with the bound jump, as castRay: per lane C, A; the TF table read like FastTf.
struct CompositePacket {
  RayPacket ray;  // t, t1, position, step and jump vectors, the marching lanes (best unused)
  __m256 C[3], A;
  __m256 opaque;    // lanes whose last sample lay above the TF's transparent run: castRay's !checkBound
  __m256i recheck;  // castRay's recheckIn: due samples until the lane reads the bound again
  Vec8 D;           // the rays' directions (the view for Phong)
};

// Eight rows of four floats as four vectors (lane k = row k): a 4 x 4 transpose in each half.
__attribute__((target("avx2"))) inline void transposeRows(const float* const* row, __m256* out) {
  __m256 r[4];
  for (int k = 0; k < 4; ++k)
    r[k] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(row[k])), _mm_loadu_ps(row[k + 4]), 1);
  const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
  const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
  out[0] = _mm256_shuffle_ps(t0, t2, 0x44);
  out[1] = _mm256_shuffle_ps(t0, t2, 0xEE);
  out[2] = _mm256_shuffle_ps(t1, t3, 0x44);
  out[3] = _mm256_shuffle_ps(t1, t3, 0xEE);
}

// The RGBA of TF entries idx[k] + next for eight lanes, as r, g, b, a vectors: one 16-byte load per lane
// and the transpose (cheaper than four gathers).
__attribute__((target("avx2"))) inline void loadEntries(const float* e, const int* idx, int next, __m256* out) {
  const float* row[8];
  for (int k = 0; k < 8; ++k) row[k] = e + 4 * (idx[k] + next);
  transposeRows(row, out);
}

// The lanes whose unclamped position p lies inside the box [0, hi] (castRay's sampleGradient is zero outside).
__attribute__((target("avx2"))) inline __m256 insideBox(const Vec8& p, glm::vec3 hi) {
  const __m256 zero = _mm256_setzero_ps();
  return _mm256_and_ps(
      _mm256_and_ps(
          _mm256_and_ps(_mm256_cmp_ps(p.x, zero, _CMP_GE_OQ), _mm256_cmp_ps(p.x, _mm256_set1_ps(hi.x), _CMP_LE_OQ)),
          _mm256_and_ps(_mm256_cmp_ps(p.y, zero, _CMP_GE_OQ), _mm256_cmp_ps(p.y, _mm256_set1_ps(hi.y), _CMP_LE_OQ))),
      _mm256_and_ps(_mm256_cmp_ps(p.z, zero, _CMP_GE_OQ), _mm256_cmp_ps(p.z, _mm256_set1_ps(hi.z), _CMP_LE_OQ)));
}

// Two voxels' compact gradients (x, y, z, 0 each) as eight floats.
__attribute__((target("avx2"))) inline __m256 gradientPair16(const int16_t* at) {
  return _mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(at))));
}

// The gradient at the lanes in `lanes` (castRay's sampleGradient: trilinear over the cell's corners, zero where
// the unclamped position p lies outside the box [0, hi]), as x, y, z vectors; other lanes get 0. Per lane, each
// +x pair of corners comes from one masked load of six floats ([g(x0), g(x0 + 1)], only g(x0) at the +x border,
// where the weight of the other is 0), so nothing past the array is read. grad16: the compact gradients
// (volume::CompactGradients) or null; inverseScale: 1 / their scale (x, y, z, 0).
__attribute__((target("avx2"))) inline void gradient8(const glm::vec3* grad, const int16_t* grad16, __m128 inverseScale,
                                                      const Cell8& q, const Weights8& w, const Vec8& p, glm::vec3 hi,
                                                      int lanes, __m256* out) {
  alignas(32) int base[8], sx[8], sy[8], sz[8];
  alignas(32) float fx[8], fy[8], fz[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(base), q.base);
  _mm256_store_si256(reinterpret_cast<__m256i*>(sx), w.sx);
  _mm256_store_si256(reinterpret_cast<__m256i*>(sy), w.sy);
  _mm256_store_si256(reinterpret_cast<__m256i*>(sz), w.sz);
  _mm256_store_ps(fx, w.fx);
  _mm256_store_ps(fy, w.fy);
  _mm256_store_ps(fz, w.fz);
  alignas(16) float rows[8][4];
  const __m256i pair = _mm256_setr_epi32(-1, -1, -1, -1, -1, -1, 0, 0),
                single = _mm256_setr_epi32(-1, -1, -1, 0, 0, 0, 0, 0);
  const __m256i upper = _mm256_setr_epi32(3, 4, 5, 5, 5, 5, 5, 5);
  if (grad16) {
    // The compact gradients (each component times its scale): the same lerps on exact integers, scaled back at the
    // end (halved, exactly, for unit spacing).
    for (int bits = lanes; bits; bits &= bits - 1) {
      const int k = __builtin_ctz(static_cast<unsigned>(bits));
      const int16_t* c = grad16 + 4 * static_cast<size_t>(base[k]);
      const size_t oy = 4 * static_cast<size_t>(sy[k]), oz = 4 * static_cast<size_t>(sz[k]);
      const __m256 ky = _mm256_broadcast_ss(&fy[k]), kz = _mm256_broadcast_ss(&fz[k]);
      const __m256 yz = lerp8(lerp8(gradientPair16(c), gradientPair16(c + oy), ky),
                              lerp8(gradientPair16(c + oz), gradientPair16(c + oy + oz), ky), kz);
      const __m128 a = _mm256_castps256_ps128(yz), b = _mm256_extractf128_ps(yz, 1);
      _mm_store_ps(rows[k],
                   _mm_mul_ps(inverseScale, _mm_add_ps(a, _mm_mul_ps(_mm_broadcast_ss(&fx[k]), _mm_sub_ps(b, a)))));
    }
  }
  const float* data = &grad[0].x;
  for (int bits = grad16 ? 0 : lanes; bits; bits &= bits - 1) {
    const int k = __builtin_ctz(static_cast<unsigned>(bits));
    const float* c = data + 3 * static_cast<size_t>(base[k]);
    const __m256i m = sx[k] ? pair : single;
    const size_t oy = 3 * static_cast<size_t>(sy[k]), oz = 3 * static_cast<size_t>(sz[k]);
    const __m256 ky = _mm256_broadcast_ss(&fy[k]), kz = _mm256_broadcast_ss(&fz[k]);
    const __m256 lower = lerp8(_mm256_maskload_ps(c, m), _mm256_maskload_ps(c + oy, m), ky);
    const __m256 upperZ = lerp8(_mm256_maskload_ps(c + oz, m), _mm256_maskload_ps(c + oy + oz, m), ky);
    const __m256 yz = lerp8(lower, upperZ, kz);
    const __m128 a = _mm256_castps256_ps128(yz), b = _mm256_castps256_ps128(_mm256_permutevar8x32_ps(yz, upper));
    _mm_store_ps(rows[k], _mm_add_ps(a, _mm_mul_ps(_mm_broadcast_ss(&fx[k]), _mm_sub_ps(b, a))));
  }
  // Lanes not asked for read zeros (their colours are not used, but stay finite).
  alignas(16) static constexpr float kZeroRow[4] = {};
  const float* row[8];
  for (int k = 0; k < 8; ++k) row[k] = (lanes >> k) & 1 ? rows[k] : kZeroRow;
  __m256 g[4];
  transposeRows(row, g);
  const __m256 inside = insideBox(p, hi);
  for (int c = 0; c < 3; ++c) out[c] = _mm256_and_ps(g[c], inside);
}

// A voxel and its +x neighbour at each lane's index idx, from the 16-bit voxels or the float ones.
template <int kVox>
__attribute__((target("avx2"))) inline void pairAt(const PacketParams& m, __m256i idx, __m256 mask, __m256& lo,
                                                   __m256& hi) {
  if constexpr (kVox != kFloatLanes) {
    const __m256i g = gather16(m.value16, idx, mask);
    lo = lowHalf<kVox == kS16Lanes>(g), hi = highHalf<kVox == kS16Lanes>(g);
  } else {
    gatherPairs8(m.v->data.data(), idx, mask, lo, hi);
  }
}

// Lanes with 1 <= c <= n - 3.
__attribute__((target("avx2"))) inline __m256i innerAlong(__m256i c, int n) {
  return _mm256_and_si256(_mm256_cmpgt_epi32(c, _mm256_setzero_si256()),
                          _mm256_cmpgt_epi32(_mm256_set1_epi32(n - 2), c));
}
// Lanes whose cell has its 4 x 4 x 4 neighbourhood inside: 1 <= x0 <= dims - 3 on every axis.
__attribute__((target("avx2"))) inline __m256 innerCells(const Cell8& q, glm::ivec3 d) {
  return _mm256_castsi256_ps(
      _mm256_and_si256(_mm256_and_si256(innerAlong(q.x0, d.x), innerAlong(q.y0, d.y)), innerAlong(q.z0, d.z)));
}

// The lanes named by the bits of `lanes` as a mask.
__attribute__((target("avx2"))) inline __m256 laneMask(int lanes) {
  const __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  return _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(lanes), bit), bit));
}

// The difference along an axis of stride `stride` at the x pair (x0, x0 + 1) of row b, interpolated by f along it
// and by fx across: 1/2 [(1 - f) (v(+1) - v(-1)) + f (v(+2) - v(0))], not yet halved; near and far: the pairs at
// offsets 0 and +1 along the axis (gathered already), the pairs at -1 and +2 gathered here.
template <int kVox>
__attribute__((target("avx2"))) inline __m256 alongAxis8(const PacketParams& m, __m256i b, __m256i stride,
                                                         const __m256* near, const __m256* far, __m256 f, __m256 fx,
                                                         __m256 mask) {
  __m256 lo[2], hi[2];
  pairAt<kVox>(m, _mm256_sub_epi32(b, stride), mask, lo[0], lo[1]);
  pairAt<kVox>(m, _mm256_add_epi32(b, _mm256_add_epi32(stride, stride)), mask, hi[0], hi[1]);
  __m256 c[2];
  for (int i = 0; i < 2; ++i) c[i] = lerp8(_mm256_sub_ps(far[i], lo[i]), _mm256_sub_ps(hi[i], near[i]), f);
  return lerp8(c[0], c[1], fx);
}

// Central differences of the voxels interpolated over interior cells, lane by lane (index units, not yet halved):
// along x, 1/2 [(1 - fx) (v(x0 + 1) - v(x0 - 1)) + fx (v(x0 + 2) - v(x0))] on the cell's four x rows, then
// bilinear in y and z; the same along y and z from the rows at y0 - 1, y0 + 2 and z0 - 1, z0 + 2. This is the
// trilinear interpolation of computeGradients' central differences at the corners, regrouped (16 pair gathers).
template <int kVox>
__attribute__((target("avx2"))) inline void innerDifferences8(const PacketParams& m, const Cell8& q, const Weights8& w,
                                                              __m256 mask, __m256* g) {
  const glm::ivec3 d = m.v->dims;
  const __m256i one = _mm256_set1_epi32(1), sy = _mm256_set1_epi32(d.x), sz = _mm256_set1_epi32(d.x * d.y);
  __m256 core[2][2][2], gx[2][2];  // core[k][j][i]: v(x0 + i, y0 + j, z0 + k)
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j) {
      const __m256i b =
          _mm256_add_epi32(q.base, _mm256_add_epi32(j ? sy : _mm256_setzero_si256(), k ? sz : _mm256_setzero_si256()));
      __m256 a0, a3;
      pairAt<kVox>(m, _mm256_sub_epi32(b, one), mask, a0, core[k][j][0]);
      pairAt<kVox>(m, _mm256_add_epi32(b, one), mask, core[k][j][1], a3);
      gx[k][j] = lerp8(_mm256_sub_ps(core[k][j][1], a0), _mm256_sub_ps(a3, core[k][j][0]), w.fx);
    }
  g[0] = lerp8(lerp8(gx[0][0], gx[0][1], w.fy), lerp8(gx[1][0], gx[1][1], w.fy), w.fz);
  // y: the rows y0 - 1 and y0 + 2 of each z level; z: the slices z0 - 1 and z0 + 2 of each y row.
  const __m256 gy0 = alongAxis8<kVox>(m, q.base, sy, core[0][0], core[0][1], w.fy, w.fx, mask);
  const __m256 gy1 = alongAxis8<kVox>(m, _mm256_add_epi32(q.base, sz), sy, core[1][0], core[1][1], w.fy, w.fx, mask);
  g[1] = lerp8(gy0, gy1, w.fz);
  const __m256 gz0 = alongAxis8<kVox>(m, q.base, sz, core[0][0], core[1][0], w.fz, w.fx, mask);
  const __m256 gz1 = alongAxis8<kVox>(m, _mm256_add_epi32(q.base, sy), sz, core[0][1], core[1][1], w.fz, w.fx, mask);
  g[2] = lerp8(gz0, gz1, w.fy);
}

// castRay's gradient from the voxels (volume::VoxelGradients::sample) at the lanes in `lanes`, as x, y, z vectors
// (other lanes 0): interior cells by innerDifferences8, halved and turned to the world; cells at the border (whose
// differences are one-sided) and positions outside the box lane by lane by VoxelGradients itself.
template <int kVox>
__attribute__((target("avx2"))) inline void voxelGradient8(const PacketParams& m, const volume::VoxelGradients& vg,
                                                           const Cell8& q, const Weights8& w, const Vec8& p, int lanes,
                                                           __m256* out) {
  const __m256 fast = _mm256_and_ps(laneMask(lanes), innerCells(q, m.v->dims));
  const int fastLanes = _mm256_movemask_ps(fast), slowLanes = lanes & ~fastLanes;
  const __m256 half = _mm256_set1_ps(0.5f);
  for (int c = 0; c < 3; ++c) out[c] = _mm256_setzero_ps();
  if (fastLanes) {
    __m256 gi[3];
    innerDifferences8<kVox>(m, q, w, fast, gi);
    for (int c = 0; c < 3; ++c) gi[c] = _mm256_mul_ps(half, gi[c]);
    const glm::mat3& a = vg.toWorld();
    for (int r = 0; r < 3; ++r) {
      const __m256 turned = vg.world() ? _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(a[0][r]), gi[0]),
                                                                     _mm256_mul_ps(_mm256_set1_ps(a[1][r]), gi[1])),
                                                       _mm256_mul_ps(_mm256_set1_ps(a[2][r]), gi[2]))
                                       : gi[r];
      out[r] = _mm256_and_ps(turned, fast);
    }
  }
  if (!slowLanes) return;
  alignas(32) float px[8], py[8], pz[8], g[3][8];
  _mm256_store_ps(px, p.x), _mm256_store_ps(py, p.y), _mm256_store_ps(pz, p.z);
  for (int c = 0; c < 3; ++c) _mm256_store_ps(g[c], out[c]);
  for (int bits = slowLanes; bits; bits &= bits - 1) {
    const int k = __builtin_ctz(static_cast<unsigned>(bits));
    const glm::vec3 s = vg.sample({px[k], py[k], pz[k]});
    g[0][k] = s.x, g[1][k] = s.y, g[2][k] = s.z;
  }
  for (int c = 0; c < 3; ++c) out[c] = _mm256_load_ps(g[c]);
}

// Phong as castRay's Ctx::shade and shadePhong, lane by lane: n = -g / |g| turned to face the eye, white
// highlights (r . v)^alpha where alpha log2(r . v) > -12; a gradient below 1e-6 gives c (k_a + k_d). d: the
// rays' unit directions (the view is -d); the light is at the eye or the fixed direction l.
struct Phong8 {
  __m256 ka, kd, ks, alpha;
  __m256 rvMin;  // below it the highlight is cut: 2^(-12 / alpha), 0.1% lower (0 for alpha <= 0)
  bool atEye;
  glm::vec3 l;
};

__attribute__((target("avx2"))) inline __m256 dot8(const __m256* a, const __m256* b) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a[0], b[0]), _mm256_mul_ps(a[1], b[1])), _mm256_mul_ps(a[2], b[2]));
}

// The diffuse term n . l and the highlight's base r . v of a light at the eye (l = v, |v| = 1): with n facing
// the eye, n . v = |g . v| / |g| and r . v = (2 (n . v) n - v) . v = 2 (n . v)^2 - 1, with no normal built.
__attribute__((target("avx2"))) inline void atEyeTerms8(const __m256* g, const __m256* v, __m256 len, __m256& diff,
                                                        __m256& rv) {
  const __m256 gv = _mm256_andnot_ps(_mm256_set1_ps(-0.0f), dot8(g, v));
  diff = _mm256_div_ps(gv, len);
  rv = _mm256_sub_ps(_mm256_mul_ps(_mm256_set1_ps(2.0f), _mm256_mul_ps(diff, diff)), _mm256_set1_ps(1.0f));
}

// The same for the fixed light direction l: n = -g / |g| turned to face the eye, r = glm::reflect(-l, n).
__attribute__((target("avx2"))) inline void fixedLightTerms8(const __m256* g, const __m256* v, __m256 len,
                                                             glm::vec3 light, __m256& diff, __m256& rv) {
  const __m256 zero = _mm256_setzero_ps(), signBit = _mm256_set1_ps(-0.0f);
  __m256 n[3];
  const __m256 inv = _mm256_div_ps(_mm256_set1_ps(-1.0f), len);  // one division for the three components
  for (int k = 0; k < 3; ++k) n[k] = _mm256_mul_ps(g[k], inv);
  const __m256 back = _mm256_and_ps(_mm256_cmp_ps(dot8(n, v), zero, _CMP_LT_OQ), signBit);  // two-sided
  for (int k = 0; k < 3; ++k) n[k] = _mm256_xor_ps(n[k], back);
  const __m256 l[3] = {_mm256_set1_ps(light.x), _mm256_set1_ps(light.y), _mm256_set1_ps(light.z)};
  const __m256 nl = dot8(n, l);
  diff = _mm256_max_ps(nl, zero);
  // glm::reflect(-l, n) = -l - 2 (n . -l) n
  __m256 r[3];
  const __m256 twoNl = _mm256_mul_ps(_mm256_set1_ps(2.0f), _mm256_xor_ps(nl, signBit));
  for (int k = 0; k < 3; ++k) r[k] = _mm256_sub_ps(_mm256_xor_ps(l[k], signBit), _mm256_mul_ps(twoNl, n[k]));
  rv = dot8(r, v);
}

__attribute__((target("avx2"))) inline void phong8(const __m256* g, const Vec8& d, const Phong8& ph, __m256* c) {
  const __m256 zero = _mm256_setzero_ps(), signBit = _mm256_set1_ps(-0.0f);
  const __m256 len = _mm256_sqrt_ps(dot8(g, g));
  const __m256 flat = _mm256_cmp_ps(len, _mm256_set1_ps(1e-6f), _CMP_LT_OQ);
  const __m256 v[3] = {_mm256_xor_ps(d.x, signBit), _mm256_xor_ps(d.y, signBit), _mm256_xor_ps(d.z, signBit)};
  __m256 diff, rv;
  if (ph.atEye)
    atEyeTerms8(g, v, len, diff, rv);
  else
    fixedLightTerms8(g, v, len, ph.l, diff, rv);
  const __m256 lit0 = _mm256_and_ps(_mm256_cmp_ps(diff, zero, _CMP_GT_OQ), _mm256_cmp_ps(rv, zero, _CMP_GT_OQ));
  __m256 spec = zero;
  // Most samples are far from the highlight: rv <= rvMin means alpha log2 rv <= -12 (with a margin), no power.
  if (_mm256_movemask_ps(_mm256_and_ps(lit0, _mm256_cmp_ps(rv, ph.rvMin, _CMP_GT_OQ)))) {
    const __m256 e = _mm256_mul_ps(ph.alpha, log2Approx8(rv));
    const __m256 lit = _mm256_and_ps(lit0, _mm256_cmp_ps(e, _mm256_set1_ps(-12.0f), _CMP_GT_OQ));
    spec = _mm256_mul_ps(ph.ks, _mm256_and_ps(exp2Approx8(e), lit));
  }
  const __m256 kFlat = _mm256_add_ps(ph.ka, ph.kd), kdDiff = _mm256_mul_ps(ph.kd, diff);
  for (int k = 0; k < 3; ++k) {
    const __m256 shaded = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(ph.ka, c[k]), _mm256_mul_ps(kdDiff, c[k])), spec);
    c[k] = _mm256_blendv_ps(shaded, _mm256_mul_ps(c[k], kFlat), flat);
  }
}

// The constants of a compositing render besides PacketParams.
struct CompositeParams {
  const tf::TfTable* tf;
  float transparent, termination;
  const glm::vec3* gradients;  // for Phong
  const int16_t* gradients16;  // the compact gradients, or null
  glm::vec4 inverseScale;      // 1 / their scale, (x, y, z, 0)
  bool valuesInGradients;      // they hold the voxels' values too (CompactGradients::holdsValues)
  bool valuesSigned;           // ... as int16
  float exponent;              // the opacity correction's (render::opacityExponent)
  bool corrected;              // exponent != 1: the opacity is corrected for the step
  bool boundAlways;            // step > 4: the bound is read at every sample (castRay's checkBound || step > reach)
  bool prefetch;               // the shaded lanes' next rows are asked for (kPrefetchSteps: cores without AVX-512)
  Phong8 phong;
  std::optional<volume::VoxelGradients> voxels;  // no stored gradients: differentiate the voxels (central)
};

// Two voxels' compact gradients and values (x, y, z, value each) as eight floats; `keep` zero-extends the values
// where they are uint16 bit patterns (all ones: int16, sign-extended as the gradients).
__attribute__((target("avx2"))) inline __m256 voxelPair16(const int16_t* at, __m256i keep) {
  return _mm256_cvtepi32_ps(
      _mm256_and_si256(_mm256_cvtepi16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(at))), keep));
}

// The sample and the gradient at the sampled lanes `lanes` from the compact gradients that hold the values
// (CompositeParams::valuesInGradients): each lane's four rows of [x, y, z, value] pairs are four 16-byte loads, which
// bring the value and the gradient in the same cache lines, interpolated as castRay's sampleLinearInside (x, then
// y, then z). The value is exact (integers); the gradient is zero outside the box, as gradient8's.
__attribute__((target("avx2"))) inline __m256 valueAndGradient8(const CompositeParams& cp, const Cell8& q,
                                                                const Weights8& w, const Vec8& p, glm::vec3 hi,
                                                                int lanes, __m256* g) {
  alignas(32) int base[8], sy[8], sz[8];
  alignas(32) float fx[8], fy[8], fz[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(base), q.base);
  _mm256_store_si256(reinterpret_cast<__m256i*>(sy), w.sy);
  _mm256_store_si256(reinterpret_cast<__m256i*>(sz), w.sz);
  _mm256_store_ps(fx, w.fx);
  _mm256_store_ps(fy, w.fy);
  _mm256_store_ps(fz, w.fz);
  const __m256i keep =
      cp.valuesSigned ? _mm256_set1_epi32(-1) : _mm256_setr_epi32(-1, -1, -1, 0xFFFF, -1, -1, -1, 0xFFFF);
  const __m128 scale = _mm_setr_ps(cp.inverseScale.x, cp.inverseScale.y, cp.inverseScale.z, 1.0f);
  alignas(16) float rows[8][4];
  for (int bits = lanes; bits; bits &= bits - 1) {
    const int k = __builtin_ctz(static_cast<unsigned>(bits));
    const int16_t* c = cp.gradients16 + 4 * static_cast<size_t>(base[k]);
    const size_t oy = 4 * static_cast<size_t>(sy[k]), oz = 4 * static_cast<size_t>(sz[k]);
    const __m256 r0 = voxelPair16(c, keep), r1 = voxelPair16(c + oy, keep);
    const __m256 r2 = voxelPair16(c + oz, keep), r3 = voxelPair16(c + oy + oz, keep);
    // x: the two rows of a slice side by side, their x0 halves against their x0 + 1 halves.
    const __m256 kx = _mm256_broadcast_ss(&fx[k]);
    const __m256 lower = lerp8(_mm256_permute2f128_ps(r0, r1, 0x20), _mm256_permute2f128_ps(r0, r1, 0x31), kx);
    const __m256 upper = lerp8(_mm256_permute2f128_ps(r2, r3, 0x20), _mm256_permute2f128_ps(r2, r3, 0x31), kx);
    const __m128 ky = _mm_broadcast_ss(&fy[k]);
    auto lerp4 = [](__m128 a, __m128 b, __m128 f) { return _mm_add_ps(a, _mm_mul_ps(f, _mm_sub_ps(b, a))); };
    const __m128 s0 = lerp4(_mm256_castps256_ps128(lower), _mm256_extractf128_ps(lower, 1), ky);
    const __m128 s1 = lerp4(_mm256_castps256_ps128(upper), _mm256_extractf128_ps(upper, 1), ky);
    _mm_store_ps(rows[k], _mm_mul_ps(scale, lerp4(s0, s1, _mm_broadcast_ss(&fz[k]))));
  }
  alignas(16) static constexpr float kZeroRow[4] = {};
  const float* row[8];
  for (int k = 0; k < 8; ++k) row[k] = (lanes >> k) & 1 ? rows[k] : kZeroRow;
  __m256 t[4];
  transposeRows(row, t);
  const __m256 inside = insideBox(p, hi);
  for (int c = 0; c < 3; ++c) g[c] = _mm256_and_ps(t[c], inside);
  return t[3];
}

// Phong at the lanes in `lanes` with the stored gradients or the voxels' differences.
template <int kVox>
__attribute__((target("avx2"))) inline void shadeLanes(const PacketParams& m, const CompositeParams& cp, const Cell8& q,
                                                       const CompositePacket& k, int lanes, __m256* rgba) {
  if (!lanes) return;
  __m256 g[3];
  if (cp.voxels)
    voxelGradient8<kVox>(m, *cp.voxels, q, weights8(m.v->dims, q), k.ray.P, lanes, g);
  else
    gradient8(cp.gradients, cp.gradients16, _mm_loadu_ps(&cp.inverseScale.x), q, weights8(m.v->dims, q), k.ray.P, m.hi,
              lanes, g);
  phong8(g, k.D, cp.phong, rgba);
}

// The TF at eight values as castRay's FastTf: p = clamp((v - lo) scale, 0, last), i = min(int(p), last - 1),
// e[i] + (p - i) (e[i + 1] - e[i]).
__attribute__((target("avx2"))) inline void classify8(const tf::TfTable& tf, __m256 val, __m256* rgba) {
  const float n1 = static_cast<float>(tf.entries.size() - 1);
  const float scale = tf.hi > tf.lo ? n1 / (tf.hi - tf.lo) : 0.0f;
  const __m256 tp =
      _mm256_min_ps(_mm256_max_ps(_mm256_mul_ps(_mm256_sub_ps(val, _mm256_set1_ps(tf.lo)), _mm256_set1_ps(scale)),
                                  _mm256_setzero_ps()),
                    _mm256_set1_ps(n1));
  const __m256i i = _mm256_min_epi32(_mm256_cvttps_epi32(tp), _mm256_set1_epi32(static_cast<int>(n1) - 1));
  const __m256 f = _mm256_sub_ps(tp, _mm256_cvtepi32_ps(i));
  alignas(32) int idx[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(idx), i);
  __m256 lo[4], hi[4];
  loadEntries(&tf.entries[0].x, idx, 0, lo);
  loadEntries(&tf.entries[0].x, idx, 1, hi);
  for (int c = 0; c < 4; ++c) rgba[c] = _mm256_add_ps(lo[c], _mm256_mul_ps(f, _mm256_sub_ps(hi[c], lo[c])));
}

template <int kVox, bool kShaded>
__attribute__((target("avx2"))) inline void advanceComposite(const PacketParams& m, const CompositeParams& cp,
                                                             CompositePacket& k) {
  const tf::TfTable& tf = *cp.tf;
  const float transparent = cp.transparent;
  RayPacket& r = k.ray;
  const __m256 zero = _mm256_setzero_ps();
  const Cell8 q = locate(m, r.P);
  // The bound is read only where the last sample was transparent-valued (castRay's checkBound), and not in the
  // kBoundRecheckSamples due samples after a read that found no jump (castRay's recheckIn).
  const __m256i one = _mm256_set1_epi32(1);
  const __m256 due = cp.boundAlways ? r.active : _mm256_andnot_ps(k.opaque, r.active);
  const __m256 check = _mm256_and_ps(due, _mm256_castsi256_ps(_mm256_cmpgt_epi32(one, k.recheck)));
  k.recheck = _mm256_sub_epi32(k.recheck, _mm256_and_si256(_mm256_castps_si256(due), one));
  __m256 skip = zero;
  if (_mm256_movemask_ps(check)) {
    skip = _mm256_and_ps(check, _mm256_cmp_ps(boundAt(m, q, check), _mm256_set1_ps(transparent), _CMP_LE_OQ));
    k.recheck = _mm256_blendv_epi8(k.recheck, _mm256_set1_epi32(volume::kBoundRecheckSamples),
                                   _mm256_castps_si256(_mm256_andnot_ps(skip, check)));
  }
  const __m256 take = _mm256_andnot_ps(skip, r.active);
  k.opaque = _mm256_andnot_ps(skip, k.opaque);
  int read = 0;  // the lanes whose rows this sample read: prefetchRows asks for their next ones
  if (_mm256_movemask_ps(take)) {
    // Phong on gradients that hold the values: the sample and its gradient at once (one set of cache lines).
    const bool joint = kShaded && cp.valuesInGradients;
    __m256 g[3];
    const __m256 val = joint ? valueAndGradient8(cp, q, weights8(m.v->dims, q), r.P, m.hi, _mm256_movemask_ps(take), g)
                             : sampleAt<kVox>(m, q, take);
    k.opaque = _mm256_blendv_ps(k.opaque, _mm256_cmp_ps(val, _mm256_set1_ps(transparent), _CMP_GT_OQ), take);
    __m256 rgba[4];
    classify8(tf, val, rgba);
    // Transparent samples add nothing (castRay: continue); a = min(alpha, 1).
    const __m256 adds = _mm256_and_ps(take, _mm256_cmp_ps(rgba[3], zero, _CMP_GT_OQ));
    read = _mm256_movemask_ps(take);
    if constexpr (kShaded) {
      const int shaded = _mm256_movemask_ps(adds);
      if (!joint)
        shadeLanes<kVox>(m, cp, q, k, shaded, rgba);
      else if (shaded)
        phong8(g, k.D, cp.phong, rgba);
      if (!joint) read = shaded;  // the gradient rows are the ones that wait
    }
    __m256 a = _mm256_min_ps(rgba[3], _mm256_set1_ps(1.0f));
    if (cp.corrected) {
      // castRay's correctOpacity: 1 - (1 - a)^step, the power as exp2(step log2(1 - a)); 1 stays 1.
      const __m256 one = _mm256_set1_ps(1.0f);
      const __m256 c = _mm256_sub_ps(
          one, exp2Approx8(_mm256_mul_ps(_mm256_set1_ps(cp.exponent), log2Approx8(_mm256_sub_ps(one, a)))));
      a = _mm256_blendv_ps(c, one, _mm256_cmp_ps(a, one, _CMP_GE_OQ));
    }
    const __m256 w = _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(1.0f), k.A), a);  // (1 - A) a
    for (int c = 0; c < 3; ++c)
      k.C[c] = _mm256_blendv_ps(k.C[c], _mm256_add_ps(k.C[c], _mm256_mul_ps(w, rgba[c])), adds);
    k.A = _mm256_blendv_ps(k.A, _mm256_add_ps(k.A, w), adds);
  }
  // A jump is castRay's (jump - 1) steps and then the loop's own step: two additions, as there.
  const __m256 jm1 = _mm256_set1_ps(static_cast<float>(m.jump - 1) * m.step), stepV = _mm256_set1_ps(m.step);
  const __m256 T = _mm256_blendv_ps(r.T, _mm256_add_ps(r.T, jm1), skip);
  r.T = _mm256_blendv_ps(r.T, _mm256_add_ps(T, stepV), r.active);
  __m256* pos[3] = {&r.P.x, &r.P.y, &r.P.z};
  const __m256 dps[3] = {r.DP.x, r.DP.y, r.DP.z};
  for (int c = 0; c < 3; ++c) {
    const __m256 jp = _mm256_mul_ps(_mm256_set1_ps(static_cast<float>(m.jump - 1)), dps[c]);
    const __m256 pj = _mm256_blendv_ps(*pos[c], _mm256_add_ps(*pos[c], jp), skip);
    *pos[c] = _mm256_blendv_ps(*pos[c], _mm256_add_ps(pj, dps[c]), r.active);
  }
  r.active = _mm256_and_ps(r.active, _mm256_cmp_ps(r.T, r.T1, _CMP_LE_OQ));
  r.active = _mm256_andnot_ps(_mm256_cmp_ps(k.A, _mm256_set1_ps(cp.termination), _CMP_GT_OQ), r.active);
  // The 16-bit voxels of unshaded samples (2 bytes a voxel) gained nothing from it.
  if constexpr (kShaded)
    if (cp.gradients16 && cp.prefetch) prefetchRows(m, cp.gradients16, 8, r, read & _mm256_movemask_ps(r.active));
}

__attribute__((target("avx2"))) CompositeParams compositeParams(const Scene& sc, const RenderSettings& s) {
  const bool shaded = s.shading == Shading::Phong;
  const float step = marchStep(s);
  CompositeParams cp{&sc.tf,
                     sc.tf.transparentBelow(),
                     s.earlyTermination,
                     shaded && sc.gradients ? sc.gradients->data.data() : nullptr,
                     nullptr,
                     glm::vec4(0.5f, 0.5f, 0.5f, 0.0f),
                     false,
                     false,
                     opacityExponent(s, *sc.volume, step),
                     opacityExponent(s, *sc.volume, step) != 1.0f,
                     step > static_cast<float>(volume::kBoundSkipVoxels),
                     !util::hasAvx512(),
                     {},
                     std::nullopt};
  if (shaded && !sc.gradients) cp.voxels.emplace(*sc.volume, s.gradientScheme);  // central: compositePacketApplies
  const volume::CompactGradients* g16 = sc.compactGradients;
  if (shaded && g16 && !g16->empty() && g16->dims == sc.volume->dims) {
    cp.gradients16 = g16->twice.data();
    cp.inverseScale = glm::vec4(1.0f / g16->scale, 0.0f);
    cp.valuesInGradients = g16->holdsValues;
    cp.valuesSigned = g16->valuesSigned;
  }
  const float rvMin = s.material.w > 0.0f ? static_cast<float>(0.999 * std::exp2(-12.0 / s.material.w)) : 0.0f;
  cp.phong = {_mm256_set1_ps(s.material.x),     _mm256_set1_ps(s.material.y), _mm256_set1_ps(s.material.z),
              _mm256_set1_ps(s.material.w),     _mm256_set1_ps(rvMin),        s.lightAtEye,
              -glm::normalize(s.lightDirection)};
  return cp;
}

// The compiler may fuse the multiplies and adds (one rounding where castRay rounds twice), so the packets are held
// to castRay within a tolerance, not exactly: unshaded compositing takes 12% less time on the MRI head on a Zen 5
// core, the shaded packets 7% less on the stent CT (the loop is bound by its count of instructions).
template <int kVox, bool kShaded>
__attribute__((target("avx2,fma"))) void compositePackets(const PacketParams& m, const CompositeParams& cp,
                                                          const RenderSettings& s, const Ray* rays,
                                                          const glm::vec3* views, const float* jitter, glm::vec4* out) {
  CompositePacket k[kPackets];
  for (int j = 0; j < kPackets; ++j) {
    startPacket(m, s, rays + 8 * j, jitter + 8 * j, k[j].ray);
    k[j].C[0] = k[j].C[1] = k[j].C[2] = k[j].A = k[j].opaque = _mm256_setzero_ps();
    k[j].recheck = _mm256_setzero_si256();
    alignas(32) float d[3][8];
    for (int i = 0; i < 8; ++i)
      for (int c = 0; c < 3; ++c) d[c][i] = views[8 * j + i][c];
    k[j].D = {_mm256_load_ps(d[0]), _mm256_load_ps(d[1]), _mm256_load_ps(d[2])};
  }
  for (;;) {
    __m256 any = _mm256_setzero_ps();
    for (int j = 0; j < kPackets; ++j) any = _mm256_or_ps(any, k[j].ray.active);
    if (!_mm256_movemask_ps(any)) break;
    for (int j = 0; j < kPackets; ++j) advanceComposite<kVox, kShaded>(m, cp, k[j]);
  }
  for (int j = 0; j < kPackets; ++j) {
    alignas(32) float c[3][8], alpha[8];
    for (int ch = 0; ch < 3; ++ch) _mm256_store_ps(c[ch], k[j].C[ch]);
    _mm256_store_ps(alpha, k[j].A);
    for (int i = 0; i < 8; ++i) {
      glm::vec4& o = out[8 * j + i];
      if (!k[j].ray.visible[i]) {
        o = glm::vec4(s.background, 0.0f);
        continue;
      }
      const glm::vec3 C(c[0][i], c[1][i], c[2][i]);
      o = glm::vec4(C + (1.0f - alpha[i]) * s.background, alpha[i]);
    }
  }
}
__attribute__((target("avx2"))) void powApprox8Avx2(const float* x, float alpha, float* out) {
  _mm256_storeu_ps(out, exp2Approx8(_mm256_mul_ps(_mm256_set1_ps(alpha), log2Approx8(_mm256_loadu_ps(x)))));
}
}  // namespace

// What both packet kinds need: the bound jump with trilinear samples, an AVX2 processor, and 32-bit indices.
bool packetsUsable(const Scene& sc, const RenderSettings& s) {
  bool isSigned = false;
  // Native 8-bit voxels without their 16-bit copy have no lanes to gather: castRay reads them.
  return util::hasAvx2() && packetsTakeSettings(s) && sc.volume && !sc.volume->empty() && !sc.keep && sc.skipBound &&
         sc.skipBound->dims == sc.volume->dims && sc.volume->voxelCount() < (size_t{1} << 31) &&
         (!sc.volume->isNative() || sixteenBits(sc, isSigned));
}

bool compositePacketApplies(const Scene& sc, const RenderSettings& s) {
  // Stored gradients, or central differences of the voxels (the packets differentiate those alone).
  const bool stored =
      sc.gradients && sc.gradients->dims == sc.volume->dims && sc.gradients->data.size() == sc.volume->voxelCount();
  const bool fromVoxels =
      !sc.gradients && sc.gradientsFromVoxels && s.gradientScheme == volume::GradientScheme::Central;
  const bool phong = s.shading == Shading::Phong && (stored || fromVoxels);
  // The extensions' terms are left to castRay by the allow-list in packetsUsable (fields::kPacketSafe).
  return packetsUsable(sc, s) && util::hasFma() && s.mode == Mode::Composite && (s.shading == Shading::None || phong) &&
         sc.tf.entries.size() >= 2 && sc.tf.transparentBelow() > std::numeric_limits<float>::lowest();
}
bool mipPacketApplies(const Scene& sc, const RenderSettings& s) {
  return packetsUsable(sc, s) && s.mode == Mode::Mip;
}
void castCompositePackets(const Scene& sc, const RenderSettings& s, const Ray* rays, const glm::vec3* views,
                          const float* jitter, glm::vec4* out) {
  const PacketParams m = packetParams(sc, s);
  const bool shaded = s.shading == Shading::Phong;
  const CompositeParams cp = compositeParams(sc, s);
  auto cast = [&](auto lanes) {
    constexpr int kVox = decltype(lanes)::value;
    if (shaded)
      compositePackets<kVox, true>(m, cp, s, rays, views, jitter, out);
    else
      compositePackets<kVox, false>(m, cp, s, rays, views, jitter, out);
  };
  if (!m.value16)
    cast(std::integral_constant<int, kFloatLanes>{});
  else if (m.signed16)
    cast(std::integral_constant<int, kS16Lanes>{});
  else
    cast(std::integral_constant<int, kU16Lanes>{});
}

void powApprox8(const float* x, float alpha, float* out) {
  powApprox8Avx2(x, alpha, out);
}
void castMipPackets(const Scene& sc, const RenderSettings& s, const Ray* rays, const float* jitter, glm::vec4* out) {
  const PacketParams m = packetParams(sc, s);
  if (!m.value16)
    castMipPacketsAvx2<kFloatLanes>(m, s, rays, jitter, out);
  else if (m.signed16)
    castMipPacketsAvx2<kS16Lanes>(m, s, rays, jitter, out);
  else
    castMipPacketsAvx2<kU16Lanes>(m, s, rays, jitter, out);
}
#else
// No AVX2 code here: the packets never apply, and the scalar path renders everything.
bool compositePacketApplies(const Scene&, const RenderSettings&) {
  return false;
}
bool mipPacketApplies(const Scene&, const RenderSettings&) {
  return false;
}
void castCompositePackets(const Scene&, const RenderSettings&, const Ray*, const glm::vec3*, const float*, glm::vec4*) {
}
void castMipPackets(const Scene&, const RenderSettings&, const Ray*, const float*, glm::vec4*) {}
void powApprox8(const float* x, float alpha, float* out) {
  for (int i = 0; i < 8; ++i) out[i] = std::pow(x[i], alpha);
}
#endif

bool packetsTakeSettings(const RenderSettings& s) {
  return packetsAllowSettings(s) && s.interpolation == volume::Interpolation::Linear && s.emptySpaceSkipping;
}

}  // namespace vislab::render::detail
