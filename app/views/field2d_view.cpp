#include "views/field2d_view.h"

#include <algorithm>

namespace vislab::app {

Field2DView::Field2DView(const std::string& shaderRoot)
    : program_("field2d", shaderRoot,
               {{GL_VERTEX_SHADER, "shaders/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "shaders/field2d.frag"}}),
      lineProgram_("field_lines", shaderRoot,
                   {{GL_VERTEX_SHADER, "shaders/field_lines.vert"}, {GL_FRAGMENT_SHADER, "shaders/field_lines.frag"}}) {
  glGenVertexArrays(1, &lineVao_);
  glGenBuffers(1, &lineVbo_);
  glGenBuffers(1, &colorVbo_);
  glBindVertexArray(lineVao_);
  glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, colorVbo_);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);  // enabled while colours are given
  glBindVertexArray(0);
}

Field2DView::~Field2DView() {
  glDeleteBuffers(1, &lineVbo_);
  glDeleteBuffers(1, &colorVbo_);
  glDeleteVertexArrays(1, &lineVao_);
}

void Field2DView::setLines(std::vector<glm::vec2> segments, glm::vec4 color, std::vector<glm::vec4> colors) {
  lines_ = std::move(segments);
  lineColor_ = color;
  lineColors_ = colors.size() == lines_.size() ? std::move(colors) : std::vector<glm::vec4>{};
}

void Field2DView::drawLines(glm::vec2 gridSize) {
  if (lines_.empty() || !lineProgram_.valid()) return;
  glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines_.size() * sizeof(glm::vec2)), lines_.data(),
               GL_STREAM_DRAW);
  glBindVertexArray(lineVao_);
  if (lineColors_.empty()) {
    glDisableVertexAttribArray(1);
    glVertexAttrib4f(1, lineColor_.x, lineColor_.y, lineColor_.z, lineColor_.w);  // one colour for every point
  } else {
    glBindBuffer(GL_ARRAY_BUFFER, colorVbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lineColors_.size() * sizeof(glm::vec4)), lineColors_.data(),
                 GL_STREAM_DRAW);
    glEnableVertexAttribArray(1);
  }
  lineProgram_.use();
  lineProgram_.set("gridSize", gridSize);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glLineWidth(1.0f);  // wider lines are not forward-compatible OpenGL: the overlay draws those
  glBindVertexArray(lineVao_);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines_.size()));
  glBindVertexArray(0);
  glDisable(GL_BLEND);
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
  program_.setProlog(colormapProlog(cm));  // rebuilds only when it changes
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
  glDisable(GL_DEPTH_TEST);
  pass_.draw();
  drawLines(glm::vec2(f.width, f.height));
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
