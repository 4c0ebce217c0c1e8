// The loaded volume on iChannel0 (a sampler3D, values 0..1): a maximum-intensity projection through a box
// that turns with time, coloured through the current colormap on iChannel1. Written for vislab to show
// the lab's own data in a ShaderToy shader. The two lines below bind the channels when nothing else does:
// @iChannel0 volume
// @iChannel1 colormap

uniform float samples; // @range 16 256 = 192
uniform float gain; // @range 0.5 4 = 1.2

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
  float a = 0.3 * iTime;
  // An orthographic ray through the unit box, turned about the volume's z axis.
  vec3 dir = vec3(sin(a), cos(a), 0.0), right = vec3(cos(a), -sin(a), 0.0), up = vec3(0.0, 0.0, 1.0);
  vec3 start = vec3(0.5) - 0.8 * dir + 0.6 * (uv.x * right + uv.y * up);
  float best = 0.0;
  int n = int(samples);
  for (int i = 0; i < 256; ++i) {
    if (i >= n) break;
    vec3 p = start + dir * (1.6 * float(i) / float(n));
    if (all(greaterThanEqual(p, vec3(0.0))) && all(lessThanEqual(p, vec3(1.0)))) best = max(best, texture(iChannel0, p).r);
  }
  fragColor = vec4(texture(iChannel1, vec2(clamp(best * gain, 0.0, 1.0), 0.5)).rgb, 1.0);
}
