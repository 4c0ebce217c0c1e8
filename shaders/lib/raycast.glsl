// The GPU ray caster's pieces, named like the CPU core's (core/src/render/raycaster.cpp): sampleVolume,
// classify, shade, and one compositing loop per mode. Voxel coordinates: the box [0, dims - 1]; voxel i
// sits at texture coordinate (i + 0.5) / dims.
uniform sampler3D volumeTex;    // voxels: R32F in data units, or R16 / R16_SNORM normalised (native voxels)
uniform float voxelScale;       // a volumeTex fetch times this is in data units (1 for R32F)
uniform sampler3D gradientTex;  // RGBA32F per voxel: the gradient, and f'' along it in .a (the 2D TF's third axis)
uniform sampler1D tfTex;        // RGBA of the 1D TF over [valueMin, valueMax]
uniform vec3 dims;              // voxels along x, y, z
uniform float valueMin;
uniform float valueMax;
uniform float maxGradient;      // for the 2D TF's axis
uniform float maxSecond;        // largest |f''| (0: no third axis)
// INTERPOLATION: 0 nearest, 1 trilinear, 2 tricubic (Catmull-Rom); a #define (one variant each, see
// raycast.frag), as the cubic path's 64 fetches would otherwise be paid by every sample under llvmpipe.
#include "lib/enums.glsl"
#ifndef INTERPOLATION
#define INTERPOLATION INTERPOLATION_LINEAR
#endif

vec3 toTex(vec3 p) { return (p + 0.5) / dims; }
// Every fetch in the sample loops is textureLod(..., 0): the textures have one level, and an implicit-LOD
// texture() makes a software rasteriser compute derivatives for every sample.

float catmullRomWeight(float x) {
  x = abs(x);
  if (x < 1.0) return 1.5 * x * x * x - 2.5 * x * x + 1.0;
  if (x < 2.0) return -0.5 * x * x * x + 2.5 * x * x - 4.0 * x + 2.0;
  return 0.0;
}

float sampleCubic(vec3 p) {
  vec3 b = floor(p);
  float sum = 0.0;
  for (int k = -1; k <= 2; ++k)
    for (int j = -1; j <= 2; ++j)
      for (int i = -1; i <= 2; ++i) {
        vec3 q = clamp(b + vec3(i, j, k), vec3(0.0), dims - 1.0);
        float w = catmullRomWeight(p.x - (b.x + float(i))) * catmullRomWeight(p.y - (b.y + float(j))) *
                  catmullRomWeight(p.z - (b.z + float(k)));
        sum += w * voxelScale * texelFetch(volumeTex, ivec3(q), 0).r;
      }
  return sum;
}

// Rays are clipped to the box before sampling, so p is inside but for rounding: clamp it (as the CPU's
// trilinear hot path does) instead of a branch per sample.
float sampleVolume(vec3 p) {
  p = clamp(p, vec3(0.0), dims - 1.0);
#if INTERPOLATION == INTERPOLATION_NEAREST
  return voxelScale * texelFetch(volumeTex, ivec3(floor(p + 0.5)), 0).r;
#elif INTERPOLATION == INTERPOLATION_CUBIC
  return sampleCubic(p);
#else
  return voxelScale * textureLod(volumeTex, toTex(p), 0.0).r;  // hardware trilinear (the sampler filters linearly)
#endif
}

// The sample at p whose texture coordinate tc the loop advances incrementally: for trilinear it is the
// texture fetch alone (the sampler clamps to the edge, as clamping p would), else sampleVolume(p).
float sampleAt(vec3 p, vec3 tc) {
#if INTERPOLATION == INTERPOLATION_LINEAR
  return voxelScale * textureLod(volumeTex, tc, 0.0).r;
#else
  return sampleVolume(p);
#endif
}

vec3 sampleGradient(vec3 p) { return textureLod(gradientTex, toTex(clamp(p, vec3(0.0), dims - 1.0)), 0.0).rgb; }
float sampleSecond(vec3 p) { return textureLod(gradientTex, toTex(clamp(p, vec3(0.0), dims - 1.0)), 0.0).a; }

// The table has N entries at lo + k (hi - lo) / (N - 1): sample entry centres. The texture coordinate
// (clamp(t, 0, 1) (N - 1) + 0.5) / N with t = (v - lo) / (hi - lo) is one multiply-add, v tfScale.x +
// tfScale.y (set by the lab); the clamp is the sampler's: clamp-to-edge with linear filtering returns the
// end entries beyond the end centres, [0.5 / N, (N - 0.5) / N].
uniform vec2 tfScale;
vec4 classify1D(float v) { return textureLod(tfTex, v * tfScale.x + tfScale.y, 0.0); }
