#version 330 core
// The meshes of the volume view projected as the ray caster's camera sees them (render::VolumeCamera: pixel
// centres on the rays of VolumeCamera::ray), for the depth peeling of app/views/mesh_layers.cpp.
#include "lib/view_camera.glsl"

layout(location = 0) in vec3 position;  // world
layout(location = 1) in vec3 normal;
uniform vec2 depthRange;  // near and far distances along camForward that the depth buffer spans
out vec3 worldPos;
out vec3 worldNormal;

void main() {
  worldPos = position;
  worldNormal = normal;
  vec3 rel = position - cameraEye();
  float z = dot(rel, camForward), x = dot(rel, camRight), y = dot(rel, camUp);
  float zn = 2.0 * (z - depthRange.x) / (depthRange.y - depthRange.x) - 1.0;
  vec2 halfSize = 0.5 * imageSize;
  if (camOrtho == 1)
    gl_Position = vec4(x / (camPixel * halfSize.x), y / (camPixel * halfSize.y), zn, 1.0);
  else
    gl_Position = vec4(camFocal * x / halfSize.x, camFocal * y / halfSize.y, zn * z, z);
}
