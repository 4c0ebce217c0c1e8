// The constructs that differ between shadertoy.com's WebGL and desktop OpenGL, found at their lines.
#include <doctest/doctest.h>

#include "vislab/glsl/webgl_differences.h"

namespace g = vislab::glsl;

TEST_CASE("webgl differences: uninitialised locals, texture bias in loops, integer division by zero, at their lines") {
  const std::string text =
      "struct Ray { vec3 o; vec3 d; };              // 1: members need no value\n"
      "float g;                                     // 2: a global is zero in both\n"
      "float f(out vec3 n, float x) { n = vec3(x); return x; }\n"
      "void mainImage(out vec4 c, in vec2 p) {\n"
      "  vec3 col;                                  // 5: uninitialised\n"
      "  float a = 1.0, b, d[2];                    // 6: b and d\n"
      "  int k = 3 / 0;                             // 7: division by zero\n"
      "  float ok = 1.0 / 0.5 + float(k % 2);       // 8: fine\n"
      "  for (int i = 0; i < 4; ++i) {\n"
      "    col += texture(iChannel0, p, 2.0).rgb;   // 10: bias in a loop\n"
      "    col += texture(iChannel0, vec2(p.x, 1.0)).rgb;  // 11: no bias\n"
      "  }\n"
      "  for (int i = 0; i < 2; ++i) col += texture(iChannel0, p, float(i)).rgb;  // 13\n"
      "  col += texture(iChannel0, p, 1.0).rgb;     // 14: outside loops: fine\n"
      "  /* float hidden; */ vec2 q = p;           // 15: a comment is not code\n"
      "  c = vec4(col + vec3(a + b + d[0] + ok), 1.0);\n"
      "}\n";
  const auto notes = g::webglDifferences(text);
  std::vector<int> lines;
  for (const auto& n : notes) lines.push_back(n.line);
  CHECK(lines == std::vector<int>{5, 6, 6, 7, 10, 13});
  REQUIRE(notes.size() == 6);
  CHECK(notes[0].message.find("'vec3 col' is declared without a value") == 0);
  CHECK(notes[1].message.find("'float b'") == 0);
  CHECK(notes[2].message.find("'float d'") == 0);
  CHECK(notes[3].message.find("division by the integer 0") != std::string::npos);
  CHECK(notes[4].message.find("texture() with a bias inside a loop") == 0);
  CHECK(g::webglDifferences("void mainImage(out vec4 c, in vec2 p) { c = vec4(p, 0.0, 1.0); }\n").empty());
  CHECK(g::webglDifferences("").empty());
  CHECK(g::webglDifferences("void f() { for (;;) { while (true) { float x").size() == 0);  // unfinished: no crash
}

TEST_CASE("the image pass's NaN note: nothing without NaN; the channels' counts and the usual cause otherwise") {
  CHECK(vislab::glsl::imageNanNote({0, 0, 0, 0}).empty());
  const std::string n = vislab::glsl::imageNanNote({3072, 0, 7, 0});
  CHECK(n.find("(r 3072, g 0, b 7, a 0 pixels)") != std::string::npos);
  CHECK(n.find("drawn as 0") != std::string::npos);
  CHECK(n.find("pow(x, y) for x < 0") != std::string::npos);
}
