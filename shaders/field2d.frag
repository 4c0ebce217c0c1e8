#version 330 core
// The 2D field view: the scalar field (a R32F texture, row 0 = y 0 at the bottom) through the colormap.
#include "lib/colormap.glsl"
in vec2 vUv;
out vec4 fragColor;
uniform sampler2D field;
void main() {
  fragColor = vec4(mapValue(texture(field, vUv).r), 1.0);
}
