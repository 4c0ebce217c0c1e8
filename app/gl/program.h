#pragma once
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl.h"
#include "vislab/glsl/preprocess.h"

namespace vislab::gl {

// One stage of a program: GL_VERTEX_SHADER or GL_FRAGMENT_SHADER, from a file such as "shaders/x.frag".
struct ShaderStage {
  GLenum type;       // shader type
  std::string path;  // path relative to the root that holds shaders/, e.g. "shaders/field2d.frag"
};

// A GLSL program built from files, with #include resolved and errors mapped to file:line.
// On a failed rebuild the previous program stays in use (last good kept); error() says why.
class Program {
 public:
  Program(std::string name, std::string shaderRoot, std::vector<ShaderStage> stages, std::string prolog = {});
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  // Assembles, compiles and links; true on success. On failure the old program is kept.
  bool rebuild();
  // Changes the prolog injected into the fragment stage (e.g. #defines) and rebuilds when it differs.
  bool setProlog(const std::string& prolog);
  // The same with a prolog for the vertex stage too (a variant's #defines that both stages read).
  bool setProlog(const std::string& fragment, const std::string& vertex);
  // Switches `#define NAME // @toggle` lines on or off (glsl::applyToggles) and rebuilds.
  bool setToggles(const std::map<std::string, bool>& toggles);
  const std::string& name() const { return name_; }
  bool valid() const { return id_ != 0; }
  GLuint id() const { return id_; }
  const std::string& error() const { return error_; }
  // Every file the last build read (roots and includes), as paths under the shader root.
  const std::vector<std::string>& files() const { return files_; }
  // Hash of the assembled sources of the last attempted build, to skip rebuilds when nothing changed.
  size_t contentHash() const { return hash_; }
  // Assembled sources of the last attempt, stage by stage (for "show generated source").
  const std::vector<glsl::AssembledSource>& sources() const { return sources_; }
  const std::string& shaderRoot() const { return root_; }
  const std::vector<ShaderStage>& stages() const { return stages_; }
  // Assembles without compiling and returns the hash (used by the watcher).
  size_t assembleHash() const;

  void use() const { glUseProgram(id_); }
  // Uniform setters: silently skip uniforms the program does not use (location -1).
  void set(const char* n, int v) const;
  void set(const char* n, float v) const;
  void set(const char* n, const glm::vec2& v) const;
  void set(const char* n, const glm::ivec2& v) const;
  void set(const char* n, const glm::vec3& v) const;
  void set(const char* n, const glm::vec4& v) const;
  void set(const char* n, const glm::mat4& v) const;
  void set(const char* n, const glm::mat3& v) const;
  GLint location(const char* n) const;

 private:
  size_t assembleAll(std::vector<glsl::AssembledSource>& out) const;
  std::string name_, root_, prolog_, vertexProlog_;
  std::map<std::string, bool> toggles_;
  std::vector<ShaderStage> stages_;
  GLuint id_ = 0;
  std::string error_;
  std::vector<std::string> files_;
  std::vector<glsl::AssembledSource> sources_;
  size_t hash_ = 0;
  mutable std::map<std::string, GLint> locations_;
};

// Reads a file under root; nullopt when missing.
glsl::FileReader fileReaderUnder(const std::string& root);

}  // namespace vislab::gl
