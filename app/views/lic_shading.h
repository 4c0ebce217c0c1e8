#pragma once
// The velocity's LIC texture shading a 2D view or the height plot (shaders/lib/lic.glsl): each colour c becomes
// c x mix(1, 2 l, strength), l = clamp(0.5 + scale (lic - mean), 0, 1).
#include "gl/program.h"
#include "gl/texture.h"
#include "vislab/field/grid2d.h"

namespace vislab::app {

struct LicShading {
  const field::ScalarGrid* lic = nullptr;  // null or empty: no shading
  float strength = 0.0f, mean = 0.5f, scale = 1.0f;

  bool active() const { return lic && !lic->empty() && strength > 0.0f; }
};

// Uploads the LIC into tex, binds it to texture unit `unit` and sets lib/lic.glsl's uniforms (strength 0 when
// inactive, so the shader leaves the colours as they are).
void setLicUniforms(const gl::Program& p, const LicShading& lic, gl::Texture& tex, int unit);

}  // namespace vislab::app
