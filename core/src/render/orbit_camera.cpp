#include "vislab/render/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace vislab::render {

void OrbitCamera::rotate(float dx, float dy) {
  yawDeg -= 0.4f * dx;
  pitchDeg = std::clamp(pitchDeg + 0.4f * dy, -89.0f, 89.0f);
}

void OrbitCamera::pan(float dx, float dy, float viewportHeight) {
  const glm::mat4 v = view();
  const glm::vec3 right(v[0][0], v[1][0], v[2][0]), up(v[0][1], v[1][1], v[2][1]);
  const float perPixel = 2.0f * distance * std::tan(glm::radians(fovYDeg) / 2) / std::max(1.0f, viewportHeight);
  target += (-dx * right + dy * up) * perPixel;
}

void OrbitCamera::zoom(float steps) {
  distance = std::clamp(distance * std::pow(0.9f, steps), 1e-3f, 1e6f);
}

glm::vec3 OrbitCamera::eye() const {
  const float yaw = glm::radians(yawDeg), pitch = glm::radians(pitchDeg);
  return target +
         distance * glm::vec3(std::cos(pitch) * std::sin(yaw), -std::cos(pitch) * std::cos(yaw), std::sin(pitch));
}

glm::mat4 OrbitCamera::view() const {
  return glm::lookAt(eye(), target, glm::vec3(0, 0, 1));
}

glm::mat4 OrbitCamera::projection(float aspect) const {
  return glm::perspective(glm::radians(fovYDeg), std::max(aspect, 1e-3f), distance * 0.01f, distance * 100.0f);
}

}  // namespace vislab::render
