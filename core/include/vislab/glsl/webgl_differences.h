#pragma once
// Constructs whose meaning differs between shadertoy.com's WebGL 2 (ANGLE) and desktop OpenGL, found in a shader's
// text so the lab can say so instead of silently drawing something else.
#include <string>
#include <vector>

namespace vislab::glsl {

struct WebglDifference {
  int line = 0;         // 1-based, in the text given
  std::string message;  // what differs and what to write instead
};

// Statically found (comments skipped, statements split at top-level ';'):
// - locals declared without a value inside a function (ANGLE zero-initialises them; desktop drivers leave them
//   undefined, so `float s; s += x;` can draw garbage);
// - texture() / texture2D() with a bias (a third argument) inside a loop (implicit derivatives in non-uniform flow:
//   the two pick different mip levels);
// - a division or remainder by the integer literal 0 (undefined; the site's ANGLE and desktop drivers give
//   different values).
std::vector<WebglDifference> webglDifferences(const std::string& text);

}  // namespace vislab::glsl
