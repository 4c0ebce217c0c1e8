#version 330 core
// GPU ray caster: the same modes, parameters and camera as the CPU core (vislab::render::castRay).
// The lab compiles one variant per configuration (app/views/gpu_raycaster.cpp sets the prolog): MODE,
// SHADING and the optional terms are #defines, because a software rasteriser such as llvmpipe runs both
// sides of every branch, and a uniform branch inside the sample loop would cost every sample of every mode.
#include "lib/enums.glsl"
#ifndef MODE
#define MODE MODE_COMPOSITE  // render::Mode, as lib/enums.glsl names it
#endif
#ifndef SHADING
#define SHADING SHADING_NONE  // render::Shading
#endif
// BOUND_SKIP: MIP and compositing jump ahead where a bound channel of the volume texture allows it (see the
// MIP loop; compositing jumps where the bound is inside the TF's leading transparent run).
// SKIP_BRICKS: empty-space skipping over the 8^3 bricks (as the CPU core: composite skips bricks the TF makes
// transparent, MIP bricks whose maximum cannot raise the running maximum).
// ILLUSTRATE (boundary / silhouette enhancement), DEPTH_CUE, AMBIENT (occlusion) and CORRECT_OPACITY (a step
// other than 1 voxel) switch those terms on.
#include "lib/raycast.glsl"
#include "lib/shading.glsl"

out vec4 fragColor;

// The labels on the volume's grid (volume::labelIndices: 0 none, k the k-th label shown), normalised texels k /
// labelScale, read nearest. LABEL_MASK: the voxels that count (render::Scene::keep), a sample whose voxel is 0 adding
// nothing in any mode, as on the CPU. LABEL_OVERLAY: the labels over the slicer's plane (render::sliceLabelColor).
#if defined(LABEL_MASK) || defined(LABEL_OVERLAY)
uniform sampler3D keepTex;
uniform float labelScale;  // 255 (uint8 indices) or 65535 (uint16)
int labelIndex(ivec3 i) { return int(floor(texelFetch(keepTex, i, 0).r * labelScale + 0.5)); }
ivec3 nearestVoxel(vec3 p) { return clamp(ivec3(floor(p + 0.5)), ivec3(0), ivec3(dims) - 1); }
#endif
#ifdef LABEL_MASK
bool kept(vec3 p) { return texelFetch(keepTex, nearestVoxel(p), 0).r > 0.0; }
#else
bool kept(vec3 p) { return true; }
#endif
#ifdef LABEL_OVERLAY
uniform sampler2D labelColors;  // index k at texel ((k - 1) % 256, (k - 1) / 256): colour and opacity
uniform int labelCount;
uniform int labelOverlay;  // render::LabelOverlay: 1 fill, 2 outline, 3 both
uniform float labelFill;
// render::planeSteps: one voxel along the plane, across the axis its normal n is least along.
void planeSteps(vec3 n, out vec3 u, out vec3 w) {
  n = normalize(n);
  vec3 a = abs(n);
  int least = a.x <= a.y && a.x <= a.z ? 0 : a.y <= a.z ? 1 : 2;
  vec3 axis = vec3(0.0);
  axis[least] = 1.0;
  u = normalize(cross(n, axis));
  w = cross(n, u);
}
vec4 sliceLabelColor(vec3 p, vec3 u, vec3 w) {
  ivec3 i = nearestVoxel(p);
  int k = labelIndex(i);
  if (k < 1 || k > labelCount) return vec4(0.0);
  bool border = false;
  vec3 steps[4] = vec3[4](u, -u, w, -w);
  for (int j = 0; j < 4; ++j) {
    ivec3 n = ivec3(floor(p + steps[j] + 0.5));
    bool inside = all(greaterThanEqual(n, ivec3(0))) && all(lessThan(n, ivec3(dims)));
    if (inside && labelIndex(n) != k) border = true;  // the grid's edge is no border
  }
  vec4 c = texelFetch(labelColors, ivec2((k - 1) % 256, (k - 1) / 256), 0);
  bool outline = border && labelOverlay >= 2, fill = labelOverlay == 1 || labelOverlay == 3;
  return vec4(c.rgb, clamp(outline ? c.a : fill ? labelFill * c.a : 0.0, 0.0, 1.0));
}
#endif

