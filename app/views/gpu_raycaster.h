#pragma once
#include <memory>
#include <vector>

#include "gl/framebuffer.h"
#include "gl/fullscreen_pass.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "vislab/render/raycaster.h"

namespace vislab::app {

// The GPU ray caster (shaders/raycast.frag): the volume and its gradients as 3D textures, the 1D TF as
// a 1D texture, the 2D TF widgets as uniforms; the same modes, settings and camera as the CPU core.
class GpuRaycaster {
 public:
  explicit GpuRaycaster(const std::string& shaderRoot);
  gl::Program& program() { return program_; }
  // Uploads a volume and its gradients (when they changed: pointer identity).
  void setVolume(const volume::Volume& v, const volume::GradientVolume& g);
  // Renders into the internal framebuffer (w x h); false when the program is not valid.
  bool render(const render::RenderSettings& s, const render::VolumeCamera& cam, const tf::TfTable& tf,
              const tf::TransferFunction2D& tf2d, int w, int h);
  const gl::Framebuffer& target() const { return fbo_; }
  // The last render as an image (row 0 at the top), for the CLI and the CPU/GPU comparison.
  render::Image readImage() const;

 private:
  gl::Program program_;
  gl::Texture volumeTex_{GL_TEXTURE_3D}, gradientTex_{GL_TEXTURE_3D}, tfTex_{GL_TEXTURE_1D};
  gl::Framebuffer fbo_;
  gl::FullscreenPass pass_;
  const void* uploadedVolume_ = nullptr;
  const void* uploadedGradients_ = nullptr;
  glm::ivec3 dims_{0};
  float minV_ = 0, maxV_ = 1, maxG_ = 1;
};

}  // namespace vislab::app
