#include "views/heightplot_view.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "views/field2d_view.h"

namespace vislab::app {

namespace {
void setupLayout() {
  using V = heightfield::Vertex;
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(V), reinterpret_cast<void*>(offsetof(V, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(V), reinterpret_cast<void*>(offsetof(V, nx)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(V), reinterpret_cast<void*>(offsetof(V, value)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, sizeof(V), reinterpret_cast<void*>(offsetof(V, dx)));
}

// Uploads into a buffer, growing it only when needed (the data is updated in place otherwise).
void uploadInPlace(GLuint buffer, size_t& capacity, const void* data, size_t bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  if (bytes > capacity) {
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_DYNAMIC_DRAW);
    capacity = bytes;
  } else if (bytes > 0) {
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
  }
}
}  // namespace

HeightplotView::HeightplotView(const std::string& shaderRoot)
    : program_("heightplot", shaderRoot,
               {{GL_VERTEX_SHADER, "shaders/heightplot.vert"}, {GL_FRAGMENT_SHADER, "shaders/heightplot.frag"}}),
      lineProgram_("heightplot lines", shaderRoot,
                   {{GL_VERTEX_SHADER, "shaders/heightplot.vert"}, {GL_FRAGMENT_SHADER, "shaders/heightplot.frag"}}) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  setupLayout();
  glGenVertexArrays(1, &lineVao_);
  glGenBuffers(1, &lineVbo_);
  glGenBuffers(1, &lineColorVbo_);
  glBindVertexArray(lineVao_);
  glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
  setupLayout();
  glBindBuffer(GL_ARRAY_BUFFER, lineColorVbo_);
  glEnableVertexAttribArray(4);
  glVertexAttribPointer(4, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
  glBindVertexArray(0);
}

HeightplotView::~HeightplotView() {
  glDeleteVertexArrays(1, &vao_);
  glDeleteVertexArrays(1, &lineVao_);
  glDeleteBuffers(1, &vbo_);
  glDeleteBuffers(1, &ebo_);
  glDeleteBuffers(1, &lineVbo_);
  glDeleteBuffers(1, &lineColorVbo_);
}

void HeightplotView::handleInput(const ViewInput& in, HeightplotSettings& s, int viewHeight) const {
  if (!in.hovered) return;
  if (in.leftDown) s.camera.rotate(in.mouseDelta.x, in.mouseDelta.y);
  if (in.rightDown) s.camera.pan(in.mouseDelta.x, in.mouseDelta.y, static_cast<float>(viewHeight));
  if (in.wheel != 0.0f) s.camera.zoom(in.wheel);
}

void HeightplotView::uploadMesh(const HeightplotFrame& f, float scale) {
  const field::ScalarGrid& h = *f.height;
  // Height relative to the colormap minimum, so the plot starts at z = 0 whatever the range.
  shifted_.width = h.width;
  shifted_.height = h.height;
  shifted_.data.resize(h.size());
  for (size_t i = 0; i < h.size(); ++i) shifted_.data[i] = h.data[i] - f.heightOffset;
  heightfield::buildVertices(shifted_, f.color ? *f.color : h, scale, vertices_);
  if (f.color == nullptr || f.color == f.height)
    for (size_t i = 0; i < h.size(); ++i) vertices_[i].value = h.data[i];
  // Rows `stride` vertices apart and cells in bands (gridIndicesBanded): llvmpipe's vertex cache then reuses
  // most vertices instead of shading each up to six times (rows 256 apart met in it).
  constexpr int kBand = 16;
  const int stride = heightfield::cacheFriendlyStride(h.width, kBand);
  const heightfield::Vertex* upload = vertices_.data();
  if (stride != h.width) {
    padded_.resize(static_cast<size_t>(stride) * h.height);
    for (int y = 0; y < h.height; ++y)
      std::copy_n(vertices_.begin() + static_cast<std::ptrdiff_t>(y) * h.width, h.width,
                  padded_.begin() + static_cast<std::ptrdiff_t>(y) * stride);
    upload = padded_.data();
  }
  const size_t uploadCount = static_cast<size_t>(stride) * h.height;
  glBindVertexArray(vao_);
  uploadInPlace(vbo_, vboCapacity_, upload, uploadCount * sizeof(heightfield::Vertex));
  if (h.width != meshW_ || h.height != meshH_) {
    const auto idx = heightfield::gridIndicesBanded(h.width, h.height, stride, kBand);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(unsigned)), idx.data(),
                 GL_STATIC_DRAW);
    indexCount_ = idx.size();
    meshW_ = h.width;
    meshH_ = h.height;
  }
  // Isolines lifted onto the surface: z = scale * (height at the point - offset).
  lineVertices_.clear();
  if (f.isolines && f.isolineField) {
    const float maxX = static_cast<float>(h.width - 1), maxY = static_cast<float>(h.height - 1);
    for (const auto& level : *f.isolines)
      for (const auto& sg : level.segments) {
        if (sg.x0 > maxX || sg.x1 > maxX || sg.y0 > maxY || sg.y1 > maxY) continue;  // wrap cells: off the mesh
        for (auto [x, y] : {std::pair{sg.x0, sg.y0}, std::pair{sg.x1, sg.y1}}) {
          const float z = scale * (heightfield::bilinear(h, x, y) - f.heightOffset);
          lineVertices_.push_back({x, y, z, 0, 0, 1, level.value, 0, 0});
        }
      }
  }
  isolineCount_ = lineVertices_.size();
  lineColors_.assign(isolineCount_, glm::vec4(0.0f));
  vectorSegmentCount_ = 0;
  if (f.vectors) liftVectors(*f.vectors, scale);
  glBindVertexArray(lineVao_);
  uploadInPlace(lineVbo_, lineCapacity_, lineVertices_.data(), lineVertices_.size() * sizeof(heightfield::Vertex));
  uploadInPlace(lineColorVbo_, lineColorCapacity_, lineColors_.data(), lineColors_.size() * sizeof(glm::vec4));
  lineCount_ = lineVertices_.size();
  glBindVertexArray(0);
}

// The vector panels' segments and triangles lifted onto the surface: z = scale * (height at the point - offset),
// segments cut into pieces of at most half a cell so they follow the surface between its vertices; pieces and
// triangles with a point off the mesh (the last column's and row's wrap cells) are left out.
void HeightplotView::liftVectors(const VectorLines& v, float scale) {
  const float maxX = static_cast<float>(shifted_.width - 1), maxY = static_cast<float>(shifted_.height - 1);
  const auto onMesh = [&](glm::vec2 p) { return p.x >= 0.0f && p.y >= 0.0f && p.x <= maxX && p.y <= maxY; };
  const auto lift = [&](glm::vec2 p, glm::vec4 c) {
    lineVertices_.push_back({p.x, p.y, scale * heightfield::bilinear(shifted_, p.x, p.y), 0, 0, 1, 0, 0, 0});
    lineColors_.push_back(c);
  };
  const glm::vec4 white(1.0f);
  for (size_t k = 0; k + 1 < v.segments.size(); k += 2) {
    const glm::vec2 a = v.segments[k], b = v.segments[k + 1];
    const glm::vec4 ca = k < v.colors.size() ? v.colors[k] : white,
                    cb = k + 1 < v.colors.size() ? v.colors[k + 1] : white;
    const int pieces = std::clamp(static_cast<int>(std::ceil(2.0f * glm::length(b - a))), 1, 64);
    for (int i = 0; i < pieces; ++i) {
      const float t0 = static_cast<float>(i) / pieces, t1 = static_cast<float>(i + 1) / pieces;
      const glm::vec2 p0 = glm::mix(a, b, t0), p1 = glm::mix(a, b, t1);
      if (!onMesh(p0) || !onMesh(p1)) continue;
      lift(p0, glm::mix(ca, cb, t0));
      lift(p1, glm::mix(ca, cb, t1));
    }
  }
  vectorSegmentCount_ = lineVertices_.size() - isolineCount_;
  for (size_t k = 0; k + 2 < v.triangles.size(); k += 3) {
    if (!onMesh(v.triangles[k]) || !onMesh(v.triangles[k + 1]) || !onMesh(v.triangles[k + 2])) continue;
    for (size_t i = k; i < k + 3; ++i) lift(v.triangles[i], i < v.triangleColors.size() ? v.triangleColors[i] : white);
  }
}

void HeightplotView::render(const HeightplotFrame& f, const HeightplotSettings& s, const ColormapSettings& cm,
                            const std::vector<color::Rgb>& table, int w, int h) {
  fbo_.resize(w, h);
  fbo_.bind();
  glClearColor(0.12f, 0.12f, 0.13f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // Rebuilt only when the prolog changes.
  const std::string variant = "#define COLOR_MODE " + std::to_string(std::clamp(s.colorMode, 0, 2)) + "\n" +
                              (s.shading ? "#define GOURAUD 1\n" : "") + (f.lic.active() ? "#define LIC 1\n" : "");
  program_.setProlog(colormapProlog(cm) + variant, variant);
  lineProgram_.setProlog(colormapProlog(cm) + "#define SOLID 1\n", "#define SOLID 1\n");  // both stages: colours
  if (!f.height || f.height->width < 2 || f.height->height < 2 || !program_.valid()) {
    gl::Framebuffer::unbind();
    return;
  }
  const int gw = f.height->width, gh = f.height->height;
  // Grid units -> world: centred, the plot 1 unit wide; z scaled so the colormap range is heightScale wide.
  const float scale = s.heightScale * static_cast<float>(gw) / std::max(f.heightSpan, 1e-6f);
  uploadMesh(f, scale);
  const float inv = 1.0f / static_cast<float>(gw);
  const glm::mat4 model = glm::scale(glm::mat4(1.0f), glm::vec3(inv)) *
                          glm::translate(glm::mat4(1.0f), glm::vec3(-(gw - 1) / 2.0f, -(gh - 1) / 2.0f, 0.0f));
  const glm::mat4 vp = s.camera.projection(static_cast<float>(w) / static_cast<float>(h)) * s.camera.view();
  modelViewProjection_ = vp * model;
  scale_ = scale;
  size_ = {w, h};
  glEnable(GL_DEPTH_TEST);
  program_.use();
  setUniforms(program_, s, cm, table, model, vp);
  program_.set("shading", s.shading ? 1 : 0);
  setLicUniforms(program_, f.lic, licTex_, 1);
  glBindVertexArray(vao_);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);  // lines drawn over the surface win the depth test
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indexCount_), GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);
  if ((s.wireframe || lineCount_ > 0) && lineProgram_.valid()) {
    lineProgram_.use();
    setUniforms(lineProgram_, s, cm, table, model, vp);
    drawLines(f, s);
  }
  glBindVertexArray(0);
  glDisable(GL_DEPTH_TEST);
  gl::Framebuffer::unbind();
}