uniform float stepSize;       // voxels
uniform float boundSkipVoxels;  // BOUND_SKIP: voxels the bound covers (volume::kBoundSkipVoxels)
uniform float transparentBelow;  // BOUND_SKIP compositing: the TF is transparent up to this value
uniform float isoValue;
uniform vec3 isoColor;
uniform int bisection;
uniform int bisectionSteps;
uniform vec4 material;        // k_a, k_d, k_s, alpha
uniform int lightAtEye;
uniform vec3 lightDirection;  // towards the light when not at the eye
uniform int jitter;
uniform int jitterSeed;
uniform float earlyTermination;
uniform vec3 background;
uniform float midaGamma;
uniform vec4 gooch;           // Gooch et al. 1998: k_blue, k_yellow, alpha, beta
uniform float goochEdge;      // silhouette darkening: x min(1, |N . V| / edge); 0 = off
uniform float aoStrength;     // ambient occlusion: colour x (1 - strength occlusion); 0 = off
uniform sampler3D occlusionTex;  // R32F occlusion grid (render::OcclusionVolume)
uniform vec3 occlusionDims;   // grid points per axis
uniform float occlusionStride;   // voxels between grid points
// Volume illustration (Rheingans and Ebert 2001), as render::illustrationOpacityFactor / depthCue.
uniform float boundaryK;
uniform float boundaryExp;
uniform float silhouetteK;
uniform float silhouetteExp;
uniform float depthCueK;
uniform float depthCueExp;
uniform vec3 cropMin;         // crop box as fractions of the volume box
uniform vec3 cropMax;
uniform int clip;             // cut with a plane: dot(p - centre, n) > offset is removed
uniform vec3 clipNormal;
uniform float clipOffset;
#include "lib/view_camera.glsl"
// The volume's geometry (render::marchRay): world rays go into index space once per ray; t counts the smallest
// spacing of world distance, so steps and the opacity reference are in those units.
uniform mat4 worldToIndex;
uniform float marchScale;      // the smallest spacing
uniform float opacityUnitDistance;  // world units; 0: the smallest spacing (RenderSettings::opacityUnitDistance)
// The opacity correction's unit in march steps.
float opacityScale() { return opacityUnitDistance > 0.0 ? marchScale / opacityUnitDistance : 1.0; }
uniform mat3 marchToWorld;     // index-space vectors to world ones, over the smallest spacing
vec3 worldDir;                 // the pixel's ray in the world: the view of shading
// 2D TF widgets (Kniss et al. 2002): intensity, radius, shape (0 triangle, 1 rectangle), band lo, band hi.
uniform int widgetCount;
uniform vec4 widgetColor[8];
uniform vec4 widgetShape[8];  // x intensity, y radius, z shape, w unused
uniform vec4 widgetBand[8];   // gradient band lo, hi (rectangles); second-derivative band lo, hi (both shapes)

uniform sampler3D brickTex;  // per 8^3 brick (render::BrickGrid): r = 1 where the TF makes it transparent, g = maximum
uniform vec3 brickCount;     // bricks per axis

// The brick holding p: its texel, and where the ray (origin o, 1 / direction invD) leaves it.
float brickExit(vec3 o, vec3 invD, vec3 p, out vec4 info) {
  vec3 bi = min(floor(max(p, vec3(0.0)) / 8.0), brickCount - 1.0);
  info = texelFetch(brickTex, ivec3(bi), 0);
  vec3 ta = (bi * 8.0 - o) * invD, tb = (bi * 8.0 + 8.0 - o) * invD;
  vec3 far = max(ta, tb);
  return min(min(far.x, far.y), far.z);
}

float jitterOffset(ivec2 px, int seed) {
  uint h = uint(px.x) * 73856093u ^ uint(px.y) * 19349663u ^ uint(seed) * 83492791u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return float(h >> 8) / 16777216.0;
}

