#include "cli/hidden_context.h"

#include "gl/gl.h"
// clang-format off
#include <GLFW/glfw3.h>
// clang-format on

#include "vislab/util/error.h"

namespace vislab::cli {

HiddenContext::HiddenContext(const char* what) {
  if (!glfwInit()) throw Error(what, "no OpenGL context (no display: run under xvfb-run or set DISPLAY)");
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
  window_ = glfwCreateWindow(64, 64, "vislab", nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw Error(what, "cannot create an OpenGL 3.3 core context");
  }
  glfwMakeContextCurrent(window_);
  if (!gladLoadGL(glfwGetProcAddress)) throw Error(what, "cannot load OpenGL functions");
}

HiddenContext::~HiddenContext() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

}  // namespace vislab::cli
