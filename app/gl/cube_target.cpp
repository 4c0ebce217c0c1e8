#include "gl/cube_target.h"

#include <algorithm>

namespace vislab::gl {

CubeTarget::CubeTarget() {
  glGenFramebuffers(1, &fbo_);
  glGenTextures(1, &tex_);
  resize(16);
}

CubeTarget::~CubeTarget() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &tex_);
}

void CubeTarget::resize(int n) {
  n = std::max(n, 1);
  if (n == n_) return;
  n_ = n;
  glBindTexture(GL_TEXTURE_CUBE_MAP, tex_);
  const std::vector<float> zeros(static_cast<size_t>(n) * n * 4, 0.0f);  // a new size starts from black
  for (int f = 0; f < 6; ++f)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA16F, n, n, 0, GL_RGBA, GL_FLOAT, zeros.data());
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum w : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_CUBE_MAP, w, GL_CLAMP_TO_EDGE);
}

void CubeTarget::bindFace(int f) const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, tex_, 0);
  glViewport(0, 0, n_, n_);
}

std::vector<float> CubeTarget::readFace(int f) const {
  std::vector<float> px(static_cast<size_t>(n_) * n_ * 4);
  bindFace(f);
  glReadPixels(0, 0, n_, n_, GL_RGBA, GL_FLOAT, px.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return px;
}

}  // namespace vislab::gl