vec4 classify2D(float v, float g, float d2) {
  vec3 c = vec3(0.0);
  float a = 0.0;
  for (int i = 0; i < widgetCount; ++i) {
    float op = 0.0, wa = clamp(widgetColor[i].a, 0.0, 1.0);
    if (maxSecond > 0.0 && (widgetBand[i].z > -1.0 || widgetBand[i].w < 1.0)) {
      float n2 = clamp(d2 / maxSecond, -1.0, 1.0);
      if (n2 < widgetBand[i].z || n2 > widgetBand[i].w) continue;
    }
    float d = abs(v - widgetShape[i].x);
    if (widgetShape[i].z > 0.5) {
      float gn = maxGradient > 0.0 ? g / maxGradient : 0.0;
      op = (d <= widgetShape[i].y && gn >= widgetBand[i].x && gn <= widgetBand[i].y) ? wa : 0.0;
    } else {
      float half_ = maxGradient > 0.0 ? max(widgetShape[i].y, 0.0) * g / maxGradient : 0.0;
      op = half_ <= 0.0 ? (d == 0.0 ? wa : 0.0) : wa * max(0.0, 1.0 - d / half_);
    }
    c += op * widgetColor[i].rgb;
    a += op;
  }
  return a <= 0.0 ? vec4(0.0) : vec4(c / a, min(a, 1.0));
}

vec4 classify(float v, vec3 p) {
#if MODE == MODE_TF2D
  return classify2D(v, length(sampleGradient(p)), sampleSecond(p));
#else
  return classify1D(v);
#endif
}

vec3 shade(vec3 c, vec3 p, vec3 d) {
#if SHADING == SHADING_NONE
  return c;
#else
  vec3 g = sampleGradient(p);
  float len = length(g);
  if (len < 1e-6) return c * (material.x + material.y);
  vec3 view = -d, n = faceViewer(-g / len, view);
  vec3 l = lightAtEye == 1 ? view : normalize(-lightDirection);
#if SHADING == SHADING_GOOCH
  return goochColor(c, n, l, view, gooch, goochEdge);
#elif SHADING == SHADING_BLINN_PHONG
  return litColor(c, blinnPhongTerms(n, l, view, material));
#else
  return litColor(c, phongTerms(n, l, view, material));
#endif
#endif
}

// Ambient occlusion darkening at p (render::OcclusionVolume::sample: trilinear on the coarse grid).
vec3 ambient(vec3 c, vec3 p) {
#ifndef AMBIENT
  return c;
#endif
  if (aoStrength <= 0.0) return c;
  vec3 q = clamp(p / occlusionStride, vec3(0.0), occlusionDims - 1.0);
  return c * (1.0 - min(aoStrength, 1.0) * textureLod(occlusionTex, (q + 0.5) / occlusionDims, 0.0).r);
}

// Opacity corrected for the step: 1 - (1 - a)^s; CORRECT_OPACITY is defined for steps other than 1 (the
// reference) while the correction is on (RenderSettings::opacityCorrection), so the pow is left out where it
// changes nothing.
float correctOpacity(float a, float s) {
  a = clamp(a, 0.0, 1.0);
#ifdef CORRECT_OPACITY
  return 1.0 - pow(1.0 - a, s);
#else
  return a;
#endif
}

bool intersectBox(vec3 o, vec3 d, vec3 lo, vec3 hi, out float t0, out float t1) {
  t0 = 0.0;
  t1 = 1e30;
  for (int k = 0; k < 3; ++k) {
    if (abs(d[k]) < 1e-12) {
      if (o[k] < lo[k] || o[k] > hi[k]) return false;
      continue;
    }
    float inv = 1.0 / d[k];
    float a = (lo[k] - o[k]) * inv, b = (hi[k] - o[k]) * inv;
    t0 = max(t0, min(a, b));
    t1 = min(t1, max(a, b));
  }
  return t0 <= t1;
}

