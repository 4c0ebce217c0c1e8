// The lighting scene of the course (assignment 1, task 3b), written for vislab: two cubes (centre 0,
// half-width 1; centre (1, 1, 1), half-width 1.5) and a sphere (centre (1, 0, 3), radius 0.5) whose
// densities 0.015, 0.02 and 0.03 add up, inside the box (-1.5)^3 .. (2.5, 2.5, 3.5). Shared by
// lighting.glsl and combined.glsl.

const vec3 SCENE_MIN = vec3(-1.5);
const vec3 SCENE_MAX = vec3(2.5, 2.5, 3.5);
const int SCENE_SAMPLES = 256;

// A soft edge of width 0.3 gives the finite differences something to differentiate (a hard step would
// light only a one-sample shell).
float insideCube(vec3 p, vec3 c, float h) {
  vec3 d = abs(p - c) - vec3(h);
  return 1.0 - smoothstep(-0.15, 0.15, max(d.x, max(d.y, d.z)));
}
float insideSphere(vec3 p, vec3 c, float r) { return 1.0 - smoothstep(-0.15, 0.15, length(p - c) - r); }

float sceneDensity(vec3 p) {
  return 0.015 * insideCube(p, vec3(0.0), 1.0) + 0.02 * insideCube(p, vec3(1.0), 1.5) +
         0.03 * insideSphere(p, vec3(1.0, 0.0, 3.0), 0.5);
}

// Step transfer function: blue, green, red, then black for the densest overlaps.
vec4 sceneTransfer(float d) {
  if (d < 0.01) return vec4(0.0);
  if (d < 0.018) return vec4(0.0, 0.0, 1.0, 0.02);
  if (d < 0.026) return vec4(0.0, 1.0, 0.0, 0.03);
  if (d < 0.04) return vec4(1.0, 0.0, 0.0, 0.05);
  return vec4(0.0, 0.0, 0.0, 0.08);
}

vec2 sceneBox(vec3 ro, vec3 rd) {
  vec3 inv = 1.0 / rd;
  vec3 t0 = (SCENE_MIN - ro) * inv, t1 = (SCENE_MAX - ro) * inv;
  vec3 lo = min(t0, t1), hi = max(t0, t1);
  return vec2(max(max(lo.x, lo.y), max(lo.z, 0.0)), min(min(hi.x, hi.y), hi.z));
}

// The gradient of the density by intermediate (forward) or central differences with spacing h.
vec3 sceneGradient(vec3 p, float h) {
#ifdef CENTRAL_DIFFERENCES
  return vec3(sceneDensity(p + vec3(h, 0, 0)) - sceneDensity(p - vec3(h, 0, 0)),
              sceneDensity(p + vec3(0, h, 0)) - sceneDensity(p - vec3(0, h, 0)),
              sceneDensity(p + vec3(0, 0, h)) - sceneDensity(p - vec3(0, 0, h))) / (2.0 * h);
#else
  float f = sceneDensity(p);
  return vec3(sceneDensity(p + vec3(h, 0, 0)) - f, sceneDensity(p + vec3(0, h, 0)) - f,
              sceneDensity(p + vec3(0, 0, h)) - f) / h;
#endif
}

// The Lighting panel's model, material and light, the same settings both ray casters read (the course's
// skeleton used Blinn-Phong with k_a 0.5, k_d 0.5, k_s 0.7, alpha 50 and light direction (1, -1, -1): the example
// sessions set those).
uniform int shadingModel;     // @setting shading phong gooch blinn-phong
uniform vec4 material;        // @setting material
uniform int lightAtEye;       // @setting lightAtEye
uniform vec3 lightDirection;  // @setting lightDirection
uniform vec4 gooch;           // @setting gooch
uniform float goochEdge;      // @setting goochEdge
#include "lib/shading.glsl"

// A sample's colour lit by the Lighting panel's model; a zero gradient gives base (k_a + k_d), as the ray casters.
vec3 sceneShade(vec3 base, vec3 gradient, vec3 viewDir) {
  if (dot(gradient, gradient) < 1e-12) return base * (material.x + material.y);
  vec3 n = faceViewer(-normalize(gradient), viewDir);  // the normal points out of the denser side
  vec3 l = lightAtEye == 1 ? viewDir : normalize(-lightDirection);
  if (shadingModel == 1) return goochColor(base, n, l, viewDir, gooch, goochEdge);
  return litColor(base, shadingModel == 2 ? blinnPhongTerms(n, l, viewDir, material) : phongTerms(n, l, viewDir, material));
}

void sceneCamera(vec2 fragCoord, out vec3 eye, out vec3 rd) {
  vec2 uv = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
  float angle = 0.4 * iTime + 0.6;
  vec3 target = vec3(0.5, 0.5, 1.0);
  eye = target + vec3(7.0 * cos(angle), 2.5, 7.0 * sin(angle));
  vec3 fwd = normalize(target - eye), right = normalize(cross(fwd, vec3(0.0, 1.0, 0.0))), up = cross(right, fwd);
  rd = normalize(fwd * 1.8 + uv.x * right + uv.y * up);
}
