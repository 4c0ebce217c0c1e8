#ifdef VISLAB_HAVE_APP_STATE
#include <doctest/doctest.h>

#include "state.h"
#include "vislab/util/error.h"

using namespace vislab::app;

TEST_CASE("session: round trip keeps every changed setting") {
  AppState a;
  a.view = ViewKind::ShaderToy;
  a.simulation.params.dim = 128;
  a.simulation.params.viscosity = 0.01f;
  a.simulation.field = vislab::smoke::SmokeField::ForceMagnitude;
  a.preprocessing.quantize = true;
  a.preprocessing.bits = 2;
  a.preprocessing.gradientPart = vislab::filters::GradientPart::Direction;
  a.colormap.kind = vislab::color::ColormapKind::Viridis;
  a.colormap.numColors = 7;
  a.colormap.mapping.scaling = vislab::color::Scaling::Log;
  a.colormap.mapping.belowColor = {0.25f, 0.5f, 0.75f};
  a.shadertoy.file = "x.glsl";
  AppState b;
  std::vector<std::string> warnings;
  sessionFromJson(sessionToJson(a), "mem", b, warnings);
  CHECK(warnings.empty());
  CHECK(b.view == ViewKind::ShaderToy);
  CHECK(b.simulation.params.dim == 128);
  CHECK(b.simulation.params.viscosity == doctest::Approx(0.01));
  CHECK(b.simulation.field == vislab::smoke::SmokeField::ForceMagnitude);
  CHECK(b.preprocessing.bits == 2);
  CHECK(b.preprocessing.gradientPart == vislab::filters::GradientPart::Direction);
  CHECK(b.colormap.kind == vislab::color::ColormapKind::Viridis);
  CHECK(b.colormap.numColors == 7);
  CHECK(b.colormap.mapping.scaling == vislab::color::Scaling::Log);
  CHECK(b.colormap.mapping.belowColor.g == 0.5f);
  CHECK(b.shadertoy.file == "x.glsl");
}

TEST_CASE("session: missing keys keep defaults, unknown keys warn, bad JSON throws") {
  AppState s;
  std::vector<std::string> warnings;
  sessionFromJson(R"({"colormap": {"numColors": 16, "sparkle": 1}, "future": true})", "mem", s, warnings);
  CHECK(s.colormap.numColors == 16);
  CHECK(s.simulation.params.dim == 64);  // untouched default
  REQUIRE(warnings.size() == 2);
  CHECK(warnings[0].find("colormap.sparkle") != std::string::npos);
  CHECK_THROWS_AS(sessionFromJson("{not json", "bad.json", s, warnings), vislab::Error);
  CHECK_THROWS_AS(sessionFromJson("[1, 2]", "arr.json", s, warnings), vislab::Error);
  // Wrong types are ignored rather than crashing.
  sessionFromJson(R"({"simulation": {"dim": "big", "running": 3}, "view": 5})", "mem", s, warnings);
  CHECK(s.simulation.params.dim == 64);
}
#endif

#ifdef VISLAB_HAVE_APP_STATE
#include <cstring>

#include "panels/help.h"

TEST_CASE("every panel has its How it works text") {
  const auto& names = vislab::app::panelNames();
  CHECK(names.size() == 10);
  for (const auto& n : names) {
    INFO(n);
    CHECK(std::strlen(vislab::app::helpText(n)) > 80);
  }
  CHECK(std::strlen(vislab::app::helpText("no such panel")) == 0);
}
#endif
