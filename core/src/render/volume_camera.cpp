#include "vislab/render/volume_camera.h"

#include <algorithm>
#include <cmath>

#include "vislab/util/error.h"

namespace vislab::render {

Ray VolumeCamera::ray(float px, float py, int w, int h) const {
  const glm::vec3 right = glm::normalize(glm::cross(forward, up));
  const float u = (px + 0.5f) - 0.5f * static_cast<float>(w), v = 0.5f * static_cast<float>(h) - (py + 0.5f);
  if (ortho) {
    const float s = orthoPixel / zoom;
    return {target - forward * distance + right * (u * s) + up * (v * s), forward};
  }
  return {eye(), glm::normalize(forward * focalPixels(h) + right * u + up * v)};
}

bool VolumeCamera::project(glm::vec3 p, int w, int h, glm::vec2& px) const {
  const glm::vec3 right = glm::normalize(glm::cross(forward, up));
  const glm::vec3 d = p - (target - forward * distance);
  float u = glm::dot(d, right), v = glm::dot(d, up);
  if (ortho) {
    const float s = orthoPixel / zoom;
    u /= s;
    v /= s;
  } else {
    const float z = glm::dot(d, forward);
    if (z <= 1e-6f) return false;
    u *= focalPixels(h) / z;
    v *= focalPixels(h) / z;
  }
  px = {u + 0.5f * static_cast<float>(w) - 0.5f, 0.5f * static_cast<float>(h) - v - 0.5f};
  return true;
}

float VolumeCamera::focalPixels(int h) const {
  return 0.5f * static_cast<float>(h) / std::tan(0.5f * fovYDeg * 3.14159265f / 180.0f);
}

void VolumeCamera::fit(glm::ivec3 dims, int w, int h) {
  const glm::vec3 extent = glm::vec3(dims) - 1.0f;
  target = 0.5f * extent;
  distance = static_cast<float>(std::max({dims.x, dims.y, dims.z}));
  const glm::vec3 right = glm::normalize(glm::cross(forward, up));
  // Extent of the box across the view (projected on right and up).
  const glm::vec3 d(dims);
  const float across = std::fabs(right.x) * d.x + std::fabs(right.y) * d.y + std::fabs(right.z) * d.z;
  const float tall = std::fabs(up.x) * d.x + std::fabs(up.y) * d.y + std::fabs(up.z) * d.z;
  orthoPixel = std::max(across / std::max(w, 1), tall / std::max(h, 1));
  if (ortho) distance = 2.0f * std::max({d.x, d.y, d.z});  // start well outside the box
}

VolumeCamera cameraFromAngles(glm::ivec3 dims, float az, float el, float zoom, bool ortho, int w, int h) {
  const float a = az * 3.14159265f / 180.0f, e = std::clamp(el, -89.9f, 89.9f) * 3.14159265f / 180.0f;
  VolumeCamera c;
  // Eye on the -y side at azimuth 0, elevation 0: looking along +y with +z up.
  c.forward = glm::normalize(glm::vec3(-std::sin(a) * std::cos(e), std::cos(a) * std::cos(e), -std::sin(e)));
  const glm::vec3 right = glm::normalize(glm::cross(c.forward, glm::vec3(0, 0, 1)));
  c.up = glm::normalize(glm::cross(right, c.forward));
  c.ortho = ortho;
  c.zoom = zoom > 0 ? zoom : 1.0f;
  c.fit(dims, w, h);
  return c;
}

VolumeCamera cameraFromView(glm::ivec3 dims, const std::string& view, float zoom, bool ortho, int w, int h) {
  VolumeCamera c;
  // +z: right = forward x up = +x and rows run along +y (row 0 is y = 0), like a (Z, Y, X) array's max
  // over axis 0; -z: right = +x, up = +y.
  if (view == "+z")
    c.forward = {0, 0, 1}, c.up = {0, -1, 0};
  else if (view == "-z")
    c.forward = {0, 0, -1}, c.up = {0, 1, 0};
  else if (view == "+x")
    c.forward = {1, 0, 0}, c.up = {0, 0, 1};
  else if (view == "-x")
    c.forward = {-1, 0, 0}, c.up = {0, 0, 1};
  else if (view == "+y")
    c.forward = {0, 1, 0}, c.up = {0, 0, 1};
  else if (view == "-y")
    c.forward = {0, -1, 0}, c.up = {0, 0, 1};
  else
    throw Error("--view " + view, "choose +x, -x, +y, -y, +z or -z");
  c.ortho = ortho;
  c.zoom = zoom > 0 ? zoom : 1.0f;
  c.fit(dims, w, h);
  return c;
}

bool intersectBox(const Ray& r, glm::vec3 lo, glm::vec3 hi, float& tNear, float& tFar) {
  tNear = 0.0f;
  tFar = 1e30f;
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(r.direction[k]) < 1e-12f) {
      if (r.origin[k] < lo[k] || r.origin[k] > hi[k]) return false;
      continue;
    }
    const float inv = 1.0f / r.direction[k];
    float t0 = (lo[k] - r.origin[k]) * inv, t1 = (hi[k] - r.origin[k]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    tNear = std::max(tNear, t0);
    tFar = std::min(tFar, t1);
  }
  return tNear <= tFar;
}

}  // namespace vislab::render
