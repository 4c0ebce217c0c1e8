#pragma once
#include "gl/gl.h"

namespace vislab::gl {

// Draws one triangle that covers the viewport; the vertex shader makes the corners from gl_VertexID,
// so no vertex buffer is needed (an empty VAO is still required by the core profile).
class FullscreenPass {
 public:
  FullscreenPass() { glGenVertexArrays(1, &vao_); }
  ~FullscreenPass() { glDeleteVertexArrays(1, &vao_); }
  FullscreenPass(const FullscreenPass&) = delete;
  FullscreenPass& operator=(const FullscreenPass&) = delete;
  void draw() const {
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
  }

 private:
  GLuint vao_ = 0;
};

}  // namespace vislab::gl
