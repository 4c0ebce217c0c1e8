#version 330 core
// Height plot (course assignment 1, task 2b): the surface z = scale * h, with Phong reflection computed
// per vertex (Gouraud shading); the colour value and the gradient go on to the fragment shader.
#include "lib/phong.glsl"

layout(location = 0) in vec3 position;  // x = column, y = row, z = scaled height
layout(location = 1) in vec3 normal;
layout(location = 2) in float value;    // colour field
layout(location = 3) in vec2 gradient;  // (dh/dx, dh/dy) of the unscaled height

uniform mat4 model;          // grid units to world
uniform mat4 viewProjection;
uniform vec4 material;       // k_a, k_d, k_s, alpha
uniform vec3 lightPosition;  // world units
uniform vec3 eyePosition;    // world units
uniform int shading;         // 1: Gouraud, 0: unlit
uniform float zOffset;       // lifts lines drawn over the surface

out float vValue;
out vec2 vGradient;    // (dh/dx, dh/dy)
out vec2 vLight;       // (ambient + diffuse, specular)

void main() {
  vec4 world = model * vec4(position + vec3(0.0, 0.0, zOffset), 1.0);
  vec3 n = normalize(mat3(model) * normal);
  vValue = value;
  vGradient = gradient;
  vLight = shading == 1 ? phongTerms(n, normalize(lightPosition - world.xyz), normalize(eyePosition - world.xyz), material)
                        : vec2(1.0, 0.0);
  gl_Position = viewProjection * world;
}
