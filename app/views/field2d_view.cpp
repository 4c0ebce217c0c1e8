#include "views/field2d_view.h"

#include <algorithm>
#include <cmath>

namespace vislab::app {

Field2DView::Field2DView(const std::string& shaderRoot)
    : program_("field2d", shaderRoot,
               {{GL_VERTEX_SHADER, "shaders/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "shaders/field2d.frag"}}) {}

// The lines drawn on the CPU at the viewport's pixels (cell centre (i, j) at the centre of texel (i, j) of the
// field) and uploaded as the overlay texture that field2d.frag puts over the colours.
void Field2DView::drawLines(glm::vec2 gridSize) {
  const glm::vec2 toPixels = glm::vec2(viewport_.z, viewport_.w) / gridSize;
  // Both take the cells to pixels on the way.
  if (!perPointColours()) {  // one colour: counts are enough (a byte a pixel)
    const std::span<const glm::vec2> cells = lines_.segments.empty() ? lines_.borrowed : lines_.segments;
    util::countLines(cells, viewport_.z, viewport_.w, counts_, toPixels, glm::vec2(0.5f));
    linesTex_.upload(counts_.width, counts_.height, 1, GL_R8, GL_RED, GL_UNSIGNED_BYTE, counts_.counts.data());
  } else {
    util::rasterizeLines(lines_.segments, lines_.colors, lineColor_, viewport_.z, viewport_.w, overlay_, toPixels,
                         glm::vec2(0.5f));
    linesTex_.upload(overlay_.width, overlay_.height, 1, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, overlay_.rgba.data());
  }
  linesTex_.setFilter(GL_NEAREST);
}

std::string colormapProlog(const ColormapSettings& cm) {
  const auto& m = cm.mapping;
  const bool divergingActive = m.diverging && m.centerValue > m.clampMin && m.centerValue < m.clampMax;
  std::string p;
  if (m.scaling == color::Scaling::Linear && !m.diverging && !divergingActive) p += "#define COLORMAP_LINEAR 1\n";
  if (!m.distinctOutOfRange) p += "#define COLORMAP_IN_RANGE_ONLY 1\n";
  return p;
}

void setColormapUniforms(const gl::Program& p, const ColormapSettings& cm, const std::vector<color::Rgb>& table,
                         gl::Texture& tex, int unit) {
  tex.upload(static_cast<int>(table.size()), 1, 1, GL_RGB32F, GL_RGB, GL_FLOAT, table.data());
  tex.setFilter(GL_NEAREST);
  tex.bind(unit);
  const auto& m = cm.mapping;
  p.set("colormap", unit);
  p.set("numColors", static_cast<int>(table.size()));
  p.set("clampMin", m.clampMin);
  p.set("clampMax", m.clampMax);
  p.set("scaling", m.scaling == color::Scaling::Log ? 1 : 0);
  p.set("distinctOutOfRange", m.distinctOutOfRange ? 1 : 0);
  p.set("belowColor", glm::vec3(m.belowColor.r, m.belowColor.g, m.belowColor.b));
  p.set("aboveColor", glm::vec3(m.aboveColor.r, m.aboveColor.g, m.aboveColor.b));
  p.set("nanColor", glm::vec3(m.nanColor.r, m.nanColor.g, m.nanColor.b));
  p.set("diverging", m.diverging ? 1 : 0);
  p.set("centerValue", m.centerValue);
}

void Field2DView::render(const field::ScalarGrid& f, const ColormapSettings& cm, const std::vector<color::Rgb>& table,
                         int w, int h, const LicShading& lic) {
  fbo_.resize(w, h);
  fbo_.bind();
  glClearColor(0.12f, 0.12f, 0.13f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const bool lines = !lines_.segments.empty() || !lines_.borrowed.empty();
  // Rebuilt only when the prolog changes: lines of one colour come as counts, of several as colours.
  program_.setProlog(colormapProlog(cm) + (!lines               ? ""
                                           : !perPointColours() ? "#define LINE_COUNTS 1\n"
                                                                : "#define LINES 1\n"));
  if (f.empty() || !program_.valid()) {
    gl::Framebuffer::unbind();
    return;
  }
  // Square cells: fit the grid into the target keeping its aspect ratio.
  const float s = std::min(static_cast<float>(w) / f.width, static_cast<float>(h) / f.height);
  const int vw = std::max(1, static_cast<int>(s * f.width)), vh = std::max(1, static_cast<int>(s * f.height));
  viewport_ = {(w - vw) / 2, (h - vh) / 2, vw, vh};
  glViewport(viewport_.x, viewport_.y, viewport_.z, viewport_.w);
  fieldTex_.upload(f.width, f.height, 1, GL_R32F, GL_RED, GL_FLOAT, f.data.data());
  fieldTex_.setFilter(cm.linearFilter ? GL_LINEAR : GL_NEAREST);
  fieldTex_.setWrap(GL_REPEAT);
  program_.use();
  fieldTex_.bind(0);
  program_.set("field", 0);
  setColormapUniforms(program_, cm, table, cmapTex_, 1);
  setLicUniforms(program_, lic, licTex_, 2);
  if (lines) {
    drawLines(glm::vec2(f.width, f.height));
    lines_.borrowed = {};  // the caller's, for this render only
    linesTex_.bind(3);
    program_.set("lines", 3);
    program_.set("linesOrigin", glm::ivec2(viewport_.x, viewport_.y));
    program_.set("lineColor", lineColor_);
    program_.set("lineKeep", std::log2(std::max(1.0f - lineColor_.w, 1e-6f)));
  }
  glDisable(GL_DEPTH_TEST);
  pass_.draw();
  gl::Framebuffer::unbind();
}

bool Field2DView::cellAt(glm::vec2 px, int gridW, int gridH, glm::vec2& cell) const {
  if (viewport_.z <= 0 || viewport_.w <= 0) return false;
  const float fbH = static_cast<float>(fbo_.height());
  const float x = px.x - viewport_.x, yUp = (fbH - px.y) - viewport_.y;  // y up, like the grid
  if (x < 0 || yUp < 0 || x >= viewport_.z || yUp >= viewport_.w) return false;
  cell = {x / viewport_.z * gridW, yUp / viewport_.w * gridH};
  return true;
}

}  // namespace vislab::app