// TRACE: the ray inspector's variant. The target is (2 N + 1) x 1 texels for the one pixel tracePixel: texel k
// holds sample k's (t, value, opacity, gradient magnitude), texel N + k its accumulation (premultiplied colour and opacity), the
// last (stop: 0 left the box, 1 early termination, 2 hit, 3 the maximum; its t; the sample count; 1); texels
// past the last sample stay 0. Each fragment marches the whole ray and keeps the sample of its index
// (render::traceRay records the CPU's). Every mode records.
#ifdef TRACE
uniform vec2 tracePixel;
uniform int traceSamples;  // N
int traceIndex = 0, traceCount = 0;
bool traceAccumulation = false, traceStopRow = false, traceEnded = false;
vec4 traceOut = vec4(0.0);
float traceStop = 0.0, traceStopT = 0.0;
void traceSample(float t, float value, float alpha, vec4 acc, float gradient) {
  if (traceCount == traceIndex && !traceStopRow) traceOut = traceAccumulation ? acc : vec4(t, value, alpha, gradient);
  ++traceCount;
}
void traceEnd(float why, float t) {  // the first call says why the ray stopped
  if (traceEnded) return;
  traceEnded = true;
  traceStop = why;
  traceStopT = t;
}
// Every mode's caller has its March m: the gradient magnitude at the sample, recorded whether or not the mode shades.
#define TRACE_SAMPLE(t, v, a, acc) traceSample(t, v, a, acc, length(sampleGradient(m.o + (t) * m.d)))
#define TRACE_END(why, t) traceEnd(why, t)
#else
#define TRACE_SAMPLE(t, v, a, acc)
#define TRACE_END(why, t)
#endif

// One ray's march, as render::castRay's: the ray, its visible range [t0, t1], the first sample's t, the step s
// and the jitter j. One function per mode with the CPU's names; only the variant's mode is compiled.
struct March {
  vec3 o, d;
  float t0, t1, t, s, j;
};

#if MODE == MODE_SLICER
// The plane through the centre facing the viewer (castSlicer).
vec4 castSlicer(March m, vec4 bg) {
  vec3 hi = dims - 1.0, centre = 0.5 * hi;
  float tp = dot(marchToWorld * (centre - m.o), worldDir);  // the plane is perpendicular in the world
  if (tp < 0.0 || tp < m.t0 || tp > m.t1) {
    TRACE_END(0.0, m.t1);
    return bg;
  }
  if (!kept(m.o + tp * m.d)) {  // outside the labels shown
    TRACE_END(0.0, m.t1);
    return bg;
  }
  float range = valueMax - valueMin;
  float v = sampleVolume(m.o + tp * m.d), g = range > 0.0 ? (v - valueMin) / range : 0.0;
  TRACE_SAMPLE(tp, v, 1.0, vec4(g, g, g, 1.0));
  TRACE_END(2.0, tp);
#ifdef LABEL_OVERLAY
  vec3 u, w;  // the labels over the grey, outlined within the plane (its normal in voxels)
  planeSteps(transpose(marchToWorld) * worldDir, u, w);
  vec4 l = sliceLabelColor(m.o + tp * m.d, u, w);
  return vec4(mix(vec3(g), l.rgb, l.a), 1.0);
#else
  return vec4(g, g, g, 1.0);
#endif
}
#endif

// render::greyMapping: grey over [lo, valueMax], lo the minimum or 0 where the range spans 0 (MIP, average).
float greyLo() {
  float lo = valueMin < 0.0 && valueMax > 0.0 ? 0.0 : valueMin;
  return valueMax > lo ? lo : valueMax > 0.0 ? 0.0 : valueMax - 1.0;  // a constant volume shows white
}
vec4 grey(float value) {
  float lo = greyLo();
  float g = clamp((value - lo) / (valueMax - lo), 0.0, 1.0);
  return vec4(g, g, g, 1.0);
}

