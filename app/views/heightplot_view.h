#pragma once
#include <vector>

#include "gl/framebuffer.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "model/vector_lines.h"
#include "settings/state.h"
#include "views/lic_shading.h"
#include "views/view.h"
#include "vislab/heightfield/heightfield.h"
#include "vislab/isolines/export.h"

namespace vislab::app {

// What the height plot draws this frame (plain data the lab prepares).
struct HeightplotFrame {
  const field::ScalarGrid* height = nullptr;               // height field
  const field::ScalarGrid* color = nullptr;                // colour field (same size)
  float heightOffset = 0.0f;                               // subtracted before scaling (the colormap minimum)
  float heightSpan = 1.0f;                                 // the colormap range, for the height scale
  const std::vector<isolines::Level>* isolines = nullptr;  // lifted onto the surface when given
  const field::ScalarGrid* isolineField = nullptr;         // the field the isolines follow
  bool isolinesByValue = false;                            // colour them through the colormap
  color::Rgb isolineColor{1, 1, 1};
  LicShading lic;                        // the velocity's LIC over the surface's colours, when active
  const VectorLines* vectors = nullptr;  // streamlines, trails and glyphs, lifted onto the surface
};

// The 3D height plot (shaders/heightplot.vert, .frag): vertex data updated in place every step.
class HeightplotView : public LabView {
 public:
  explicit HeightplotView(const std::string& shaderRoot);
  ~HeightplotView();
  // The surface's program (a variant per colour mode) and the one for wireframe and lines (SOLID).
  gl::Program& program() { return program_; }
  SidePicture picture() override { return {fbo_.colorTexture(), true}; }
  std::vector<gl::Program*> programs() override { return {&program_, &lineProgram_}; }
  // Mouse: left drag rotates, right drag pans, wheel zooms (only when the view is hovered).
  void handleInput(const ViewInput& in, HeightplotSettings& s, int viewHeight) const;
  void render(const HeightplotFrame& f, const HeightplotSettings& s, const ColormapSettings& cm,
              const std::vector<color::Rgb>& table, int w, int h);
  const gl::Framebuffer& target() const { return fbo_; }
  // The grid point (column, row, fractional) under a view pixel (origin top-left) in the last frame.
  bool pick(glm::vec2 px, glm::vec2& cell) const;
  // Where a grid point of the surface appears in the view (origin top-left); false behind the camera.
  bool project(glm::vec2 cell, glm::vec2& px) const;

 private:
  void uploadMesh(const HeightplotFrame& f, float scale);
  void liftVectors(const VectorLines& v, float scale);
  void drawLines(const HeightplotFrame& f, const HeightplotSettings& s);
  void setUniforms(const gl::Program& p, const HeightplotSettings& s, const ColormapSettings& cm,
                   const std::vector<color::Rgb>& table, const glm::mat4& model, const glm::mat4& vp);
  gl::Program program_, lineProgram_;
  gl::Texture cmapTex_{GL_TEXTURE_1D};
  gl::Texture licTex_{GL_TEXTURE_2D};
  gl::Framebuffer fbo_{GL_RGBA8, GL_NEAREST};  // shown at its own size
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0, lineVao_ = 0, lineVbo_ = 0;
  int meshW_ = 0, meshH_ = 0;
  size_t indexCount_ = 0, vboCapacity_ = 0, lineCapacity_ = 0, lineCount_ = 0;
  // The line buffer holds the isolines' segments, then the vector panels' segments, then their triangles.
  size_t isolineCount_ = 0, vectorSegmentCount_ = 0;
  std::vector<glm::vec4> lineColors_;  // a colour per vertex of the line buffer (the isolines' unused)
  GLuint lineColorVbo_ = 0;
  size_t lineColorCapacity_ = 0;
  std::vector<heightfield::Vertex> vertices_, lineVertices_, padded_;  // padded_: rows at the upload's stride
  field::ScalarGrid shifted_;
  glm::mat4 modelViewProjection_{1.0f};  // of the last frame, for picking
  float scale_ = 1.0f;
  glm::ivec2 size_{1};
};

}  // namespace vislab::app
