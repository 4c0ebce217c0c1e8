#pragma once
// An OpenGL 3.3 core context for the headless subcommands that need one (render --backend gpu, shadertoy-check).
struct GLFWwindow;

namespace vislab::cli {

// A hidden 64 x 64 window, only for its context; vislab::Error(what, why) when there is no display or no 3.3 core.
class HiddenContext {
 public:
  explicit HiddenContext(const char* what);
  ~HiddenContext();
  HiddenContext(const HiddenContext&) = delete;
  HiddenContext& operator=(const HiddenContext&) = delete;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace vislab::cli
