#include "vislab/render/volume_camera.h"

#include <algorithm>
#include <cmath>

#include "vislab/util/error.h"

namespace vislab::render {

Ray marchRay(const Ray& world, const volume::Geometry& g) {
  return MarchTransform(g)(world);
}

glm::mat3 marchToWorld(const volume::Geometry& g) {
  glm::dmat3 m = g.direction;
  for (int c = 0; c < 3; ++c) m[c] *= g.spacing[c] / g.minSpacing();
  return glm::mat3(m);
}

MarchTransform::MarchTransform(const volume::Geometry& g)
    : identity(g.isIdentity()), hmin(static_cast<float>(g.minSpacing())), toWorld(marchToWorld(g)) {
  glm::dmat3 m = glm::transpose(g.direction);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] /= g.spacing[r];
  toIndex = glm::mat3(m);
  offset = glm::vec3(-(m * g.origin));
}

PixelRays::PixelRays(const VolumeCamera& c, int w, int h)
    : base(c.target - c.forward * c.distance),
      forward(c.forward),
      right(glm::normalize(glm::cross(c.forward, c.up))),
      up(c.up),
      halfW(0.5f * static_cast<float>(w)),
      halfH(0.5f * static_cast<float>(h)),
      focal(c.focalPixels(h)),
      pixel(c.orthoPixel / c.zoom),
      nearClip(c.nearClip),
      farClip(c.farClip),
      ortho(c.ortho),
      clipped(c.nearClip > 0.0f || c.farClip > 0.0f) {}

Ray VolumeCamera::ray(float px, float py, int w, int h) const {
  return PixelRays(*this, w, h)(px, py);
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
  return zoom * 0.5f * static_cast<float>(h) / std::tan(0.5f * fovYDeg * 3.14159265f / 180.0f);
}

void VolumeCamera::fit(const volume::Geometry& g, glm::ivec3 dims, int w, int h) {
  target = glm::vec3(g.toWorld(0.5 * (glm::dvec3(dims) - 1.0)));
  // The box's edges in the world: dims x spacing along each index axis (a voxel's width included).
  glm::vec3 edge[3];
  float longest = 0.0f;
  for (int i = 0; i < 3; ++i) {
    edge[i] = glm::vec3(g.direction[i] * (g.spacing[i] * dims[i]));
    longest = std::max(longest, glm::length(edge[i]));
  }
  // Perspective: the eye far enough that the box's bounding sphere (radius: half its diagonal) fits the narrower of
  // the two fields of view, so no view direction cuts the volume off.
  const float radius =
      0.5f * std::sqrt(glm::dot(edge[0], edge[0]) + glm::dot(edge[1], edge[1]) + glm::dot(edge[2], edge[2]));
  const float halfY = 0.5f * fovYDeg * 3.14159265f / 180.0f;
  const float halfX =
      std::atan(std::tan(halfY) * static_cast<float>(std::max(w, 1)) / static_cast<float>(std::max(h, 1)));
  distance = radius > 0.0f ? radius / std::sin(std::min(halfX, halfY)) : longest;
  const glm::vec3 right = glm::normalize(glm::cross(forward, up));
  // Extent of the box across the view (its edges projected on right and up).
  float across = 0.0f, tall = 0.0f;
  for (const glm::vec3& e : edge) {
    across += std::fabs(glm::dot(e, right));
    tall += std::fabs(glm::dot(e, up));
  }
  orthoPixel = std::max(across / std::max(w, 1), tall / std::max(h, 1));
  if (ortho) distance = 2.0f * longest;  // start well outside the box
}

VolumeCamera cameraFromAngles(const volume::Geometry& g, glm::ivec3 dims, float az, float el, float zoom, bool ortho,
                              int w, int h) {
  const float a = az * 3.14159265f / 180.0f, e = std::clamp(el, -89.9f, 89.9f) * 3.14159265f / 180.0f;
  VolumeCamera c;
  // Eye on the -y side at azimuth 0, elevation 0: looking along +y with +z up.
  c.forward = glm::normalize(glm::vec3(-std::sin(a) * std::cos(e), std::cos(a) * std::cos(e), -std::sin(e)));
  const glm::vec3 right = glm::normalize(glm::cross(c.forward, glm::vec3(0, 0, 1)));
  c.up = glm::normalize(glm::cross(right, c.forward));
  c.ortho = ortho;
  c.zoom = zoom > 0 ? zoom : 1.0f;
  c.fit(g, dims, w, h);
  return c;
}

VolumeCamera cameraFromView(const volume::Geometry& g, glm::ivec3 dims, const std::string& view, float zoom, bool ortho,
                            int w, int h) {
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
  c.fit(g, dims, w, h);
  return c;
}

bool intersectBox(const Ray& r, glm::vec3 lo, glm::vec3 hi, float& tNear, float& tFar) {
  tNear = r.tMin;
  tFar = r.tMax;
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
