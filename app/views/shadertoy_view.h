#pragma once
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gl/cube_target.h"
#include "gl/framebuffer.h"
#include "gl/fullscreen_pass.h"
#include "gl/program.h"
#include "gl/shader_watcher.h"
#include "gl/texture.h"
#include "model/shadertoy_frame.h"
#include "settings/state.h"
#include "video/video_reader.h"
#include "views/view.h"
#include "vislab/audio/music_texture.h"
#include "vislab/glsl/annotations.h"
#include "vislab/render/settings.h"
#include "vislab/volume/volume.h"

namespace vislab::app {

// The lab's data a ShaderToy channel can read.
struct ChannelInputs {
  const std::vector<color::Rgb>* colormap = nullptr;  // the current colormap (a 256 x 1 texture)
  const field::ScalarGrid* field = nullptr;           // the shown 2D field (R32F, row 0 = y 0 at the bottom)
  float fieldMin = 0.0f, fieldMax = 1.0f;             // mapped to 0..1 (the colormap's clamp range)
  const volume::Volume* volume = nullptr;             // the loaded volume (a 3D texture, values mapped to 0..1)
  const render::RenderSettings* render = nullptr;     // the side's render settings (@setting uniforms)
  const uint8_t* keyboard = nullptr;                  // ShaderToy's 256 x 3 keyboard texels (glsl/keyboard.h)
};

// Runs a ShaderToy-style mainImage(out vec4, in vec2) shader as a fullscreen pass with the ShaderToy
// inputs; the prolog (shaders/shadertoy_prolog.glsl) declares them and calls mainImage.
class ShadertoyView : public LabView {
 public:
  explicit ShadertoyView(std::string shaderRoot);
  ~ShadertoyView();
  ShadertoyView(const ShadertoyView&) = delete;
  ShadertoyView& operator=(const ShadertoyView&) = delete;
  // Switches to another shader file (watched for hot reload); false with the error in the log on failure.
  void setFile(const std::string& path, gl::ShaderWatcher& watcher, double now);
  const std::string& file() const { return file_; }
  // What the current file's "// @iChannelN SOURCE" lines ask for (applied where a channel is unbound).
  const std::map<int, std::string>& channelHints() const { return hints_; }
  gl::Program* program() { return program_.get(); }
  // Renders one frame at lab time `time` into a w x h target: the enabled Buffer passes A..D in order,
  // then the image, with the channels and the annotated uniforms' values of s. iFrame counts the frames this view
  // rendered since it started, or since its clock was set back (time below the last frame's: Reset, a session),
  // which also empties the buffers, as shadertoy.com's reset does. A new size keeps what the buffers hold.
  void render(int w, int h, float time, float dt, const ViewInput& in, const ShadertoySettings& s,
              const ChannelInputs& inputs);
  // The iFrame of the next render.
  int frame() const { return clock_.next(); }
  // Problems of the passes and channels besides the image shader's own error (a buffer that does not
  // compile, an image that cannot be read), one per line; empty when all is well.
  std::string passErrors() const;
  // The image pass's channel settings: a volume channel makes iChannelN a sampler3D (the program is rebuilt
  // with that prolog). Call before setFile, so the first build already has the right types.
  void setChannels(const std::array<ChannelSettings, 4>& channels) {
    channels_ = channels;
    if (program_) program_->setProlog(prologFor(channels_));
  }
  // Applies @toggle switches (rebuilds the program when they changed).
  void setToggles(const std::map<std::string, bool>& toggles) {
    if (program_) program_->setToggles(toggles);
  }
  // The annotations of the current shader (re-read whenever the program was rebuilt).
  const std::vector<glsl::Annotation>& annotations();
  // RGBA (0..255) of the pixel under the cursor in the last frame, when the cursor is over the view.
  bool inspect(glm::vec2 px, glm::vec4& rgba) const;
  // The pass inspector: every pass's float value at view pixel px ("Image", "Buffer A", ...; the enabled ones).
  struct PassValue {
    std::string pass;
    glm::vec4 value;
  };
  std::vector<PassValue> passValues(glm::vec2 px) const;
  // How many pixels of the shown pass were NaN, Inf, below 0 and above 1 (in r, g or b) in the last frame
  // (counted while marking).
  struct InvalidCounts {
    size_t nan = 0, inf = 0, below = 0, above = 0;
    std::array<size_t, 4> nanIn{};  // pixels with NaN in r, g, b and a
  };
  const InvalidCounts& invalidCounts() const { return counts_; }
  // NaN or Inf pixels in the last frame of the image pass, every enabled buffer and Cube A's faces, together, and the
  // image pass's NaN per channel (reads them back).
  struct NonFinite {
    size_t pixels = 0;
    std::array<size_t, 4> imageNanIn{};
  };
  NonFinite nonFinitePixels(const ShadertoySettings& s) const;
  // Where shadertoy.com's WebGL and desktop OpenGL differ in the passes' files (glsl/webgl_differences.h), one
  // "file:line: note: ..." each; found again (and written to the Shader log) when a pass's program changed.
  const std::vector<std::string>& webglNotes() const { return webglLines_; }
  // The sound of the image pass's first audio channel (loaded if need be), null for none; and the ShaderToy time of
  // the last frame rendered: what a recording's sound track plays.
  const audio::Sound* playingSound(const ShadertoySettings& s);
  float frameTime() const { return frameTime_; }
  // The source the compiler gets (the lab's prolog, the shader, its includes), for "show generated source".
  std::string generatedSource() const;
  const gl::Framebuffer& target() const { return fbo_; }
  // The image pass, or the pass inspector's picture (its program, and the buffers', are watched through
  // setFile and the passes).
  SidePicture picture() override { return {inspecting_ ? shown_.colorTexture() : fbo_.colorTexture(), true}; }
  std::vector<gl::Program*> programs() override { return {&inspectProgram_}; }

