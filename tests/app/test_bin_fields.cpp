// The settings tables seen from outside: every flag in `render --help` with its range, and for every render
// setting with a flag, the line the Raycaster panel shows renders the same image as the lab's volume view.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "../field_values.h"
#include "binary.h"
#include "settings/raycaster_fields.h"
#include "settings/session.h"
#include "settings/state.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"
#include "vislab/render/settings_fields.h"

using namespace vislab;
using namespace vislab::test;

namespace {
// Largest channel difference (0..255) between two 8-bit pictures; 255 when their sizes differ.
int maxPngDifference(const io::Image& a, const io::Image& b) {
  if (a.width != b.width || a.height != b.height) return 255;
  int d = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) d = std::max(d, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
  return d;
}
// The session of a lab whose volume view shows rs.
std::string writeSession(const app::RaycasterSettings& rs, const std::string& name) {
  app::AppState s;
  s.view = app::ViewKind::Volume;
  s.a().raycaster = rs;
  const std::string path = tmp(name);
  std::ofstream(path) << app::sessionToJson(s);
  return path;
}
}  // namespace

TEST_CASE("render --help lists every table flag with its range") {
  const auto r = runVislab("render --help");
  REQUIRE(r.code == 0);
  auto check = [&](const auto& table) {
    for (const auto& f : table) {
      if (!f.cli) continue;
      CAPTURE(f.cli);
      const auto at = r.output.find(std::string(f.cli) + " ");
      REQUIRE(at != std::string::npos);
      const auto line = r.output.substr(at, r.output.find('\n', at) - at);
      if (f.kind == fields::Kind::Bool)  // a switch says what it does: "Turns off X (on by default)" or the reverse
        CHECK(line.find(std::string(f.cli).rfind("--no-", 0) == 0 ? "Turns off " : "Turns on ") != std::string::npos);
      else
        CHECK(line.find(fields::rangeText(f)) != std::string::npos);
    }
  };
  check(render::renderFields());
  check(app::raycasterFields());
}

TEST_CASE("render: an option outside its range is refused with the range") {
  const auto r = runVislab("render builtin:ct-phantom:16 --ao-radius 100 --out " + tmp("x.png"));
  CHECK(r.code != 0);
  CHECK(r.output.find("error: --ao-radius 100: must be in [1, 64]") != std::string::npos);
}

TEST_CASE("render: for every flag, the panel's command renders what the lab's volume view shows") {
  // The lab's own starting point: jitter on, the camera at 30 / 20 degrees; a small volume and image.
  app::RaycasterSettings base = app::AppState{}.a().raycaster;
  base.volume = "builtin:ct-phantom:24";
  // The panel's command names the 2D TF's file: the course's triangle, written by hand.
  base.tf2dPath = tmp("fields_tf2d.json");
  std::ofstream(base.tf2dPath) << R"({"widgets": [{"intensity": 68, "radius": 38, "color": [0, 0.8, 0.6, 0.3]}]})";
  int checked = 0;
  auto walk = [&](const auto& table, auto member) {
    for (const auto& f : table) {
      if (!f.cli) continue;
      const std::string name = f.name;
      CAPTURE(name);
      app::RaycasterSettings rs = base;
      auto& s = member(rs);
      f.set(s, otherValue(f, s));
      if (name == "surfaceValue" || name == "surfaceSmooth") {  // they matter with the surface on, in the range
        rs.surface = true;
        if (name == "surfaceSmooth") rs.surfaceValue = 1200.0f;
      }
      const std::string session = writeSession(rs, std::string("fields_") + f.name + ".json");
      // What the lab shows: its volume view alone (the CPU renderer at the view's size), after a few frames.
      const std::string shown = tmp("fields_lab.png");
      const auto lab =
          runVislab("--session " + session + " --size 640x400 --frames 3 --screenshot-view --screenshot " + shown);
      REQUIRE_MESSAGE(lab.code == 0, lab.output);
      const auto view = io::decodePng(io::readFileBytes(shown), shown);
      const std::string size = std::to_string(view.width) + "x" + std::to_string(view.height);
      const auto printed = runVislab("render --session " + session + " --size " + size + " --print-command");
      REQUIRE(printed.code == 0);
      std::string cmd = printed.output.substr(0, printed.output.find('\n'));
      // The flag is there when the value differs from the command's default (iso values only in iso mode).
      app::RaycasterSettings cliDefaults = app::commandLineDefaults();
      const bool differs = !(f.get(s) == f.get(member(cliDefaults))) && name != "isoValue";
      CHECK((cmd.find(std::string(" ") + f.cli + " ") != std::string::npos) == differs);
      REQUIRE(cmd.rfind("vislab render ", 0) == 0);
      const std::string tail = " --out out.png";
      REQUIRE(cmd.size() > tail.size());
      REQUIRE(cmd.substr(cmd.size() - tail.size()) == tail);
      const std::string rendered = tmp("fields_cmd.png");
      cmd = cmd.substr(std::string("vislab ").size(), cmd.size() - std::string("vislab ").size() - 7) + rendered;
      const auto byCommand = runVislab(cmd);
      REQUIRE_MESSAGE(byCommand.code == 0, byCommand.output);
      CHECK(maxPngDifference(io::decodePng(io::readFileBytes(rendered), rendered), view) <= 1);
      ++checked;
    }
  };
  walk(
      render::renderFields(), [](app::RaycasterSettings & r) -> auto& { return r.render; });
  walk(
      app::raycasterFields(), [](app::RaycasterSettings & r) -> auto& { return r; });
  CHECK(checked >= 40);
}
