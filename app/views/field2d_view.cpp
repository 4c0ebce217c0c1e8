#include "views/field2d_view.h"

#include <algorithm>
#include <cmath>

namespace vislab::app {

namespace {
constexpr glm::vec3 kMargin{0.12f, 0.12f, 0.13f};  // beside a field whose aspect is not the view's
}  // namespace

Field2DView::Field2DView(const std::string& shaderRoot)
    : program_("field2d", shaderRoot,
               {{GL_VERTEX_SHADER, "shaders/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "shaders/field2d.frag"}}) {}

// The lines drawn on the CPU at the viewport's pixels (cell centre (i, j) at the centre of texel (i, j) of the
// field) and uploaded as the overlay texture that field2d.frag puts over the colours.
void Field2DView::drawLines(glm::vec2 gridSize) {
  const glm::vec2 toPixels = glm::vec2(viewport_.z, viewport_.w) / gridSize;
  // Both take the cells to pixels on the way.
  if (!perPointColours()) {  // one colour: counts are enough (a byte a pixel)
    util::countLines(lines_.points(), viewport_.z, viewport_.w, counts_, toPixels, glm::vec2(0.5f));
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
  prepared_ = drawn_ = false;
  hasLines_ = !lines_.points().empty();
  // Rebuilt only when the prolog changes: lines of one colour come as counts, of several as colours.
  program_.setProlog(colormapProlog(cm) + (!hasLines_           ? ""
                                           : !perPointColours() ? "#define LINE_COUNTS 1\n"
                                                                : "#define LINES 1\n"));
  if (!f.empty() && program_.valid()) {
    // Square cells: fit the grid into the target keeping its aspect ratio.
    const float s = std::min(static_cast<float>(w) / f.width, static_cast<float>(h) / f.height);
    const int vw = std::max(1, static_cast<int>(s * f.width)), vh = std::max(1, static_cast<int>(s * f.height));
    viewport_ = {(w - vw) / 2, (h - vh) / 2, vw, vh};
    fieldTex_.upload(f.width, f.height, 1, GL_R32F, GL_RED, GL_FLOAT, f.data.data());
    fieldTex_.setFilter(cm.linearFilter ? GL_LINEAR : GL_NEAREST);
    fieldTex_.setWrap(GL_REPEAT);
    program_.use();
    program_.set("field", 0);
    setColormapUniforms(program_, cm, table, cmapTex_, 1);
    setLicUniforms(program_, lic, licTex_, 2);
    if (hasLines_) {
      drawLines(glm::vec2(f.width, f.height));
      program_.set("lines", 3);
      program_.set("lineColor", lineColor_);
      program_.set("lineKeep", std::log2(std::max(1.0f - lineColor_.w, 1e-6f)));
    }
    prepared_ = true;
  }
  lines_.borrowed = {};  // the caller's, for this render only
  if (!windowRect_) drawFramebuffer();
}

void Field2DView::drawPass(glm::ivec2 origin) {
  glViewport(origin.x, origin.y, viewport_.z, viewport_.w);
  program_.use();
  fieldTex_.bind(0);
  cmapTex_.bind(1);
  licTex_.bind(2);
  if (hasLines_) {
    linesTex_.bind(3);
    program_.set("linesOrigin", origin);  // field2d.frag reads the lines at gl_FragCoord - origin
  }
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  pass_.draw();
}

void Field2DView::drawFramebuffer() {
  fbo_.bind();
  glDisable(GL_SCISSOR_TEST);  // drawn on demand too, after whatever the window's drawing left
  glClearColor(kMargin.x, kMargin.y, kMargin.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (prepared_) drawPass({viewport_.x, viewport_.y});
  gl::Framebuffer::unbind();
  drawn_ = true;
}

SidePicture Field2DView::picture() {
  if (!drawn_) drawFramebuffer();
  return {fbo_.colorTexture(), true};
}

void Field2DView::drawIntoWindow(glm::ivec4 clip) {
  if (!windowRect_) return;
  const glm::ivec4 r = *windowRect_;
  const glm::ivec2 c0(clip.x, clip.y), c1(clip.x + clip.z, clip.y + clip.w);
  // Everything inside the clip (the window's inner rect, as ImGui clips the copied picture): the margins beside the
  // field (all of the rect without one) as scissored clears, then the field.
  glEnable(GL_SCISSOR_TEST);
  glClearColor(kMargin.x, kMargin.y, kMargin.z, 1.0f);
  auto clear = [&](int x0, int y0, int x1, int y1) {
    x0 = std::max(x0, c0.x), y0 = std::max(y0, c0.y), x1 = std::min(x1, c1.x), y1 = std::min(y1, c1.y);
    if (x1 <= x0 || y1 <= y0) return;
    glScissor(x0, y0, x1 - x0, y1 - y0);
    glClear(GL_COLOR_BUFFER_BIT);
  };
  if (!prepared_) {
    clear(r.x, r.y, r.x + r.z, r.y + r.w);
    return;
  }
  const glm::ivec4 v(r.x + viewport_.x, r.y + viewport_.y, viewport_.z, viewport_.w);
  clear(r.x, r.y, v.x, r.y + r.w);              // left
  clear(v.x + v.z, r.y, r.x + r.z, r.y + r.w);  // right
  clear(v.x, r.y, v.x + v.z, v.y);              // below
  clear(v.x, v.y + v.w, v.x + v.z, r.y + r.w);  // above
  glScissor(c0.x, c0.y, std::max(0, clip.z), std::max(0, clip.w));
  drawPass({v.x, v.y});
  glActiveTexture(GL_TEXTURE0);  // ImGui's reset does not set it: its textures go to unit 0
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