 private:
  // A Buffer pass: its program and two float targets (front: the latest output, back: drawn into).
  struct Pass {
    std::string file;
    std::unique_ptr<gl::Program> program;
    std::unique_ptr<gl::Framebuffer> front, back;
  };
  // Cube A: its program and two cube targets (front: the latest faces, back: drawn into).
  struct CubePass {
    std::string file;
    std::unique_ptr<gl::Program> program;
    std::unique_ptr<gl::CubeTarget> front, back;
  };
  GLuint channelTexture(const ChannelSettings& c, const ChannelInputs& in, GLenum& target, glm::vec3& size);
  // The prolog for a pass (passProlog over shaders/shadertoy_prolog.glsl).
  std::string prologFor(const std::array<ChannelSettings, 4>& channels, PassKind kind = PassKind::Image) const;
  std::unique_ptr<gl::Program> passProgram(const std::string& name, const std::string& file, const std::string& prolog);
  bool prepareCube(const ShadertoySettings& s);  // Cube A, ready to draw
  void compileSound(const std::string& file);    // the sound pass: built (and watched) for its errors
  void drawCube(const ShadertoySettings& s, float time, float dt, int frame, const ChannelInputs& inputs);
  gl::Texture* cubemapTexture(const ChannelSettings& c);
  void setFrameUniforms(const gl::Program& p, int w, int h, float time, float dt, int frame) const;
  bool preparePass(int i, const BufferPass& b, int w, int h);  // buffer pass i, ready to draw
  void setAnnotatedUniforms(const gl::Program& p, const ShadertoySettings& s, const render::RenderSettings* r);
  void bindChannels(const gl::Program& p, const std::array<ChannelSettings, 4>& channels, const ChannelInputs& in);
  gl::Texture* imageTexture(const ChannelSettings& c);
  gl::Texture* volumeFileTexture(const std::string& path);
  std::string root_, file_, prologBase_;
  std::array<ChannelSettings, 4> channels_{};
  std::map<int, std::string> hints_;
  gl::ShaderWatcher* watcher_ = nullptr;
  std::unique_ptr<gl::Program> program_;
  std::array<Pass, 4> passes_;
  CubePass cube_;
  std::string soundFile_;
  std::unique_ptr<gl::Program> sound_;
  std::map<std::string, std::unique_ptr<gl::Texture>> images_;  // PNG channels by path (and flip), cubemaps by path
  std::map<std::string, std::string> imageErrors_;
  gl::Texture colormapTex_{GL_TEXTURE_2D}, fieldTex_{GL_TEXTURE_2D}, volumeTex_{GL_TEXTURE_3D};
  gl::Texture keyboardTex_{GL_TEXTURE_2D}, audioTex_{GL_TEXTURE_2D};
  std::map<std::string, audio::Sound> sounds_;  // decoded sound files of Audio channels
  float frameTime_ = 0.0f;                      // the time of the frame being rendered (Audio channels)
  ShadertoyClock clock_;                        // iFrame and iMouse
  const audio::Sound* soundOf(const std::string& path);
  std::map<std::string, std::unique_ptr<video::VideoReader>> videos_;  // video channels' files, each with its texture
  std::map<std::string, std::unique_ptr<gl::Texture>> videoTextures_;
  GLuint videoTexture(const ChannelSettings& c, glm::vec3& size);
  const void* uploadedVolume_ = nullptr;
  void drawInspector(const ShadertoySettings& s, int w, int h);  // the shown pass, marked, into shown_
  gl::Framebuffer fbo_{GL_RGBA32F, GL_NEAREST};  // the image pass (shown at its own size): float, so NaN and
                                                 // Inf stay visible to the inspector
  gl::Framebuffer shown_{GL_RGBA8, GL_NEAREST};  // the pass inspector's picture
  gl::Program inspectProgram_;
  bool inspecting_ = false;
  InvalidCounts counts_;
  gl::FullscreenPass pass_;
  std::vector<glsl::Annotation> annotations_;
  std::vector<std::string> webglLines_;
  size_t webglHash_ = 0;  // the passes' programs the notes were found for
  void updateWebglNotes(const ShadertoySettings& s);
  size_t annotatedHash_ = 0;
};

}  // namespace vislab::app