// The wireframe, the isolines (their colour or the colormap's) and the vector panels' lines and glyphs (their
// points' colours, blended: trails fade), over the surface; the line program is in use.
void HeightplotView::drawLines(const HeightplotFrame& f, const HeightplotSettings& s) {
  lineProgram_.set("shading", 0);
  lineProgram_.set("pointColors", 0);
  if (s.wireframe) {
    lineProgram_.set("solidColor", glm::vec4(0.05f, 0.05f, 0.05f, 1.0f));
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indexCount_), GL_UNSIGNED_INT, nullptr);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
  glBindVertexArray(lineVao_);
  if (isolineCount_ > 0) {  // isolines: their own colour, or the colormap's (solidColor.a = 0)
    lineProgram_.set("solidColor", f.isolinesByValue
                                       ? glm::vec4(0.0f)
                                       : glm::vec4(f.isolineColor.r, f.isolineColor.g, f.isolineColor.b, 1.0f));
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(isolineCount_));
  }
  if (lineCount_ == isolineCount_) return;
  lineProgram_.set("pointColors", 1);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDrawArrays(GL_LINES, static_cast<GLint>(isolineCount_), static_cast<GLsizei>(vectorSegmentCount_));
  const size_t triangles = isolineCount_ + vectorSegmentCount_;
  if (lineCount_ > triangles) {  // glyph heads, lifted a little so the surface between their corners stays below
    lineProgram_.set("zOffset", 0.01f * s.heightScale * static_cast<float>(shifted_.width));
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(triangles), static_cast<GLsizei>(lineCount_ - triangles));
    lineProgram_.set("zOffset", 0.0f);
  }
  glDisable(GL_BLEND);
}

