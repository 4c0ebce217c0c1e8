#include "gl/texture.h"

namespace vislab::gl {

void Texture::upload(int w, int h, int d, GLenum internalFormat, GLenum format, GLenum type, const void* data) {
  glBindTexture(target_, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const bool same = size_ == glm::ivec3(w, h, d) && internal_ == internalFormat;
  if (target_ == GL_TEXTURE_1D) {
    if (same)
      glTexSubImage1D(target_, 0, 0, w, format, type, data);
    else
      glTexImage1D(target_, 0, static_cast<GLint>(internalFormat), w, 0, format, type, data);
  } else if (target_ == GL_TEXTURE_3D) {
    if (same)
      glTexSubImage3D(target_, 0, 0, 0, 0, w, h, d, format, type, data);
    else
      glTexImage3D(target_, 0, static_cast<GLint>(internalFormat), w, h, d, 0, format, type, data);
  } else {
    if (same)
      glTexSubImage2D(target_, 0, 0, 0, w, h, format, type, data);
    else
      glTexImage2D(target_, 0, static_cast<GLint>(internalFormat), w, h, 0, format, type, data);
  }
  if (!same) {
    size_ = {w, h, d};
    internal_ = internalFormat;
    setFilter(GL_LINEAR);
    setWrap(GL_CLAMP_TO_EDGE);
  }
}

void Texture::uploadFace(int face, int w, int h, GLenum internalFormat, GLenum format, GLenum type, const void* data) {
  glBindTexture(GL_TEXTURE_CUBE_MAP, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, static_cast<GLint>(internalFormat), w, h, 0, format, type,
               data);
  size_ = {w, h, 1};
  internal_ = internalFormat;
}

void Texture::setFilter(GLenum filter) {
  glBindTexture(target_, id_);
  glTexParameteri(target_, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(filter));
  glTexParameteri(target_, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(filter));
}

void Texture::setWrap(GLenum wrap) {
  glBindTexture(target_, id_);
  glTexParameteri(target_, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
  glTexParameteri(target_, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
  glTexParameteri(target_, GL_TEXTURE_WRAP_R, static_cast<GLint>(wrap));
}

void Texture::bind(int unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(target_, id_);
}

}  // namespace vislab::gl
