#pragma once
#include <memory>
#include <string>

#include "gl/framebuffer.h"
#include "gl/fullscreen_pass.h"
#include "gl/program.h"
#include "gl/shader_watcher.h"
#include "views/view.h"

namespace vislab::app {

// Runs a ShaderToy-style mainImage(out vec4, in vec2) shader as a fullscreen pass with the ShaderToy
// inputs; the prolog (shaders/shadertoy_prolog.glsl) declares them and calls mainImage.
class ShadertoyView {
 public:
  explicit ShadertoyView(std::string shaderRoot) : root_(std::move(shaderRoot)) {}
  // Switches to another shader file (watched for hot reload); false with the error in the log on failure.
  void setFile(const std::string& path, gl::ShaderWatcher& watcher, double now);
  const std::string& file() const { return file_; }
  gl::Program* program() { return program_.get(); }
  // Renders one frame at lab time `time` into a w x h target.
  void render(int w, int h, float time, float dt, int frame, const ViewInput& in);
  const gl::Framebuffer& target() const { return fbo_; }

 private:
  std::string root_, file_;
  std::unique_ptr<gl::Program> program_;
  gl::Framebuffer fbo_;
  gl::FullscreenPass pass_;
  glm::vec4 mouse_{0.0f};
};

}  // namespace vislab::app
