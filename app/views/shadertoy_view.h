#pragma once
#include <memory>
#include <string>

#include "gl/framebuffer.h"
#include "gl/fullscreen_pass.h"
#include "gl/program.h"
#include "gl/shader_watcher.h"
#include "views/view.h"
#include "vislab/glsl/annotations.h"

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
  // Renders one frame at lab time `time` into a w x h target, with the annotated uniforms' values.
  void render(int w, int h, float time, float dt, int frame, const ViewInput& in,
              const std::map<std::string, std::vector<float>>& uniforms);
  // Applies @toggle switches (rebuilds the program when they changed).
  void setToggles(const std::map<std::string, bool>& toggles) {
    if (program_) program_->setToggles(toggles);
  }
  // The annotations of the current shader (re-read whenever the program was rebuilt).
  const std::vector<glsl::Annotation>& annotations();
  // RGBA (0..255) of the pixel under the cursor in the last frame, when the cursor is over the view.
  bool inspect(glm::vec2 px, glm::vec4& rgba) const;
  // The source the compiler gets (the lab's prolog, the shader, its includes), for "show generated source".
  std::string generatedSource() const;
  const gl::Framebuffer& target() const { return fbo_; }

 private:
  std::string root_, file_;
  std::unique_ptr<gl::Program> program_;
  gl::Framebuffer fbo_;
  gl::FullscreenPass pass_;
  glm::vec4 mouse_{0.0f};
  std::vector<glsl::Annotation> annotations_;
  size_t annotatedHash_ = 0;
};

}  // namespace vislab::app
