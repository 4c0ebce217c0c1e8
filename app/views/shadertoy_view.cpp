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

const std::vector<glsl::Annotation>& ShadertoyView::annotations() {
  if (program_ && program_->contentHash() != annotatedHash_) {
    annotatedHash_ = program_->contentHash();
    const auto src = glsl::assemble(file_, "shaders", "", gl::fileReaderUnder(root_));
    annotations_ = src.error.empty() ? glsl::parseAnnotations(src.text) : std::vector<glsl::Annotation>{};
  }
  return annotations_;
}

bool ShadertoyView::inspect(glm::vec2 px, glm::vec4& rgba) const {
  const int x = static_cast<int>(px.x), y = fbo_.height() - 1 - static_cast<int>(px.y);
  if (x < 0 || y < 0 || x >= fbo_.width() || y >= fbo_.height()) return false;
  unsigned char p[4] = {};
  fbo_.bind();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  gl::Framebuffer::unbind();
  rgba = glm::vec4(p[0], p[1], p[2], p[3]);
  return true;
}

std::string ShadertoyView::generatedSource() const {
  if (!program_ || program_->sources().size() < 2) return {};
  return program_->sources()[1].text;
}

void ShadertoyView::render(int w, int h, float time, float dt, int frame, const ViewInput& in,
                           const std::map<std::string, std::vector<float>>& uniforms) {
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
  // Annotated uniforms: the panel's values, else the annotation's defaults.
  for (const auto& a : annotations()) {
    if (a.kind == glsl::AnnotationKind::Toggle) continue;
    const auto it = uniforms.find(a.name);
    const std::vector<float>& v = it != uniforms.end() ? it->second : a.defaults;
    if (v.empty()) continue;
    const GLint loc = P.location(a.name.c_str());
    if (loc < 0) continue;
    if (a.type == "int") glUniform1i(loc, static_cast<int>(v[0]));
    else if (a.type == "float") glUniform1f(loc, v[0]);
    else if (a.type == "vec2" && v.size() >= 2) glUniform2f(loc, v[0], v[1]);
    else if (a.type == "vec3" && v.size() >= 3) glUniform3f(loc, v[0], v[1], v[2]);
    else if (a.type == "vec4" && v.size() >= 4) glUniform4f(loc, v[0], v[1], v[2], v[3]);
  }
  glDisable(GL_DEPTH_TEST);
  pass_.draw();
  gl::Framebuffer::unbind();
}

}  // namespace vislab::app
