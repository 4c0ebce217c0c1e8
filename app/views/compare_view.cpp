#include "views/compare_view.h"

#include <algorithm>
#include <cmath>

namespace vislab::app {

CompareView::CompareView(const std::string& shaderRoot)
    : program_("compare", shaderRoot,
               {{GL_VERTEX_SHADER, "shaders/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "shaders/compare.frag"}}) {}

glm::ivec2 CompareView::sideSize(CompareLayout layout, int w, int h) {
  return {layout == CompareLayout::SideBySide ? std::max(1, w / 2) : std::max(1, w), std::max(1, h)};
}

bool CompareView::flickerShowsB(const CompareSettings& c, double time) {
  const double phase = time * std::max(c.flickerRate, 0.01f);
  return phase - std::floor(phase) >= 0.5;
}

void CompareView::render(const SidePicture& a, const SidePicture& b, const CompareSettings& c, double time, int w,
                         int h) {
  fbo_.resize(w, h);
  fbo_.bind();
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (program_.valid()) {
    program_.use();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, a.texture);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, b.texture);
    glActiveTexture(GL_TEXTURE0);
    program_.set("texA", 0);
    program_.set("texB", 1);
    program_.set("bottomUpA", a.bottomUp ? 1 : 0);
    program_.set("bottomUpB", b.bottomUp ? 1 : 0);
    program_.set("arrangement", static_cast<int>(c.layout));
    program_.set("wipe", c.wipe);
    program_.set("gain", c.gain);
    program_.set("showB", flickerShowsB(c, time) ? 1 : 0);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    pass_.draw();
  }
  gl::Framebuffer::unbind();
}

}  // namespace vislab::app
