#pragma once
#include <glm/glm.hpp>

#include "gl/gl.h"

namespace vislab::gl {

// An owned OpenGL texture (1D, 2D or 3D) with float data uploads; reallocates only when the size changes.
class Texture {
 public:
  explicit Texture(GLenum target) : target_(target) { glGenTextures(1, &id_); }
  ~Texture() { glDeleteTextures(1, &id_); }
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  // Uploads w x h x d values of the given format (GL_RED, GL_RGB, GL_RGBA) as float data; internal
  // format R32F / RGB32F / RGBA32F / RGBA8 as given.
  void upload(int w, int h, int d, GLenum internalFormat, GLenum format, GLenum type, const void* data);
  // One face (0..5: +x, -x, +y, -y, +z, -z) of a GL_TEXTURE_CUBE_MAP texture, w x h texels, first row first.
  void uploadFace(int face, int w, int h, GLenum internalFormat, GLenum format, GLenum type, const void* data);
  void setFilter(GLenum filter);
  void setWrap(GLenum wrap);
  void bind(int unit) const;
  GLuint id() const { return id_; }
  glm::ivec3 size() const { return size_; }

 private:
  GLenum target_;
  GLuint id_ = 0;
  glm::ivec3 size_{0};
  GLenum internal_ = 0;
};

}  // namespace vislab::gl
