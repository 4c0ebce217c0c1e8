#pragma once
#include <optional>
#include <vector>

#include "gl/framebuffer.h"
#include "gl/fullscreen_pass.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "model/vector_lines.h"
#include "settings/state.h"
#include "views/lic_shading.h"
#include "views/view.h"
#include "vislab/field/grid2d.h"
#include "vislab/util/line_raster.h"

namespace vislab::app {

// The 2D field view: the processed scalar field drawn as a texture through the colormap (shaders/field2d.frag).
class Field2DView : public LabView {
 public:
  explicit Field2DView(const std::string& shaderRoot);
  gl::Program& program() { return program_; }
  // The framebuffer's picture, drawn first where the last render drew into the window only.
  SidePicture picture() override;
  std::vector<gl::Program*> programs() override { return {&program_}; }
  // Segments (pairs of points, in cells) that the next render draws over the field, one pixel wide: drawn on the
  // CPU (util::countLines / rasterizeLines, thousands of streamlines in a few milliseconds where a software
  // OpenGL's lines take tens) and put over the colours by field2d.frag. colors: one per point, or empty for white
  // at 0.8 everywhere. The caller fills them in place, so their buffers are kept between frames (borrowed lines
  // count for the next render only); triangles are not drawn here.
  VectorLines& lines() { return lines_; }
  // Draws the field into the view's framebuffer of size w x h (aspect kept, grey margins); where the shell draws the
  // picture straight into the window (drawIntoWindowAt), it only uploads and sets what that draw needs.
  void render(const field::ScalarGrid& f, const ColormapSettings& cm, const std::vector<color::Rgb>& table, int w,
              int h, const LicShading& lic = {});
  // From the next render on: the picture goes straight into the window at rect (x, y from the window's bottom-left,
  // the render's w x h), drawn by drawIntoWindow from the window's draw list; nullopt: into the framebuffer, which
  // the window copies. A software OpenGL pays a millisecond or two a frame for that copy of the whole picture.
  void drawIntoWindowAt(std::optional<glm::ivec4> rect) { windowRect_ = rect; }
  // Draws the last render's picture at the rect into the bound (window's) framebuffer, inside clip (x, y from the
  // bottom-left, w, h); GL state is the caller's to restore (ImGui's ImDrawCallback_ResetRenderState).
  void drawIntoWindow(glm::ivec4 clip);
  const gl::Framebuffer& target() const { return fbo_; }
  // Where the field sits in the framebuffer: x, y (bottom-left origin), w, h in pixels.
  glm::ivec4 viewport() const { return viewport_; }
  // The grid cell under a view pixel (origin top-left), or false when outside the field.
  bool cellAt(glm::vec2 px, int gridW, int gridH, glm::vec2& cell) const;

 private:
  void drawLines(glm::vec2 gridSize);
  void drawPass(glm::ivec2 origin);  // the field at the viewport's size, its lower-left at origin
  void drawFramebuffer();
  bool perPointColours() const { return !lines_.segments.empty() && lines_.colors.size() == lines_.segments.size(); }
  gl::Program program_;
  VectorLines lines_;
  util::LineOverlay overlay_;
  util::LineCounts counts_;
  gl::Texture linesTex_{GL_TEXTURE_2D};
  glm::vec4 lineColor_{1.0f, 1.0f, 1.0f, 0.8f};
  gl::Texture fieldTex_{GL_TEXTURE_2D};
  gl::Texture cmapTex_{GL_TEXTURE_1D};
  gl::Texture licTex_{GL_TEXTURE_2D};
  gl::Framebuffer fbo_{GL_RGBA8, GL_NEAREST};  // shown at its own size
  gl::FullscreenPass pass_;
  glm::ivec4 viewport_{0};  // x, y (bottom-left), w, h of the field inside the framebuffer
  std::optional<glm::ivec4> windowRect_;
  bool prepared_ = false;  // the last render left a field to draw (textures uploaded, uniforms set)
  bool hasLines_ = false;  // ... with lines over it
  bool drawn_ = false;     // the framebuffer holds the last render's picture
};

// The prolog that specialises shaders/lib/colormap.glsl for these settings ("#define COLORMAP_LINEAR" for
// linear scaling without a diverging centre, "#define COLORMAP_IN_RANGE_ONLY" without own colours outside
// the range). Programs set it before drawing.
std::string colormapProlog(const ColormapSettings& cm);
// Sets the uniforms of shaders/lib/colormap.glsl and binds the colormap table to texture unit `unit`.
void setColormapUniforms(const gl::Program& p, const ColormapSettings& cm, const std::vector<color::Rgb>& table,
                         gl::Texture& tex, int unit);

}  // namespace vislab::app
