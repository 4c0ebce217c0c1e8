#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "settings/session.h"
#include "settings/state.h"
#include "vislab/util/error.h"

using namespace vislab::app;

TEST_CASE("session: round trip keeps every changed setting") {
  AppState a;
  a.view = ViewKind::ShaderToy;
  a.simulation.params.dim = 128;
  a.simulation.params.viscosity = 0.01f;
  a.simulation.field = vislab::smoke::SmokeField::ForceMagnitude;
  a.a().preprocessing.quantize = true;
  a.a().preprocessing.bits = 2;
  a.a().preprocessing.gradientPart = vislab::filters::GradientPart::Direction;
  a.a().colormap.kind = vislab::color::ColormapKind::Viridis;
  a.a().colormap.numColors = 7;
  a.a().colormap.mapping.scaling = vislab::color::Scaling::Log;
  a.a().colormap.mapping.belowColor = {0.25f, 0.5f, 0.75f};
  a.a().shadertoy.file = "x.glsl";
  a.a().shadertoy.shownPass = 3;
  a.a().shadertoy.markInvalid = true;
  a.a().raycaster.dragFps = 45.0f;
  a.a().raycaster.dragCoarseStep = false;
  AppState b;
  std::vector<std::string> warnings;
  sessionFromJson(sessionToJson(a), "mem", b, warnings);
  CHECK(warnings.empty());
  CHECK(b.view == ViewKind::ShaderToy);
  CHECK(b.simulation.params.dim == 128);
  CHECK(b.simulation.params.viscosity == doctest::Approx(0.01));
  CHECK(b.simulation.field == vislab::smoke::SmokeField::ForceMagnitude);
  CHECK(b.a().preprocessing.bits == 2);
  CHECK(b.a().preprocessing.gradientPart == vislab::filters::GradientPart::Direction);
  CHECK(b.a().colormap.kind == vislab::color::ColormapKind::Viridis);
  CHECK(b.a().colormap.numColors == 7);
  CHECK(b.a().colormap.mapping.scaling == vislab::color::Scaling::Log);
  CHECK(b.a().colormap.mapping.belowColor.g == 0.5f);
  CHECK(b.a().shadertoy.file == "x.glsl");
  CHECK(b.a().shadertoy.shownPass == 3);  // "bufferC"
  CHECK(b.a().shadertoy.markInvalid);
  CHECK(sessionToJson(a).find("\"shownPass\": \"bufferC\"") != std::string::npos);
  CHECK(b.a().raycaster.dragFps == 45.0f);
  CHECK_FALSE(b.a().raycaster.dragCoarseStep);
}

TEST_CASE("session: a ParaView preset as the colormap keeps its colours, without the preset file") {
  AppState a;
  a.a().colormap.kind = vislab::color::ColormapKind::Preset;
  a.a().colormap.presetName = "Black-Body Radiation";
  a.a().colormap.presetColors = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5f}};
  a.a().colormap.numColors = 5;
  AppState b;
  std::vector<std::string> warnings;
  sessionFromJson(sessionToJson(a), "s", b, warnings);
  CHECK(warnings.empty());
  CHECK(b.a().colormap.kind == vislab::color::ColormapKind::Preset);
  CHECK(b.a().colormap.presetName == "Black-Body Radiation");
  REQUIRE(b.a().colormap.presetColors.size() == 3);
  CHECK(b.a().colormap.presetColors[2].b == 0.5f);
  const auto table = colormapTableOf(b.a().colormap);  // 5 colours of the 3: halfway points interpolated
  REQUIRE(table.size() == 5);
  CHECK(table[1].r == doctest::Approx(0.5f));
  CHECK(table[3].g == doctest::Approx(0.5f));
  CHECK(table[3].b == doctest::Approx(0.25f));
}

TEST_CASE("session: missing keys keep defaults, unknown keys warn, bad JSON throws") {
  AppState s;
  std::vector<std::string> warnings;
  sessionFromJson(R"({"colormap": {"numColors": 16, "sparkle": 1}, "future": true})", "mem", s, warnings);
  CHECK(s.a().colormap.numColors == 16);
  CHECK(s.simulation.params.dim == 64);  // untouched default
  REQUIRE(warnings.size() == 2);
  CHECK(warnings[0].find("colormap.sparkle") != std::string::npos);
  CHECK_THROWS_AS(sessionFromJson("{not json", "bad.json", s, warnings), vislab::Error);
  CHECK_THROWS_AS(sessionFromJson("[1, 2]", "arr.json", s, warnings), vislab::Error);
  // Wrong types are ignored rather than crashing.
  sessionFromJson(R"({"simulation": {"dim": "big", "running": 3}, "view": 5})", "mem", s, warnings);
  CHECK(s.simulation.params.dim == 64);
  // A ShaderToy channel's unknown source or filter keeps the value and names the key (B's too).
  warnings.clear();
  sessionFromJson(R"({"shadertoy": {"channels": [{"source": "volume"}, {"source": "webcam", "filter": 3}]},
                      "compare": {"b": {"shadertoy": {"buffers": [{"channels": [{"source": "bufferZ"}]}]}}}})",
                  "mem", s, warnings);
  CHECK(s.a().shadertoy.channels[0].source == ChannelSource::Volume);
  CHECK(s.a().shadertoy.channels[1].source == ChannelSource::None);
  REQUIRE(warnings.size() == 3);
  CHECK(warnings[0] ==
        "session key 'shadertoy.channels[1].source': \"webcam\" is not none, image, colormap, field, "
        "volume, bufferA, bufferB, bufferC, bufferD, keyboard, audio, cubemap, cubeA or video; kept none");
  CHECK(warnings[1].find("'shadertoy.channels[1].filter': 3 is not nearest, linear or mipmap; kept linear") !=
        std::string::npos);
  CHECK(warnings[2].find("'compare.b.shadertoy.buffers[0].channels[0].source'") != std::string::npos);
  warnings.clear();
  sessionFromJson(R"({"shadertoy": {"shownPass": "bufferQ"}})", "mem", s, warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] ==
        "session key 'shadertoy.shownPass': \"bufferQ\" is not image, bufferA, bufferB, bufferC or "
        "bufferD; kept image");
}

