#include "views/shadertoy_view.h"

#include <chrono>
#include <ctime>

namespace vislab::app {

void ShadertoyView::setFile(const std::string& path, gl::ShaderWatcher& watcher, double now) {
  if (program_) watcher.unwatch(program_.get());
  file_ = path;
  const auto prolog = gl::fileReaderUnder(root_)("shaders/shadertoy_prolog.glsl").value_or("#version 330 core\n");
  program_ = std::make_unique<gl::Program>(
      "shadertoy", root_,
      std::vector<gl::ShaderStage>{{GL_VERTEX_SHADER, "shaders/fullscreen.vert"}, {GL_FRAGMENT_SHADER, path}}, prolog);
  watcher.watch(program_.get(), now);
}

void ShadertoyView::render(int w, int h, float time, float dt, int frame, const ViewInput& in) {
  fbo_.resize(w, h);
  fbo_.bind();
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!program_ || !program_->valid()) return;
  // ShaderToy's iMouse: xy = position while dragging (origin bottom-left), zw = where the click began;
  // z > 0 while the button is down, w > 0 only on the click frame.
  const glm::vec2 p(in.mouse.x, static_cast<float>(h) - in.mouse.y);
  if (in.hovered && in.leftClicked) mouse_ = {p.x, p.y, p.x, p.y};
  else if (in.leftDown && mouse_.z > 0.0f) mouse_ = {p.x, p.y, mouse_.z, -std::abs(mouse_.w)};
  else if (!in.leftDown && mouse_.z > 0.0f) mouse_.z = -mouse_.z;
  if (!in.leftClicked && mouse_.w > 0.0f) mouse_.w = -mouse_.w;
  const auto& P = *program_;
  P.use();
  P.set("iResolution", glm::vec3(w, h, 1.0f));
  P.set("iTime", time);
  P.set("iTimeDelta", dt);
  P.set("iFrame", frame);
  P.set("iFrameRate", dt > 0.0f ? 1.0f / dt : 60.0f);
  P.set("iMouse", mouse_);
  const std::time_t t = std::time(nullptr);
  std::tm lt{};
  localtime_r(&t, &lt);
  P.set("iDate", glm::vec4(lt.tm_year + 1900, lt.tm_mon, lt.tm_mday, lt.tm_hour * 3600 + lt.tm_min * 60 + lt.tm_sec));
  P.set("iSampleRate", 44100.0f);
  glDisable(GL_DEPTH_TEST);
  pass_.draw();
  gl::Framebuffer::unbind();
}

}  // namespace vislab::app
