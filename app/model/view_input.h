#pragma once
#include <glm/glm.hpp>

namespace vislab::app {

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
  bool playing = false;        // a series or keyframes play: the view changes every frame without the mouse
};

}  // namespace vislab::app
