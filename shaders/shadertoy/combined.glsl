// Compositing and lighting combined (course assignment 1, task 3c), written for vislab: the lighting
// scene under the three compositing schemes, every sample along the ray lit.
// The Lighting panel (gradient, model, material, light) and the Compositing panel's mode drive it, as they
// drive the ray casters.
#define CENTRAL_DIFFERENCES // @setting gradientScheme central
#define LIGHTING // @setting shading phong gooch blinn-phong
#include "lib/shadertoy_scene.glsl"

uniform int technique; // @setting mode composite mip average

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 eye, rd;
  sceneCamera(fragCoord, eye, rd);
  vec2 hit = sceneBox(eye, rd);
  vec3 color = vec3(0.0), best = vec3(0.0), sum = vec3(0.0);
  float alpha = 0.0, bestValue = -1.0;
  int count = 0;
  if (hit.x < hit.y) {
    float stepLength = (hit.y - hit.x) / float(SCENE_SAMPLES);
    for (int i = 0; i < SCENE_SAMPLES; ++i) {
      vec3 p = eye + rd * (hit.x + (float(i) + 0.5) * stepLength);
      float d = sceneDensity(p);
      vec4 s = sceneTransfer(d);
      ++count;
      if (s.a <= 0.0) continue;
      vec3 lit = s.rgb;
#ifdef LIGHTING
      lit = sceneShade(s.rgb, sceneGradient(p, 0.1), -rd);
#endif
      if (technique == 0) {
        color += (1.0 - alpha) * s.a * lit;
        alpha += (1.0 - alpha) * s.a;
        if (alpha > 0.99) break;
      } else if (technique == 1) {
        if (d > bestValue) {  // MIP: the lit colour of the densest sample
          bestValue = d;
          best = lit;
        }
      } else {
        sum += lit * d;  // average intensity, weighted by density
      }
    }
  }
  if (technique == 1) {
    color = bestValue > 0.0 ? best : vec3(1.0);
    alpha = 1.0;
  } else if (technique == 2) {
    float w = 1.0 / (0.065 * float(max(count, 1)));  // normalised by the largest density sum
    color = sum * w;
    alpha = clamp(length(sum) * w * 4.0, 0.0, 1.0);
    color = color + (1.0 - alpha) * vec3(1.0);
    alpha = 1.0;
  }
  fragColor = vec4(color + (1.0 - alpha) * vec3(1.0), 1.0);
}
