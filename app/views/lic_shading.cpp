#include "views/lic_shading.h"

namespace vislab::app {

void setLicUniforms(const gl::Program& p, const LicShading& lic, gl::Texture& tex, int unit) {
  const bool on = lic.active();
  if (on) {
    tex.upload(lic.lic->width, lic.lic->height, 1, GL_R32F, GL_RED, GL_FLOAT, lic.lic->data.data());
    tex.setFilter(GL_LINEAR);
    tex.setWrap(GL_REPEAT);
  }
  tex.bind(unit);
  p.set("lic", unit);
  p.set("licStrength", on ? lic.strength : 0.0f);
  p.set("licMean", lic.mean);
  p.set("licScale", lic.scale);
  p.set("licSize", on ? glm::vec2(lic.lic->width, lic.lic->height) : glm::vec2(1.0f));
}

}  // namespace vislab::app
