#pragma once
#include <vector>

#include "gl/gl.h"

namespace vislab::gl {

// An off-screen RGBA8 colour target with a depth buffer; views draw into it and ImGui shows it.
class Framebuffer {
 public:
  // internalFormat: GL_RGBA8 (pictures) or GL_RGBA32F (ShaderToy buffers that carry data between frames).
  // filter: how its texture is sampled; GL_NEAREST for a picture always shown at its own size (the same picture,
  // and a software OpenGL's copy of it costs a third less than with GL_LINEAR).
  explicit Framebuffer(GLenum internalFormat = GL_RGBA8, GLenum filter = GL_LINEAR);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // Resizes when needed (sizes below 1 become 1).
  void resize(int w, int h);
  // Resizes keeping the pixels both sizes share (from row 0 at the bottom, as GL's), the rest cleared to 0: a
  // ShaderToy buffer keeps what it wrote when the view changes size, as on shadertoy.com.
  void resizeKeeping(int w, int h);
  // Binds it and sets the viewport to its size.
  void bind() const;
  static void unbind();
  GLuint colorTexture() const { return color_; }
  int width() const { return w_; }
  int height() const { return h_; }
  // Reads the colour attachment as RGBA8, row 0 at the top.
  std::vector<unsigned char> readRgba() const;

 private:
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
  int w_ = 0, h_ = 0;
  GLenum format_ = GL_RGBA8;
  GLenum filter_ = GL_LINEAR;
};

}  // namespace vislab::gl
