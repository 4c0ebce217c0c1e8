#pragma once
#include <string>

#include <glm/glm.hpp>

namespace vislab::render {

// A ray in voxel coordinates.
struct Ray {
  glm::vec3 origin;     // start
  glm::vec3 direction;  // unit length
};

// The camera of the volume renderers, in voxel coordinates (the box [0, dims - 1]): a view direction,
// an up vector, a target (the volume centre by default), and either a perspective (vertical field of
// view, distance) or an orthographic projection (pixel size in voxels).
struct VolumeCamera {
  glm::vec3 target{0.0f};      // looked-at point
  glm::vec3 forward{0, 1, 0};  // unit view direction
  glm::vec3 up{0, 0, 1};       // unit, perpendicular to forward
  float distance = 100.0f;     // eye to target (perspective)
  float fovYDeg = 60.0f;       // vertical field of view (course: 60 degrees)
  bool ortho = false;          // orthographic projection
  float orthoPixel = 1.0f;     // orthographic pixel size in voxels at zoom 1 (set by fit())
  float zoom = 1.0f;           // > 1 magnifies

  glm::vec3 eye() const { return target - forward * distance; }
  // The perspective focal length in pixels for an image h pixels tall: (h / 2) / tan(fovY / 2).
  float focalPixels(int h) const;
  // The ray through the centre of pixel (px, py) of a w x h image, row 0 at the top.
  Ray ray(float px, float py, int w, int h) const;
  // The inverse: the pixel (px, py) whose ray passes through p (ray(px, py) for the returned values); false
  // when p is not in front of a perspective eye.
  bool project(glm::vec3 p, int w, int h, glm::vec2& px) const;
  // Looks at the volume centre from the course's distance (the largest dimension); for orthographic
  // views the pixel size makes the volume fit: with w x h equal to the volume's extent across the view,
  // pixel centres fall on voxel centres.
  void fit(glm::ivec3 dims, int w, int h);
};

// Camera from azimuth / elevation in degrees (azimuth about +z from the -y side, elevation above the
// xy plane) and zoom, looking at the volume centre.
VolumeCamera cameraFromAngles(glm::ivec3 dims, float azimuthDeg, float elevationDeg, float zoom, bool ortho, int w,
                              int h);
// Camera looking along an axis: "+x" looks along +x (rays travel towards +x), and so on. Image axes:
// +z: columns follow +x, rows follow +y (row 0 is y = 0, as in a (Z, Y, X) array's max over axis 0);
// -z: columns +x, up +y; the x and y views have up = +z. Throws vislab::Error for other names.
VolumeCamera cameraFromView(glm::ivec3 dims, const std::string& view, float zoom, bool ortho, int w, int h);

// Entry and exit distances of a ray with the box [lo, hi]; false when it misses (or exits before 0).
bool intersectBox(const Ray& r, glm::vec3 lo, glm::vec3 hi, float& tNear, float& tFar);

}  // namespace vislab::render
