#version 330 core
// Colour of the height plot: plain colormap with clamping, gradient |dx| |dy| as colour, or the
// bivariate map (grey (0.3, 0.3, 0.3) at gradient magnitude 0 to the colormap colour at 1, clamped);
// the Gouraud lighting terms come from the vertex shader.
#include "lib/colormap.glsl"
#include "lib/lic.glsl"

out vec4 fragColor;

// COLOR_MODE (0 colormap, 1 gradient x/y, 2 bivariate), LIC (the velocity's LIC shades the colours) and SOLID
// (wireframe and lines: each point's colour, solidColor when its alpha is > 0, else the colormap) are #defines set
// by the lab, one program each: a software rasteriser runs every branch for every fragment, and the surface is
// most of the frame.
#ifndef COLOR_MODE
#define COLOR_MODE 0
#endif
in float vValue;
#if COLOR_MODE != 0
in vec2 vGradient;
#endif
in vec2 vLight;
#ifdef LIC
in vec2 vCell;
#endif
uniform float gradientScale;   // multiplies gradients before display / clamping
uniform vec4 solidColor;       // SOLID: a > 0 draws this colour
#ifdef SOLID
uniform int pointColors;       // SOLID: 1 draws each point's own colour (the vector panels' lines and glyphs)
in vec4 vLineColor;
#endif

void main() {
#ifdef SOLID
  if (pointColors == 1) {
    fragColor = vLineColor;
    return;
  }
  if (solidColor.a > 0.0) {
    fragColor = solidColor;
    return;
  }
#endif
#if COLOR_MODE == 1  // gradient view: |dh/dx| in red, |dh/dy| in green
  vec3 base = vec3(clamp(abs(vGradient) * gradientScale, 0.0, 1.0), 0.0);
#elif COLOR_MODE == 2
  vec3 base = mix(vec3(0.3), mapValue(vValue), clamp(length(vGradient) * gradientScale, 0.0, 1.0));
#else
  vec3 base = mapValue(vValue);
#endif
#ifdef LIC
  base = licShade(base, (vCell + 0.5) / licSize);
#endif
  fragColor = vec4(base * vLight.x + vec3(vLight.y), 1.0);
}
