#pragma once
#include <string>

#include <glm/glm.hpp>

#include "vislab/volume/geometry.h"

namespace vislab::render {

// A ray: in world coordinates from a camera; in index coordinates (marchRay) inside the ray casters.
struct Ray {
  glm::vec3 origin;     // start
  glm::vec3 direction;  // unit length in world coordinates
  float tMin = 0.0f;    // the part of the ray that may be drawn: the camera's clipping range
  float tMax = 1e30f;
};

// The index-space ray that the ray casters march for a world ray: origin in voxels, direction scaled so that t
// advances one smallest spacing of world distance per unit (one transform per ray, none per sample). With the
// identity geometry it is the world ray itself.
Ray marchRay(const Ray& world, const volume::Geometry& g);
// Index-space vectors to world vectors in units of the smallest spacing: marchToWorld(g) * marchRay(r).direction
// = r.direction.
glm::mat3 marchToWorld(const volume::Geometry& g);
// marchRay in float, its matrices made once (per render) instead of per ray.
struct MarchTransform {
  explicit MarchTransform(const volume::Geometry& g);
  Ray operator()(const Ray& world) const {  // inline: once per ray
    if (identity) return world;
    const float toMarch = 1.0f / hmin;  // march t = world distance / smallest spacing
    return {toIndex * world.origin + offset, (toIndex * world.direction) * hmin, world.tMin * toMarch,
            world.tMax < 1e30f ? world.tMax * toMarch : 1e30f};
  }
  bool identity = true;
  glm::mat3 toIndex{1.0f};  // world vectors to index ones: S^-1 R^T
  glm::vec3 offset{0.0f};   // the index of the world origin
  float hmin = 1.0f;        // the smallest spacing
  glm::mat3 toWorld{1.0f};  // marchToWorld
};

// The camera of the volume renderers, in world coordinates (the volume's box placed by its geometry; voxel
// coordinates for the identity): a view direction, an up vector, a target (the box centre by default), and
// either a perspective (vertical field of view, distance) or an orthographic projection (pixel size in world
// units).
struct VolumeCamera {
  glm::vec3 target{0.0f};      // looked-at point
  glm::vec3 forward{0, 1, 0};  // unit view direction
  glm::vec3 up{0, 0, 1};       // unit, perpendicular to forward
  float distance = 100.0f;     // eye to target (perspective)
  float fovYDeg = 60.0f;       // vertical field of view (course: 60 degrees)
  bool ortho = false;          // orthographic projection
  float orthoPixel = 1.0f;     // orthographic pixel size in world units at zoom 1 (set by fit())
  float zoom = 1.0f;           // > 1 magnifies
  float nearClip = 0.0f;       // clipping planes perpendicular to forward, distances from the eye (0, 0: none)
  float farClip = 0.0f;

  glm::vec3 eye() const { return target - forward * distance; }
  // The perspective focal length in pixels for an image h pixels tall: zoom (h / 2) / tan(fovY / 2) (zoom narrows
  // the field of view, as the orthographic zoom shrinks the pixel).
  float focalPixels(int h) const;
  // The ray through the centre of pixel (px, py) of a w x h image, row 0 at the top.
  Ray ray(float px, float py, int w, int h) const;
  // The inverse: the pixel (px, py) whose ray passes through p (ray(px, py) for the returned values); false
  // when p is not in front of a perspective eye.
  bool project(glm::vec3 p, int w, int h, glm::vec2& px) const;
  // Looks at the box centre from where its bounding sphere (half the diagonal of dims x spacing) fits the narrower
  // field of view, so no direction cuts the volume off; for orthographic views the pixel size makes the box fit:
  // with w x h equal to the volume's extent across the view, pixel centres fall on voxel centres.
  void fit(const volume::Geometry& g, glm::ivec3 dims, int w, int h);
  void fit(glm::ivec3 dims, int w, int h) { fit(volume::Geometry{}, dims, w, h); }
};

// The rays of a camera for a w x h image with the per-camera work (basis, focal length) done once: what renders
// call per pixel. VolumeCamera::ray is one of these made for one ray.
struct PixelRays {
  PixelRays(const VolumeCamera& c, int w, int h);
  Ray operator()(float px, float py) const {
    const float u = (px + 0.5f) - halfW, v = halfH - (py + 0.5f);
    Ray r = ortho ? Ray{base + right * (u * pixel) + up * (v * pixel), forward}
                  : Ray{base, glm::normalize(forward * focal + right * u + up * v)};
    if (clipped) {  // planes at these depths along forward: t = depth / (d . forward)
      const float c = glm::dot(r.direction, forward);
      r.tMin = nearClip / c;
      r.tMax = farClip > 0.0f ? farClip / c : 1e30f;
    }
    return r;
  }
  glm::vec3 base, forward, right, up;  // base: the eye, or the orthographic view plane's centre
  float halfW, halfH, focal, pixel, nearClip, farClip;
  bool ortho, clipped;
};

// Camera from azimuth / elevation in degrees (azimuth about world +z from the -y side, elevation above the
// xy plane) and zoom, looking at the box centre (the dims-only forms: the identity geometry).
VolumeCamera cameraFromAngles(const volume::Geometry& g, glm::ivec3 dims, float azimuthDeg, float elevationDeg,
                              float zoom, bool ortho, int w, int h);
inline VolumeCamera cameraFromAngles(glm::ivec3 dims, float az, float el, float zoom, bool ortho, int w, int h) {
  return cameraFromAngles(volume::Geometry{}, dims, az, el, zoom, ortho, w, h);
}
// Camera looking along an axis: "+x" looks along +x (rays travel towards +x), and so on. Image axes:
// +z: columns follow +x, rows follow +y (row 0 is y = 0, as in a (Z, Y, X) array's max over axis 0);
// -z: columns +x, up +y; the x and y views have up = +z (world axes). Throws vislab::Error for other names.
VolumeCamera cameraFromView(const volume::Geometry& g, glm::ivec3 dims, const std::string& view, float zoom, bool ortho,
                            int w, int h);
inline VolumeCamera cameraFromView(glm::ivec3 dims, const std::string& view, float zoom, bool ortho, int w, int h) {
  return cameraFromView(volume::Geometry{}, dims, view, zoom, ortho, w, h);
}

// Entry and exit distances of a ray with the box [lo, hi]; false when it misses (or exits before 0).
bool intersectBox(const Ray& r, glm::vec3 lo, glm::vec3 hi, float& tNear, float& tFar);

}  // namespace vislab::render
