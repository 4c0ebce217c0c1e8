#include "gl/program.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <glm/gtc/type_ptr.hpp>

#include "vislab/glsl/annotations.h"

namespace vislab::gl {

glsl::FileReader fileReaderUnder(const std::string& root) {
  return [root](const std::string& path) -> std::optional<std::string> {
    const std::filesystem::path p = std::filesystem::path(root) / path;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) return std::nullopt;
    std::ifstream f(p, std::ios::binary);
    if (!f) return std::nullopt;
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
}

namespace {
std::string stageName(GLenum t) {
  return t == GL_VERTEX_SHADER ? "vertex" : t == GL_FRAGMENT_SHADER ? "fragment" : "shader";
}

GLuint compile(GLenum type, const glsl::AssembledSource& src, std::string& err) {
  GLuint s = glCreateShader(type);
  const char* text = src.text.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
    glGetShaderInfoLog(s, len, nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    err += glsl::translateLog(log, src);
    glDeleteShader(s);
    return 0;
  }
  return s;
}
}  // namespace

Program::Program(std::string name, std::string shaderRoot, std::vector<ShaderStage> stages, std::string prolog)
    : name_(std::move(name)), root_(std::move(shaderRoot)), prolog_(std::move(prolog)), stages_(std::move(stages)) {}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

// Every stage assembled (includes resolved, the prologs in the fragment and vertex stages, @toggle defines
// applied), and the hash of the result: the one place both rebuild() and the watcher's check use.
size_t Program::assembleAll(std::vector<glsl::AssembledSource>& out) const {
  const auto reader = fileReaderUnder(root_);
  size_t h = std::hash<std::string>{}(prolog_) ^ 31u * std::hash<std::string>{}(vertexProlog_);
  out.clear();
  for (const auto& st : stages_) {
    const std::string& prolog = st.type == GL_FRAGMENT_SHADER ? prolog_
                                : st.type == GL_VERTEX_SHADER ? vertexProlog_
                                                              : std::string();
    out.push_back(glsl::assemble(st.path, "shaders", prolog, reader));
    if (!toggles_.empty()) out.back().text = glsl::applyToggles(out.back().text, toggles_);
    h = h * 1000003u ^ std::hash<std::string>{}(out.back().text + out.back().error);
  }
  return h;
}

size_t Program::assembleHash() const {
  std::vector<glsl::AssembledSource> srcs;
  return assembleAll(srcs);
}

bool Program::rebuild() {
  std::vector<glsl::AssembledSource> srcs;
  const size_t h = assembleAll(srcs);
  std::string err;
  std::vector<std::string> files;
  for (const auto& src : srcs) {
    for (const auto& f : src.files) files.push_back(f);
    if (!src.error.empty()) err += src.error + "\n";
  }
  hash_ = h;
  sources_ = srcs;
  if (!files.empty()) files_ = files;
  if (!err.empty()) {
    error_ = err;
    return false;
  }
  std::vector<GLuint> shaders;
  for (size_t i = 0; i < stages_.size(); ++i) {
    std::string e;
    GLuint s = compile(stages_[i].type, srcs[i], e);
    if (!s)
      err += e.empty() ? stages_[i].path + ": " + stageName(stages_[i].type) + " shader failed to compile\n" : e;
    else
      shaders.push_back(s);
  }
  if (!err.empty()) {
    for (GLuint s : shaders) glDeleteShader(s);
    error_ = err;
    return false;
  }
  GLuint p = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(p, s);
  glLinkProgram(p);
  for (GLuint s : shaders) glDeleteShader(s);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
    glGetProgramInfoLog(p, len, nullptr, log.data());
    glDeleteProgram(p);
    error_ = name_ + ": link failed: " + std::string(log.c_str());
    return false;
  }
  if (id_) glDeleteProgram(id_);
  id_ = p;
  locations_.clear();
  error_.clear();
  return true;
}

// Unchanged input is no rebuild, even for a failed program: callers set these every frame, and a file
// that does not compile is rebuilt by the watcher when it changes.
bool Program::setProlog(const std::string& prolog) {
  return setProlog(prolog, vertexProlog_);
}

bool Program::setProlog(const std::string& fragment, const std::string& vertex) {
  if (fragment == prolog_ && vertex == vertexProlog_) return id_ != 0;
  prolog_ = fragment;
  vertexProlog_ = vertex;
  return rebuild();
}

bool Program::setToggles(const std::map<std::string, bool>& toggles) {
  if (toggles == toggles_) return id_ != 0;
  toggles_ = toggles;
  return rebuild();
}

GLint Program::location(const char* n) const {
  if (!id_) return -1;
  auto it = locations_.find(n);
  if (it != locations_.end()) return it->second;
  const GLint l = glGetUniformLocation(id_, n);
  locations_[n] = l;
  return l;
}

void Program::set(const char* n, int v) const {
  if (GLint l = location(n); l >= 0) glUniform1i(l, v);
}
void Program::set(const char* n, float v) const {
  if (GLint l = location(n); l >= 0) glUniform1f(l, v);
}
void Program::set(const char* n, const glm::vec2& v) const {
  if (GLint l = location(n); l >= 0) glUniform2fv(l, 1, glm::value_ptr(v));
}
void Program::set(const char* n, const glm::ivec2& v) const {
  if (GLint l = location(n); l >= 0) glUniform2iv(l, 1, glm::value_ptr(v));
}
void Program::set(const char* n, const glm::vec3& v) const {
  if (GLint l = location(n); l >= 0) glUniform3fv(l, 1, glm::value_ptr(v));
}
void Program::set(const char* n, const glm::vec4& v) const {
  if (GLint l = location(n); l >= 0) glUniform4fv(l, 1, glm::value_ptr(v));
}
void Program::set(const char* n, const glm::mat4& v) const {
  if (GLint l = location(n); l >= 0) glUniformMatrix4fv(l, 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(const char* n, const glm::mat3& v) const {
  if (GLint l = location(n); l >= 0) glUniformMatrix3fv(l, 1, GL_FALSE, glm::value_ptr(v));
}

}  // namespace vislab::gl
