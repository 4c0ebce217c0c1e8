#include "views/raycast_uniforms.h"

#include "vislab/render/settings_fields.h"
#include "vislab/render/volume_camera.h"

namespace vislab::app {

// Every kGpu row of the render table as the uniform of its name (bools and enums as int); a program skips
// the names it does not declare. The packed ones (stepSize, material, gooch) and the gated aoStrength are set
// by name below.
void setFieldUniforms(const gl::Program& P, const render::RenderSettings& s) {
  for (const auto& f : render::renderFields()) {
    if (!f.has(fields::kGpu)) continue;
    const fields::Value v = f.get(s);
    const auto x = [&](int i) { return static_cast<float>(v.v[i]); };
    switch (f.kind) {
      case fields::Kind::Float:
        P.set(f.name, x(0));
        break;
      case fields::Kind::Vec3:
        P.set(f.name, glm::vec3(x(0), x(1), x(2)));
        break;
      case fields::Kind::Vec4:
        P.set(f.name, glm::vec4(x(0), x(1), x(2), x(3)));
        break;
      default:
        P.set(f.name, static_cast<int>(v.v[0]));
        break;
    }
  }
}

// The camera as raycast.frag's pixelRay reads it (VolumeCamera::ray), and the volume's geometry as its marchRay
// does (render::marchRay: world rays into index space, t in units of the smallest spacing).
void setCameraUniforms(const gl::Program& P, const render::VolumeCamera& cam, const volume::Geometry& g, int w, int h) {
  const glm::dmat4 toIndex = g.worldToIndex();
  const float hmin = static_cast<float>(g.minSpacing());
  P.set("worldToIndex", glm::mat4(toIndex));
  P.set("marchScale", hmin);
  P.set("marchToWorld", render::marchToWorld(g));
  P.set("camClip", glm::vec2(cam.nearClip, cam.farClip));
  P.set("camTarget", cam.target);
  P.set("camForward", cam.forward);
  P.set("camRight", glm::normalize(glm::cross(cam.forward, cam.up)));
  P.set("camUp", cam.up);
  P.set("camDistance", cam.distance);
  P.set("camFocal", cam.focalPixels(h));
  P.set("camOrtho", cam.ortho ? 1 : 0);
  P.set("camPixel", cam.orthoPixel / cam.zoom);
  P.set("imageSize", glm::vec2(w, h));
}

}  // namespace vislab::app
