#pragma once
#include <vector>

#include "gl/gl.h"

namespace vislab::gl {

// An off-screen cube map colour target (RGBA16F, n x n faces): a ShaderToy Cube A pass draws each face into it and
// other passes read it as a samplerCube.
class CubeTarget {
 public:
  CubeTarget();
  ~CubeTarget();
  CubeTarget(const CubeTarget&) = delete;
  CubeTarget& operator=(const CubeTarget&) = delete;

  // Reallocates (cleared to zero) when n changes; n below 1 becomes 1.
  void resize(int n);
  // Binds face f (0..5: +x, -x, +y, -y, +z, -z) as the colour attachment and sets the viewport to n x n.
  void bindFace(int f) const;
  GLuint texture() const { return tex_; }
  int size() const { return n_; }
  // Face f as RGBA floats, row 0 = the face's first row (t = 0).
  std::vector<float> readFace(int f) const;

 private:
  GLuint fbo_ = 0, tex_ = 0;
  int n_ = 0;
};

}  // namespace vislab::gl
