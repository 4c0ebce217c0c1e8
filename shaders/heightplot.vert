#version 330 core
// Height plot (course assignment 1, task 2b): the surface z = scale * h, with Phong reflection computed
// per vertex (Gouraud shading); the colour value and the gradient go on to the fragment shader.
#include "lib/shading.glsl"

layout(location = 0) in vec3 position;  // x = column, y = row, z = scaled height
layout(location = 1) in vec3 normal;
layout(location = 2) in float value;    // colour field
layout(location = 3) in vec2 gradient;  // (dh/dx, dh/dy) of the unscaled height
#ifdef SOLID
layout(location = 4) in vec4 lineColor;  // lines and glyphs of the vector panels: a colour per point
out vec4 vLineColor;
#endif

uniform mat4 model;          // grid units to world
uniform mat4 viewProjection;
uniform vec4 material;       // k_a, k_d, k_s, alpha
uniform vec3 lightPosition;  // world units
uniform vec3 eyePosition;    // world units
uniform int shading;         // 1: Gouraud, 0: unlit (where GOURAUD is defined: the surface's variant)
uniform float zOffset;       // lifts lines drawn over the surface

// COLOR_MODE, GOURAUD and LIC: the lab's #defines, as in heightplot.frag. Each varying costs a plane equation per
// triangle in a software rasteriser, so the gradient is passed on only where the colour uses it.
#ifndef COLOR_MODE
#define COLOR_MODE 0
#endif
out float vValue;
#if COLOR_MODE != 0
out vec2 vGradient;    // (dh/dx, dh/dy)
#endif
out vec2 vLight;       // (ambient + diffuse, specular)
#ifdef LIC
out vec2 vCell;        // the grid position, where the LIC shading is looked up
#endif

void main() {
  vec4 world = model * vec4(position + vec3(0.0, 0.0, zOffset), 1.0);
  vec3 n = normalize(mat3(model) * normal);
  vValue = value;
#ifdef SOLID
  vLineColor = lineColor;
#endif
#ifdef LIC
  vCell = position.xy;
#endif
#if COLOR_MODE != 0
  vGradient = gradient;
#endif
#ifdef GOURAUD  // a #define: a software rasteriser would evaluate the lighting for unlit plots too
  vLight = shading == 1 ? phongTerms(n, normalize(lightPosition - world.xyz), normalize(eyePosition - world.xyz), material)
                        : vec2(1.0, 0.0);
#else
  vLight = vec2(1.0, 0.0);
#endif
  gl_Position = viewProjection * world;
}