#if MODE == MODE_MIP && defined(BOUND_SKIP)
// volumeTex holds (value, bound), the bound being the largest voxel within boundSkipVoxels + 2 of each voxel
// (volume::skipBound). Where the filtered bound is no larger than the running maximum, no sample of the next
// boundSkipVoxels voxels can raise it: jump over them, on the sample lattice. The test rides on the fetch the
// sample needs anyway, so the loop stays as short as a plain MIP's (a software rasteriser runs every statement
// of it for all its lanes, which made the brick test of SKIP_BRICKS cost as much as a sample).
vec4 castMipBound(March m) {
  float best = greyLo(), t = m.t;  // grey() shows every maximum <= lo as black (the CPU's mipFloor)
  vec3 tc = toTex(m.o + t * m.d), dtc = m.s * m.d / dims;
  float jump = floor(boundSkipVoxels / m.s) + 1.0;
  for (; t <= m.t1;) {
    vec2 vb = textureLod(volumeTex, tc, 0.0).rg;
    float k = vb.g <= best ? jump : 1.0;
    if (kept(m.o + t * m.d)) best = max(best, vb.r);
    TRACE_SAMPLE(t, vb.r, 0.0, grey(best));
    t += k * m.s;
    tc += k * dtc;
  }
  TRACE_END(0.0, m.t1);
  return grey(best);
}
#elif MODE == MODE_MIP
vec4 castMip(March m) {
  float best = greyLo(), t = m.t;  // grey() shows every maximum <= lo as black (the CPU's mipFloor)
  vec3 tc = toTex(m.o + t * m.d), dtc = m.s * m.d / dims;
#ifdef SKIP_BRICKS
  vec3 invD = 1.0 / m.d;
  float exitT = -1.0;  // samples before this t lie in a brick found worth sampling
#endif
  for (; t <= m.t1; t += m.s, tc += dtc) {
#ifdef SKIP_BRICKS
    if (t > exitT) {  // entering a brick: skip it whole when its maximum cannot raise the running one
      vec4 info;
      exitT = brickExit(m.o, invD, m.o + t * m.d, info);
      if (info.g <= best) {
        float k = max(floor((exitT - t) / m.s), 0.0);  // stay on the sample lattice
        t += k * m.s;
        tc += k * dtc;
        continue;
      }
    }
#endif
    float v = sampleAt(m.o + t * m.d, tc);
    if (kept(m.o + t * m.d)) best = max(best, v);
    TRACE_SAMPLE(t, v, 0.0, grey(best));
#ifndef SKIP_BRICKS
    if (best >= valueMax) {  // with bricks, every later brick is skipped once the maximum is reached
      TRACE_END(3.0, t);
      break;
    }
#endif
  }
  TRACE_END(0.0, m.t1);
  return grey(best);
}
#endif

#if MODE == MODE_AVERAGE
vec4 castAverage(March m) {
  float sum = 0.0;
  int n = 0;
  vec3 tc = toTex(m.o + m.t * m.d), dtc = m.s * m.d / dims;
  for (float t = m.t; t <= m.t1; t += m.s, tc += dtc) {
    float v = sampleAt(m.o + t * m.d, tc);
    if (!kept(m.o + t * m.d)) continue;  // the mean of the samples that count
    sum += v;
    ++n;
    TRACE_SAMPLE(t, v, 0.0, grey(sum / float(n)));
  }
  TRACE_END(0.0, m.t1);
  return n > 0 ? grey(sum / float(n)) : vec4(0.0, 0.0, 0.0, 1.0);
}
#endif

#if MODE == MODE_ISO
// The iso crossing in [a, b] by bisection, until |f - iso| < 0.01 or bisectionSteps halvings (bisectIso).
float bisectIso(March m, float a, float b) {
  for (int i = 0; i < bisectionSteps; ++i) {
    float mid = 0.5 * (a + b), f = sampleVolume(m.o + mid * m.d);
    if (abs(f - isoValue) < 0.01) return mid;
    if (f >= isoValue) b = mid; else a = mid;
  }
  return b;
}

// First sample at or above the iso value, refined by bisection on [t - step, t].
vec4 castIso(March m, vec4 bg) {
  float prevT = m.t;
  for (float t = m.t; t <= m.t1; prevT = t, t += m.s) {
    float v = sampleVolume(m.o + t * m.d);
    TRACE_SAMPLE(t, v, v < isoValue ? 0.0 : 1.0, vec4(0.0, 0.0, 0.0, v < isoValue ? 0.0 : 1.0));
    if (v < isoValue || !kept(m.o + t * m.d)) continue;
    bool refine = bisection == 1 && t > m.t0 + m.j * m.s;
    float hitT = refine ? bisectIso(m, prevT, t) : t;
    vec3 hit = m.o + hitT * m.d;
    TRACE_END(2.0, hitT);
    return vec4(ambient(shade(isoColor, hit, worldDir), hit), 1.0);
  }
  TRACE_END(0.0, m.t1);
  return bg;
}
#endif

