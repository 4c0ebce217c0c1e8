// The volume view's camera (render::VolumeCamera, set by app/views/raycast_uniforms.cpp): what the ray caster's
// pixel rays and the mesh layers' projection both read.
#ifndef VISLAB_VIEW_CAMERA_GLSL
#define VISLAB_VIEW_CAMERA_GLSL
// Camera (VolumeCamera): target, forward, right, up, distance, focal length in pixels, ortho pixel size.
uniform vec3 camTarget;
uniform vec3 camForward;
uniform vec3 camRight;
uniform vec3 camUp;
uniform float camDistance;
uniform float camFocal;
uniform int camOrtho;
uniform float camPixel;
uniform vec2 imageSize;
uniform vec2 camClip;          // near, far distances from the eye along camForward (0, 0: none)

vec3 cameraEye() { return camTarget - camForward * camDistance; }

// The clipping range along a world ray of direction d from the eye (VolumeCamera::ray): [tMin, tMax].
vec2 clipRange(vec3 d) {
  float c = dot(d, camForward);
  if (camClip.x <= 0.0 && camClip.y <= 0.0) return vec2(0.0, 1e30);
  return vec2(camClip.x / c, camClip.y > 0.0 ? camClip.y / c : 1e30);
}
#endif
