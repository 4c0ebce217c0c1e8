#version 330 core
// The 2D field view: the scalar field (a R32F texture, row 0 = y 0 at the bottom) through the colormap, shaded by
// the velocity's LIC when the LIC panel asks: colour x mix(1, 2 l, strength), l the LIC stretched about its mean.
#include "lib/colormap.glsl"
#include "lib/lic.glsl"
in vec2 vUv;
out vec4 fragColor;
uniform sampler2D field;
void main() {
  fragColor = vec4(licShade(mapValue(texture(field, vUv).r), vUv), 1.0);
}
