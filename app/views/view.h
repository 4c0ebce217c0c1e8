#pragma once
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl.h"
#include "model/view_input.h"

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

}  // namespace vislab::app
