#pragma once
// A camera as ParaView and VTK state one, and its text as `vislab render` options and as ParaView Python.
#include <string>

#include <glm/glm.hpp>

#include "vislab/render/volume_camera.h"

namespace vislab::render {

// A camera as ParaView and VTK state one (vtkCamera), in world coordinates: image row 0 at the top, the view-up
// vector up in the image (made perpendicular to the view direction), right = direction x up.
struct CameraSpec {
  glm::vec3 position{0.0f, -1.0f, 0.0f};
  glm::vec3 focalPoint{0.0f};
  glm::vec3 viewUp{0.0f, 0.0f, 1.0f};
  float viewAngle = 30.0f;     // vertical field of view, degrees (VTK's default)
  bool ortho = false;          // parallel projection
  float parallelScale = 1.0f;  // with ortho: half the image height in world units
  glm::vec2 clipRange{0.0f};   // near, far distances from the eye along the view direction; (0, 0): none
};
// The camera of a spec for a w x h image; vislab::Error when the position is the focal point, the view-up is
// parallel to the view direction, the angle is outside (0, 180) or the scale or clipping range is not positive.
VolumeCamera cameraFromSpec(const CameraSpec& spec, int w, int h);
// The spec of a camera (the inverse, for an image h pixels tall).
CameraSpec specOfCamera(const VolumeCamera& c, int h);

// The spec as `vislab render` options: --camera-position X,Y,Z --focal-point ... --view-up ... --view-angle A
// (and --ortho --parallel-scale S, --clip-range N,F when set).
std::string cameraSpecOptions(const CameraSpec& spec);
// The spec as ParaView Python lines for a render view named `view` (view.CameraPosition = [x, y, z], ...).
std::string cameraSpecPython(const CameraSpec& spec, const std::string& view = "view");

}  // namespace vislab::render