#if MODE == MODE_MIDA
// MIDA (Bruckner and Groller 2009), as the CPU core's castMida.
vec4 castMida(March m) {
  float g = clamp(midaGamma, -1.0, 1.0), range = valueMax - valueMin;
  vec3 C = vec3(0.0);
  float A = 0.0, maxN = 0.0, inv = range > 0.0 ? 1.0 / range : 0.0;
  for (float t = m.t; t <= m.t1; t += m.s) {
    vec3 p = m.o + t * m.d;
    float val = sampleVolume(p), n = clamp((val - valueMin) * inv, 0.0, 1.0);
    vec4 c = classify(val, p);
    if (!kept(p)) c.a = 0.0;
    float delta = n > maxN ? n - maxN : 0.0;
    maxN = max(maxN, n);
    if (c.a <= 0.0) {
      TRACE_SAMPLE(t, val, 0.0, vec4(C, A));
      continue;
    }
    c.a = correctOpacity(c.a, m.s * opacityScale());
    vec3 col = ambient(shade(c.rgb, p, worldDir), p);
    float beta = 1.0 - delta * (1.0 + min(g, 0.0));
    C = beta * C + (1.0 - beta * A) * c.a * col;
    A = beta * A + (1.0 - beta * A) * c.a;
    TRACE_SAMPLE(t, val, c.a, vec4(C, A));
    if (A > earlyTermination && g <= -1.0) {
      TRACE_END(1.0, t);
      break;
    }
  }
  TRACE_END(0.0, m.t1);
  if (g > 0.0) {
    vec4 mip = classify(valueMin + maxN * range, m.o);
    float aMax = clamp(mip.a, 0.0, 1.0);
    C = mix(C, mip.rgb * aMax, g);
    A = mix(A, aMax, g);
  }
  return vec4(C + (1.0 - A) * background, A);
}
#endif

#if MODE == MODE_COMPOSITE || MODE == MODE_TF2D
// One classified sample's premultiplied contribution (compositeSample): the illustration factor, the step's
// opacity correction, lighting, occlusion and the depth cue.
vec4 compositeSample(vec4 c, vec3 p, vec3 d, float depth, float s) {
#ifdef ILLUSTRATE
  if (boundaryK > 0.0 || silhouetteK > 0.0) {
    vec3 gv = sampleGradient(p);
    float gl = length(gv), f = 1.0;
    if (boundaryK > 0.0 && maxGradient > 0.0) f *= 1.0 + boundaryK * pow(clamp(gl / maxGradient, 0.0, 1.0), boundaryExp);
    float ndv = gl > 1e-6 ? dot(gv / gl, d) : 1.0;
    if (silhouetteK > 0.0) f *= 1.0 + silhouetteK * pow(clamp(1.0 - abs(ndv), 0.0, 1.0), silhouetteExp);
    c.a = min(1.0, c.a * f);
  }
#endif
  float a = correctOpacity(c.a, s * opacityScale());
  vec3 col = ambient(shade(c.rgb, p, d), p);
#ifdef DEPTH_CUE
  if (depthCueK > 0.0) col = mix(col, background, clamp(depthCueK * pow(clamp(depth, 0.0, 1.0), depthCueExp), 0.0, 1.0));
#endif
  return vec4(col, a);
}

