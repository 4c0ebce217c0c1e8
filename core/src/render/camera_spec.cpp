#include "vislab/render/camera_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vislab/util/error.h"
#include "vislab/util/format.h"

namespace vislab::render {

VolumeCamera cameraFromSpec(const CameraSpec& spec, int w, int h) {
  (void)w;
  const glm::vec3 view = spec.focalPoint - spec.position;
  const float dist = glm::length(view);
  if (!(dist > 1e-9f)) throw Error("--camera-position", "the camera is at its focal point; move one of them");
  VolumeCamera c;
  c.forward = view / dist;
  const glm::vec3 up = spec.viewUp - glm::dot(spec.viewUp, c.forward) * c.forward;
  if (!(glm::length(up) > 1e-6f * std::max(1.0f, glm::length(spec.viewUp))))
    throw Error("--view-up", "is parallel to the view direction (or zero); give a vector across it");
  c.up = glm::normalize(up);
  c.target = spec.focalPoint;
  c.distance = dist;
  if (!(spec.viewAngle > 0.0f && spec.viewAngle < 180.0f))
    throw Error("--view-angle", "must be between 0 and 180 degrees");
  c.fovYDeg = spec.viewAngle;
  c.ortho = spec.ortho;
  if (spec.ortho && !(spec.parallelScale > 0.0f)) throw Error("--parallel-scale", "must be positive");
  c.orthoPixel = 2.0f * spec.parallelScale / static_cast<float>(std::max(h, 1));
  if (spec.clipRange != glm::vec2(0.0f)) {
    if (!(spec.clipRange.x >= 0.0f && spec.clipRange.y > spec.clipRange.x))
      throw Error("--clip-range", "expected NEAR,FAR with 0 <= NEAR < FAR");
    c.nearClip = spec.clipRange.x;
    c.farClip = spec.clipRange.y;
  }
  return c;
}

CameraSpec specOfCamera(const VolumeCamera& c, int h) {
  CameraSpec s;
  s.position = c.eye();
  s.focalPoint = c.target;
  s.viewUp = c.up;
  s.viewAngle = c.fovYDeg;
  s.ortho = c.ortho;
  s.parallelScale = 0.5f * static_cast<float>(h) * c.orthoPixel / c.zoom;
  if (!c.ortho && c.zoom != 1.0f) {  // zoom narrows the field of view: tan(fov' / 2) = tan(fov / 2) / zoom
    s.viewAngle = 2.0f * std::atan(std::tan(0.5f * c.fovYDeg * 3.14159265f / 180.0f) / c.zoom) * 180.0f / 3.14159265f;
  }
  s.clipRange = {c.nearClip, c.farClip};
  return s;
}

namespace {
std::string triple(glm::vec3 v, const char* sep) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.6g%s%.6g%s%.6g", v.x, sep, v.y, sep, v.z);
  return buf;
}
std::string number(float x) {
  return util::formatNumber(x);
}
}  // namespace

std::string cameraSpecOptions(const CameraSpec& s) {
  std::string out = "--camera-position " + triple(s.position, ",") + " --focal-point " + triple(s.focalPoint, ",") +
                    " --view-up " + triple(s.viewUp, ",") + " --view-angle " + number(s.viewAngle);
  if (s.ortho) out += " --ortho --parallel-scale " + number(s.parallelScale);
  if (s.clipRange != glm::vec2(0.0f)) out += " --clip-range " + number(s.clipRange.x) + "," + number(s.clipRange.y);
  return out;
}

std::string cameraSpecPython(const CameraSpec& s, const std::string& v) {
  std::string out = v + ".CameraPosition = [" + triple(s.position, ", ") + "]\n" + v + ".CameraFocalPoint = [" +
                    triple(s.focalPoint, ", ") + "]\n" + v + ".CameraViewUp = [" + triple(s.viewUp, ", ") + "]\n" + v +
                    ".CameraViewAngle = " + number(s.viewAngle) + "\n" + v +
                    ".CameraParallelProjection = " + (s.ortho ? "1" : "0") + "\n";
  if (s.ortho) out += v + ".CameraParallelScale = " + number(s.parallelScale) + "\n";
  return out;
}

}  // namespace vislab::render
