// Volumetric lighting (course assignment 1, task 3b), written for vislab: front-to-back compositing of
// the two-cubes-and-sphere scene, shaded from finite-difference gradients.
// The Lighting panel drives it as it drives the ray casters: its gradient (central or intermediate
// differences), the model (none, Phong, Blinn-Phong, Gooch), k_a, k_d, k_s, alpha and the light.
#define CENTRAL_DIFFERENCES // @setting gradientScheme central
#define LIGHTING // @setting shading phong gooch blinn-phong
#include "lib/shadertoy_scene.glsl"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 eye, rd;
  sceneCamera(fragCoord, eye, rd);
  vec2 hit = sceneBox(eye, rd);
  vec3 color = vec3(0.0);
  float alpha = 0.0;
  if (hit.x < hit.y) {
    float stepLength = (hit.y - hit.x) / float(SCENE_SAMPLES);
    for (int i = 0; i < SCENE_SAMPLES; ++i) {
      vec3 p = eye + rd * (hit.x + (float(i) + 0.5) * stepLength);
      vec4 s = sceneTransfer(sceneDensity(p));
      if (s.a <= 0.0) continue;
#ifdef LIGHTING
      s.rgb = sceneShade(s.rgb, sceneGradient(p, 0.1), -rd);
#endif
      color += (1.0 - alpha) * s.a * s.rgb;
      alpha += (1.0 - alpha) * s.a;
      if (alpha > 0.99) break;  // early ray termination
    }
  }
  fragColor = vec4(color + (1.0 - alpha) * vec3(1.0), 1.0);  // white background
}
