#pragma once
#include <glm/glm.hpp>

namespace vislab::render {

// An orbit (turntable) camera around a target: left drag rotates, right drag pans, the wheel zooms.
struct OrbitCamera {
  glm::vec3 target{0.0f};  // point looked at
  float yawDeg = 0.0f;     // rotation about the world z (up) axis, degrees
  float pitchDeg = 45.0f;  // elevation above the xy plane, degrees (clamped to [-89, 89])
  float distance = 2.0f;   // from the target
  float fovYDeg = 60.0f;   // vertical field of view (perspective), degrees

  // Rotates by a mouse drag of (dx, dy) pixels (0.4 degrees per pixel).
  void rotate(float dxPixels, float dyPixels);
  // Moves target in the view plane by a drag of (dx, dy) pixels over a viewport of the given height.
  void pan(float dxPixels, float dyPixels, float viewportHeight);
  // Zooms by wheel steps (each step 10 % closer).
  void zoom(float steps);
  glm::vec3 eye() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
};

}  // namespace vislab::render
