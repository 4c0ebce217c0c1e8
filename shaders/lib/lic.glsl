// The velocity's LIC shading a colour (app/views/lic_shading.h): c x mix(1, 2 l, strength), l the LIC at uv
// stretched about its mean, clamped to [0, 1]. licStrength 0 leaves c as it is.
uniform sampler2D lic;
uniform float licStrength;
uniform float licMean;
uniform float licScale;
uniform vec2 licSize;  // cells; a cell centre (i, j) is at uv (i + 0.5, j + 0.5) / licSize

vec3 licShade(vec3 c, vec2 uv) {
  if (licStrength <= 0.0) return c;
  float l = clamp(0.5 + licScale * (texture(lic, uv).r - licMean), 0.0, 1.0);
  return c * mix(1.0, 2.0 * l, licStrength);
}