// Front to back: C += (1 - A) a C_i, A += (1 - A) a, stop at A > earlyTermination.
vec4 castComposite(March m) {
  vec3 C = vec3(0.0);
  float A = 0.0, t = m.t, s = m.s;
  float depthScale = 1.0 / max(1e-6, length(marchToWorld * (dims - 1.0)));
  vec3 tc = toTex(m.o + t * m.d), dtc = s * m.d / dims;
#if defined(BOUND_SKIP) && MODE == MODE_COMPOSITE
  float jump = floor(boundSkipVoxels / s) + 1.0;
#endif
#if defined(SKIP_BRICKS) && MODE == MODE_COMPOSITE
  // The brick under each sample, by a nearest fetch at a coordinate advanced with the sample's: where it and its
  // neighbours are transparent (r = 1), so is everything within 8 voxels, and the ray jumps 8 voxels. One cheap
  // fetch per step: a software rasteriser runs every statement of the loop for all its lanes, so finding where
  // the ray leaves a brick would cost each sample as much as the sample itself.
  vec3 bc = (m.o + t * m.d) / (8.0 * brickCount), dbc = s * m.d / (8.0 * brickCount);
  float jump = floor(8.0 / s) + 1.0;
#endif
  for (; t <= m.t1; t += s, tc += dtc) {
#if defined(SKIP_BRICKS) && MODE == MODE_COMPOSITE
    float k = textureLod(brickTex, bc, 0.0).r > 0.5 ? jump : 1.0;
    bc += k * dbc;
    if (k > 1.0) {  // the loop adds the last step
      t += (k - 1.0) * s;
      tc += (k - 1.0) * dtc;
      continue;
    }
#endif
    vec3 p = m.o + t * m.d;
#if defined(BOUND_SKIP) && MODE == MODE_COMPOSITE
    // (value, bound) in one fetch: where the bound is in the transparent run, so is every sample of the next
    // boundSkipVoxels voxels (the loop adds the last step).
    vec2 vb = textureLod(volumeTex, tc, 0.0).rg;
    if (vb.g <= transparentBelow) {
      t += (jump - 1.0) * s;
      tc += (jump - 1.0) * dtc;
      continue;
    }
    float v = vb.r;
#else
    float v = sampleAt(p, tc);
#endif
    vec4 c = classify(v, p);
    if (!kept(p)) c.a = 0.0;
#if SHADING != SHADING_NONE || defined(ILLUSTRATE) || defined(AMBIENT) || defined(DEPTH_CUE)
    if (c.a <= 0.0) {  // spares the lighting; unlit, a transparent sample adds nothing anyway
      TRACE_SAMPLE(t, v, 0.0, vec4(C, A));
      continue;
    }
#endif
    vec4 ca = compositeSample(c, p, worldDir, (t - m.t0) * depthScale, s);
    C += (1.0 - A) * ca.a * ca.rgb;
    A += (1.0 - A) * ca.a;
    TRACE_SAMPLE(t, v, ca.a, vec4(C, A));
    if (A > earlyTermination) {
      TRACE_END(1.0, t);
      break;
    }
  }
  TRACE_END(0.0, m.t1);
  return vec4(C + (1.0 - A) * background, A);
}
#endif

// The pixel's ray (VolumeCamera::ray): gl_FragCoord has y up; the CPU image has row 0 at the top.
void pixelRay(out vec2 px, out vec3 o, out vec3 d) {
#ifdef TRACE
  px = tracePixel;
#else
  px = vec2(gl_FragCoord.x - 0.5, imageSize.y - gl_FragCoord.y - 0.5);
#endif
  float u = (px.x + 0.5) - 0.5 * imageSize.x, v = 0.5 * imageSize.y - (px.y + 0.5);
  if (camOrtho == 1) {
    o = camTarget - camForward * camDistance + camRight * (u * camPixel) + camUp * (v * camPixel);
    d = camForward;
  } else {
    o = camTarget - camForward * camDistance;
    d = normalize(camForward * camFocal + camRight * u + camUp * v);
  }
}

// The visible range: the camera's clipping range [tMin, tMax], the crop box, then the kept side of the clipping
// plane (render::visibleRange).
bool visibleRange(vec3 o, vec3 d, float tMin, float tMax, out float t0, out float t1) {
  vec3 hi = dims - 1.0;
  vec3 clo = clamp(cropMin, 0.0, 1.0) * hi, chi = clamp(cropMax, 0.0, 1.0) * hi;
  bool visible = intersectBox(o, d, min(clo, chi), max(clo, chi), t0, t1);
  t0 = max(t0, tMin);
  t1 = min(t1, tMax);
  visible = visible && t0 <= t1;
  if (visible && clip == 1 && length(clipNormal) > 1e-6) {
    vec3 n = normalize(clipNormal);
    float f0 = dot(o - 0.5 * hi, n) - clipOffset, dn = dot(d, n);
    if (abs(dn) < 1e-12) visible = f0 <= 0.0;
    else if (dn > 0.0) t1 = min(t1, -f0 / dn);
    else t0 = max(t0, -f0 / dn);
    visible = visible && t0 <= t1;
  }
  return visible;
}