void HeightplotView::setUniforms(const gl::Program& p, const HeightplotSettings& s, const ColormapSettings& cm,
                                 const std::vector<color::Rgb>& table, const glm::mat4& model, const glm::mat4& vp) {
  p.set("model", model);
  p.set("viewProjection", vp);
  p.set("material", glm::vec4(s.material[0], s.material[1], s.material[2], s.material[3]));
  p.set("lightPosition", glm::vec3(s.light[0], s.light[1], s.light[2]) / 500.0f);
  p.set("eyePosition", s.camera.eye());
  p.set("gradientScale", s.gradientScale);
  p.set("zOffset", 0.0f);
  setColormapUniforms(p, cm, table, cmapTex_, 0);
  p.set("solidColor", glm::vec4(0.0f));
}

bool HeightplotView::pick(glm::vec2 px, glm::vec2& cell) const {
  if (shifted_.width < 2 || size_.x <= 0 || size_.y <= 0) return false;
  const glm::mat4 inv = glm::inverse(modelViewProjection_);
  const glm::vec2 ndc(2.0f * (px.x + 0.5f) / size_.x - 1.0f, 1.0f - 2.0f * (px.y + 0.5f) / size_.y);
  const glm::vec4 nearP = inv * glm::vec4(ndc, -1.0f, 1.0f), farP = inv * glm::vec4(ndc, 1.0f, 1.0f);
  if (nearP.w == 0.0f || farP.w == 0.0f) return false;
  const glm::vec3 a = glm::vec3(nearP) / nearP.w, b = glm::vec3(farP) / farP.w;  // grid units
  glm::vec3 hit;
  if (!heightfield::intersectSurface(shifted_, scale_, a, b - a, hit)) return false;
  cell = {hit.x, hit.y};
  return true;
}

bool HeightplotView::project(glm::vec2 cell, glm::vec2& px) const {
  if (shifted_.width < 2) return false;
  const float z = scale_ * heightfield::bilinear(shifted_, cell.x, cell.y);
  const glm::vec4 c = modelViewProjection_ * glm::vec4(cell.x, cell.y, z, 1.0f);
  if (c.w <= 0.0f) return false;
  px = {(0.5f * c.x / c.w + 0.5f) * size_.x, (0.5f - 0.5f * c.y / c.w) * size_.y};
  return true;
}

}  // namespace vislab::app
