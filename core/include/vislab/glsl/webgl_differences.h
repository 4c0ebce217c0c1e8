#pragma once
// Constructs whose meaning differs between shadertoy.com's WebGL 2 (ANGLE) and desktop OpenGL, found in a shader's
// text so the lab can say so instead of silently drawing something else.
#include <array>
#include <cstddef>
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

// What NaN in the image pass means, for a frame with nanIn[c] pixels NaN in channel c (r, g, b, a): not a difference
// between the two (GLSL ES and desktop GLSL alike leave pow(x, y) for x < 0, sqrt and log of negatives and 0 / 0
// undefined, and GPUs give NaN), and drawn as 0 in that channel both by the site's 8-bit canvas and by the lab's
// view; "" when there is none.
std::string imageNanNote(const std::array<size_t, 4>& nanIn);

}  // namespace vislab::glsl
