#include <doctest/doctest.h>

#include "vislab/glsl/annotations.h"

namespace g = vislab::glsl;

TEST_CASE("annotations: range, choice, direction, colour and toggle produce their widgets") {
  const std::string src =
      "uniform float stepSize; // @range 0.001 0.1 = 0.01\n"
      "uniform int technique; // @choice Accumulation MIP Average\n"
      "uniform vec3 lightDir; // @direction\n"
      "uniform vec4 material; // @color 0.5 0.5 1 5\n"
      "uniform vec2 offset; // @range -1 1\n"
      "#define CENTRAL_DIFFERENCES // @toggle\n"
      "uniform float plain;\n";
  std::vector<std::string> problems;
  const auto a = g::parseAnnotations(src, &problems);
  CHECK(problems.empty());
  REQUIRE(a.size() == 6);
  CHECK(a[0].kind == g::AnnotationKind::Range);
  CHECK(a[0].name == "stepSize");
  CHECK(a[0].min == doctest::Approx(0.001));
  CHECK(a[0].max == doctest::Approx(0.1));
  REQUIRE(a[0].defaults.size() == 1);
  CHECK(a[0].defaults[0] == doctest::Approx(0.01));
  CHECK(a[1].kind == g::AnnotationKind::Choice);
  CHECK(a[1].choices == std::vector<std::string>{"Accumulation", "MIP", "Average"});
  CHECK(a[2].kind == g::AnnotationKind::Direction);
  CHECK(a[2].defaults.size() == 3);
  CHECK(a[3].kind == g::AnnotationKind::Color);
  CHECK(a[3].defaults[3] == doctest::Approx(5.0));
  CHECK(a[4].defaults.size() == 2);  // one default per component (the minimum)
  CHECK(a[4].defaults[1] == doctest::Approx(-1.0));
  CHECK(a[5].kind == g::AnnotationKind::Toggle);
  CHECK(a[5].name == "CENTRAL_DIFFERENCES");
  CHECK(a[5].line == 6);
}

TEST_CASE("annotations: malformed ones are reported, not widgets; toggles comment their define out") {
  std::vector<std::string> problems;
  const auto a = g::parseAnnotations(
      "uniform float a; // @range 5 1\nuniform float b; // @choice X\nuniform vec2 c; // @direction\nuniform float d; "
      "// @sparkle\n",
      &problems);
  CHECK(a.empty());
  REQUIRE(problems.size() == 4);
  CHECK(problems[0].rfind("line 1: ", 0) == 0);
  const std::string t =
      g::applyToggles("#define A // @toggle\n#define B // @toggle\nvoid f();\n", {{"A", false}, {"B", true}});
  CHECK(t == "// (off) #define A // @toggle\n#define B // @toggle\nvoid f();\n");
}

TEST_CASE("annotations: channel hints say what each iChannel reads") {
  const auto h = vislab::glsl::parseChannelHints(
      "// @iChannel0 volume\n  // @iChannel1 colormap\n"
      "// @iChannel2 nonsense\n// @iChannel7 volume\n// @iChannel3 bufferB\n");
  REQUIRE(h.size() == 3);
  CHECK(h.at(0) == "volume");
  CHECK(h.at(1) == "colormap");
  CHECK(h.at(3) == "bufferB");
  CHECK(vislab::glsl::parseChannelHints("void main() {}").empty());
}
