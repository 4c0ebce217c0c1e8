#include "gl/framebuffer.h"

#include <algorithm>
#include <cstring>

namespace vislab::gl {

Framebuffer::Framebuffer(GLenum internalFormat, GLenum filter) : format_(internalFormat), filter_(filter) {
  glGenFramebuffers(1, &fbo_);
  glGenTextures(1, &color_);
  glGenRenderbuffers(1, &depth_);
  resize(16, 16);
}

Framebuffer::~Framebuffer() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &color_);
  glDeleteRenderbuffers(1, &depth_);
}

void Framebuffer::resize(int w, int h) {
  w = std::max(w, 1);
  h = std::max(h, 1);
  if (w == w_ && h == h_) return;
  w_ = w;
  h_ = h;
  glBindTexture(GL_TEXTURE_2D, color_);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format_), w, h, 0, GL_RGBA,
               format_ == GL_RGBA8 ? GL_UNSIGNED_BYTE : GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(filter_));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(filter_));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Framebuffer::resizeKeeping(int w, int h) {
  w = std::max(w, 1);
  h = std::max(h, 1);
  if (w == w_ && h == h_) return;
  Framebuffer old(format_, filter_);  // takes the current objects, freed when it goes
  std::swap(old.fbo_, fbo_);
  std::swap(old.color_, color_);
  std::swap(old.depth_, depth_);
  std::swap(old.w_, w_);
  std::swap(old.h_, h_);
  resize(w, h);
  bind();
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, old.fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
  const int cw = std::min(w, old.w_), ch = std::min(h, old.h_);
  glBlitFramebuffer(0, 0, cw, ch, 0, 0, cw, ch, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, w_, h_);
}

void Framebuffer::unbind() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<unsigned char> Framebuffer::readRgba() const {
  std::vector<unsigned char> px(static_cast<size_t>(w_) * h_ * 4);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  std::vector<unsigned char> flipped(px.size());
  const size_t row = static_cast<size_t>(w_) * 4;
  for (int y = 0; y < h_; ++y) std::memcpy(&flipped[y * row], &px[(h_ - 1 - y) * row], row);
  return flipped;
}

}  // namespace vislab::gl
