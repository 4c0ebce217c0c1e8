#pragma once
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl.h"

namespace vislab::gl {
class Program;
}

namespace vislab::app {

// A view's last picture: a texture and whether its row 0 is the bottom (GL's convention) or the top.
struct SidePicture {
  GLuint texture = 0;
  bool bottomUp = true;
};

// What the shell needs of every view of the main area (the view registry makes one per side): its picture and
// the programs the shader watcher rebuilds when their files change.
class LabView {
 public:
  virtual ~LabView() = default;
  // The view's last picture (a view may draw it into its texture only when asked: non-const).
  virtual SidePicture picture() = 0;
  // A view that watches its own program variants (the GPU ray caster's) returns none.
  virtual std::vector<gl::Program*> programs() { return {}; }
};

// Mouse state over a view, in view pixels (origin top-left), as the lab hands it to views.
struct ViewInput {
  bool hovered = false;        // the cursor is over the view image (and ImGui does not want it elsewhere)
  glm::vec2 mouse{0.0f};       // cursor position in view pixels, origin top-left
  glm::vec2 mouseDelta{0.0f};  // motion since the last frame
  bool leftDown = false;       // left button held
  bool leftClicked = false;    // left button went down this frame
  bool rightDown = false;      // right button held
  float wheel = 0.0f;          // wheel steps this frame
  bool ctrl = false;           // Ctrl held (the ray inspector follows the cursor)
  bool shift = false;          // Shift held (the 2D view's seeds are placed instead of stirring)
};

}  // namespace vislab::app