#include <cstring>

TEST_CASE("session: A/B compare round trip, B as a delta of A, and the list of differences") {
  AppState a;
  a.view = ViewKind::Volume;
  a.compare.enabled = true;
  a.compare.layout = CompareLayout::Wipe;
  a.compare.wipe = 0.3f;
  a.compare.gain = 8.0f;
  a.b() = a.a();  // B = A's view settings
  a.b().raycaster.render.interpolation = vislab::volume::Interpolation::Nearest;
  a.b().raycaster.render.step = 0.5f;
  a.b().isolines.decider = vislab::isolines::Decider::Midpoint;
  AppState back;
  std::vector<std::string> warnings;
  sessionFromJson(sessionToJson(a), "mem", back, warnings);
  CHECK(warnings.empty());
  CHECK(back.compare.enabled);
  CHECK(back.compare.layout == CompareLayout::Wipe);
  CHECK(back.compare.wipe == doctest::Approx(0.3));
  CHECK(back.compare.gain == doctest::Approx(8.0));
  CHECK(back.b().raycaster.render.interpolation == vislab::volume::Interpolation::Nearest);
  CHECK(back.a().raycaster.render.interpolation == vislab::volume::Interpolation::Linear);
  CHECK(back.b().raycaster.render.step == doctest::Approx(0.5));
  CHECK(back.b().isolines.decider == vislab::isolines::Decider::Midpoint);
  // The volume view lists what differs in its own settings only, A's value first.
  const auto diff = settingsDifferences(back.a(), back.b(), ViewKind::Volume);
  REQUIRE(diff.size() == 2);
  CHECK(diff[0] == "raycaster.interp: linear | nearest");
  CHECK(diff[1].rfind("raycaster.step: 1", 0) == 0);
  // The 2D view lists the isolines' decider instead; the camera is shared, so it never differs.
  back.b().raycaster.azimuth = 99.0f;
  const auto diff2d = settingsDifferences(back.a(), back.b(), ViewKind::Field2D);
  REQUIRE(diff2d.size() == 1);
  CHECK(diff2d[0] == "isolines.decider: asymptotic | midpoint");
  // A session that names only what B changes: B starts as A.
  AppState fromFile;
  sessionFromJson(R"({"raycaster": {"mode": "iso", "step": 2},
                      "compare": {"enabled": true, "layout": "difference", "b": {"raycaster": {"bisection": false}}}})",
                  "mem", fromFile, warnings);
  CHECK(fromFile.compare.layout == CompareLayout::Difference);
  CHECK(fromFile.b().raycaster.render.mode == vislab::render::Mode::Iso);
  CHECK(fromFile.b().raycaster.render.step == doctest::Approx(2.0));
  CHECK_FALSE(fromFile.b().raycaster.render.bisection);
  CHECK(fromFile.a().raycaster.render.bisection);
  CHECK(settingsDifferences(fromFile.a(), fromFile.b(), ViewKind::Volume) ==
        std::vector<std::string>{"raycaster.bisection: true | false"});
}

TEST_CASE("views: one name each in ViewKind's order, and settings sections that sessions hold") {
  const auto& names = viewNames();
  CHECK(names.count() == 4);
  const AppState defaults;
  const auto session = nlohmann::json::parse(sessionToJson(defaults));
  for (int i = 0; i < names.count(); ++i) {
    INFO(names.name(i));
    ViewKind k = ViewKind::Field2D;
    REQUIRE(viewFromName(names.name(i), k));
    CHECK(static_cast<int>(k) == i);
    CHECK(std::string(viewName(k)) == names.name(i));
    const auto sections = viewSections(k);
    CHECK(!sections.empty());
    for (const auto& sec : sections) CHECK(session.contains(sec));
  }
  CHECK(viewSections(ViewKind::Volume) == std::vector<std::string>{"raycaster"});
  ViewKind unknown = ViewKind::Volume;
  CHECK(!viewFromName("no such view", unknown));
  CHECK(unknown == ViewKind::Volume);
}

TEST_CASE("recent files: newest first, no duplicates, at most eight") {
  std::vector<std::string> r;
  r = addRecent(r, "a.json");
  r = addRecent(r, "b.nii.gz");
  r = addRecent(r, "a.json");  // opened again: back to the front, once
  CHECK(r == std::vector<std::string>{"a.json", "b.nii.gz"});
  CHECK(addRecent(r, "") == r);
  for (int i = 0; i < 20; ++i) r = addRecent(r, "f" + std::to_string(i));
  CHECK(r.size() == 8);
  CHECK(r.front() == "f19");
  CHECK(r.back() == "f12");
}