// The march of one part [tMin, tMax] (world units) of the pixel's ray (origin o, direction d in the world): the
// march ray (render::marchRay), the visible range, then the mode's function. Returns bg where it sees nothing.
vec4 castPart(vec2 px, vec3 o, vec3 d, float tMin, float tMax, vec4 bg) {
  o = (worldToIndex * vec4(o, 1.0)).xyz;
  d = mat3(worldToIndex) * d * marchScale;
  tMin /= marchScale;
  tMax = tMax < 1e30 ? tMax / marchScale : 1e30;
  float t0, t1;
  if (!visibleRange(o, d, tMin, tMax, t0, t1)) return bg;  // TRACE: traceEnded stays false (missed)
  float s = stepSize > 1e-4 ? stepSize : 1.0;
  float j = jitter == 1 ? jitterOffset(ivec2(px), jitterSeed) : 0.0;
  March m = March(o, d, t0, t1, t0 + j * s, s, j);
#if MODE == MODE_SLICER
  return castSlicer(m, bg);
#elif MODE == MODE_MIP && defined(BOUND_SKIP)
  return castMipBound(m);
#elif MODE == MODE_MIP
  return castMip(m);
#elif MODE == MODE_AVERAGE
  return castAverage(m);
#elif MODE == MODE_ISO
  return castIso(m, bg);
#elif MODE == MODE_MIDA
  return castMida(m);
#else
  return castComposite(m);
#endif
}

#ifdef MESH_LAYERS
// The mesh layers the GPU peeled (app/views/mesh_layers.cpp), nearest first: per layer the distance along the
// pixel's world ray (1e30: none) and the lit, premultiplied colour. GLSL 3.30 indexes sampler arrays by constants
// only, hence one sampler per layer.
uniform sampler2D meshDepth0, meshDepth1, meshDepth2, meshDepth3;
uniform sampler2D meshColor0, meshColor1, meshColor2, meshColor3;
float meshDepth(int k, ivec2 p) {
  return k == 0 ? texelFetch(meshDepth0, p, 0).r
       : k == 1 ? texelFetch(meshDepth1, p, 0).r
       : k == 2 ? texelFetch(meshDepth2, p, 0).r : texelFetch(meshDepth3, p, 0).r;
}
vec4 meshColor(int k, ivec2 p) {
  return k == 0 ? texelFetch(meshColor0, p, 0)
       : k == 1 ? texelFetch(meshColor1, p, 0)
       : k == 2 ? texelFetch(meshColor2, p, 0) : texelFetch(meshColor3, p, 0);
}
// What a part of the volume adds in front of a mesh (render::volumeLayer): MIP and average as a grey of that
// opacity, the others their colour less the background they were composited over.
vec4 volumeLayer(vec4 r) {
#if MODE == MODE_MIP || MODE == MODE_AVERAGE
  return vec4(r.rgb, r.r);
#else
  return vec4(r.rgb - (1.0 - r.a) * background, r.a);
#endif
}
#endif

void main() {
#ifdef TRACE
  int texel = int(gl_FragCoord.x);
  traceAccumulation = texel >= traceSamples;
  traceStopRow = texel == 2 * traceSamples;
  traceIndex = traceAccumulation ? texel - traceSamples : texel;
#endif
  vec2 px;
  vec3 o, d;
  pixelRay(px, o, d);
  vec2 clipT = clipRange(d);  // the clipping range along this ray (VolumeCamera::ray)
  worldDir = d;
  vec4 bg = vec4(background, 1.0);  // opaque: the output is composited over the background
#if defined(MESH_LAYERS) && !defined(TRACE)
  // The volume between the surfaces, each surface after the part in front of it (render::castRay with meshes).
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec3 C = vec3(0.0);
  float A = 0.0, from = clipT.x;
  for (int k = 0; k <= MESH_LAYERS; ++k) {
    float hit = k < MESH_LAYERS ? meshDepth(k, texel) : 1e30;
    bool last = hit >= 1e29;
    vec4 v = volumeLayer(castPart(px, o, d, from, last ? clipT.y : min(hit, clipT.y), vec4(background, 0.0)));
    C += (1.0 - A) * v.rgb;
    A += (1.0 - A) * v.a;
    if (last || A > earlyTermination) break;
    vec4 mc = meshColor(k, texel);
    C += (1.0 - A) * mc.rgb;
    A += (1.0 - A) * mc.a;
    from = hit;
  }
  fragColor = vec4(C + (1.0 - A) * background, 1.0);
#else
  fragColor = castPart(px, o, d, clipT.x, clipT.y, bg);
  fragColor.a = 1.0;  // composited over the background: opaque (the CPU's .npy keeps A; see README)
#endif
#ifdef TRACE
  fragColor = !traceEnded ? vec4(0.0) : traceStopRow ? vec4(traceStop, traceStopT, float(traceCount), 1.0) : traceOut;
#endif
}
