#version 330 core
// Colour of the height plot: plain colormap with clamping, gradient |dx| |dy| as colour, or the
// bivariate map (grey (0.3, 0.3, 0.3) at gradient magnitude 0 to the colormap colour at 1, clamped);
// the Gouraud lighting terms come from the vertex shader.
#include "lib/colormap.glsl"

in float vValue;
in vec2 vGradient;
in vec2 vLight;
out vec4 fragColor;

uniform int colorMode;         // 0 colormap, 1 gradient x/y, 2 bivariate
uniform float gradientScale;   // multiplies gradients before display / clamping
uniform vec4 solidColor;       // a > 0: draw this colour (wireframe, lines)

void main() {
  if (solidColor.a > 0.0) {
    fragColor = solidColor;
    return;
  }
  vec3 base = mapValue(vValue);
  // Gradient view: |dh/dx| in red, |dh/dy| in green.
  if (colorMode == 1) base = vec3(clamp(abs(vGradient) * gradientScale, 0.0, 1.0), 0.0);
  else if (colorMode == 2) base = mix(vec3(0.3), base, clamp(length(vGradient) * gradientScale, 0.0, 1.0));
  fragColor = vec4(base * vLight.x + vec3(vLight.y), 1.0);
}
