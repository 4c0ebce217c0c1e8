#pragma once
#include <string>

#include "gl/framebuffer.h"
#include "gl/fullscreen_pass.h"
#include "gl/program.h"
#include "settings/state.h"
#include "views/view.h"

namespace vislab::app {

// Composes A and B into one picture (shaders/compare.frag): side by side (each side rendered at half the
// width), a wipe at a given position, the difference |A - B| x gain, or A and B in turn (flicker).
class CompareView {
 public:
  explicit CompareView(const std::string& shaderRoot);
  gl::Program& program() { return program_; }
  // Renders the composition into the internal framebuffer of size w x h.
  // `time` (seconds on the lab clock) picks the side flicker shows: B in the second half of each period.
  void render(const SidePicture& a, const SidePicture& b, const CompareSettings& c, double time, int w, int h);
  static bool flickerShowsB(const CompareSettings& c, double time);
  const gl::Framebuffer& target() const { return fbo_; }
  // The size each side renders at for a view of w x h.
  static glm::ivec2 sideSize(CompareLayout layout, int w, int h);

 private:
  gl::Program program_;
  gl::Framebuffer fbo_{GL_RGBA8, GL_NEAREST};  // shown at its own size
  gl::FullscreenPass pass_;
};

}  // namespace vislab::app
