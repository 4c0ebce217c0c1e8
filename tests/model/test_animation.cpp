// Keyframes of session settings (settings/animation.h): tracks saved in the session, the session at a time worked
// out by hand for each kind of value, keys added from the lab's state, the presets and the refusals.
#include <doctest/doctest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "settings/animation.h"
#include "settings/session.h"
#include "settings/state.h"

using namespace vislab::app;
using nlohmann::json;

namespace {
AnimationTrack track(const char* key, std::vector<AnimationKey> keys, vislab::anim::Interp interp) {
  AnimationTrack t;
  t.key = key;
  t.keys = std::move(keys);
  t.interp = interp;
  return t;
}
json at(const AppState& s, double t) {
  return json::parse(sessionJsonAt(s, t));
}
bool mentions(const std::vector<std::string>& lines, const std::string& part) {
  for (const auto& l : lines)
    if (l.find(part) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST_CASE("animation: tracks are saved in the session and read back") {
  AppState a;
  a.animation.duration = 6.0f;
  a.animation.tracks.push_back(track("raycaster.azimuth", {{0.0, "30"}, {4.0, "390"}}, vislab::anim::Interp::Smooth));
  a.animation.tracks[0].ease = vislab::anim::Ease::InOut;
  AppState b;
  std::vector<std::string> warnings;
  sessionFromJson(sessionToJson(a), "mem", b, warnings);
  CHECK(warnings.empty());
  REQUIRE(b.animation.tracks.size() == 1);
  CHECK(b.animation.duration == 6.0f);
  CHECK(b.animation.tracks[0].key == "raycaster.azimuth");
  CHECK(b.animation.tracks[0].interp == vislab::anim::Interp::Smooth);
  CHECK(b.animation.tracks[0].ease == vislab::anim::Ease::InOut);
  REQUIRE(b.animation.tracks[0].keys.size() == 2);
  CHECK(b.animation.tracks[0].keys[1].time == 4.0);
  CHECK(b.animation.tracks[0].keys[1].value == "390");
  CHECK(animationLength(b.animation) == 6.0);
  b.animation.duration = 0.0f;
  CHECK(animationLength(b.animation) == 4.0);  // up to the last key

  // Keys written out of order are put in order; a malformed track is reported and left out.
  AppState c;
  warnings.clear();
  sessionFromJson(R"({"animation": {"tracks": [{"key": "raycaster.zoom", "keys": [{"t": 2, "value": 2}, {"t": 0,
                  "value": 1}]}, {"keys": []}]}})",
                  "mem", c, warnings);
  REQUIRE(c.animation.tracks.size() == 1);
  CHECK(c.animation.tracks[0].keys[0].time == 0.0);
  CHECK(mentions(warnings, "animation.tracks[1]"));
}

TEST_CASE("animation: the session at a time, for numbers, whole numbers, TFs and names") {
  AppState s;
  using vislab::anim::Interp;
  s.animation.tracks = {
      track("raycaster.azimuth", {{0.0, "30"}, {4.0, "390"}}, Interp::Linear),
      track("raycaster.frame", {{0.0, "0"}, {4.0, "3"}}, Interp::Linear),
      track("raycaster.tf", {{0.0, "[[0,0,0,0,0],[100,1,1,1,1]]"}, {2.0, "[[0,0,0,0,0],[200,1,0,0,0.5]]"}},
            Interp::Linear),
      track("raycaster.mode", {{0.0, "\"mip\""}, {1.0, "\"composite\""}}, Interp::Linear),
  };
  const json j = at(s, 1.0);
  CHECK(j["raycaster"]["azimuth"].get<double>() == doctest::Approx(120.0));  // 30 + 360 / 4
  CHECK(j["raycaster"]["frame"].get<int>() == 1);                            // 0.75, an integer setting: rounded
  CHECK(at(s, 2.0)["raycaster"]["frame"].get<int>() == 2);                   // 1.5 rounds up
  const json tf = j["raycaster"]["tf"];
  CHECK(tf[1][0].get<double>() == doctest::Approx(150.0));  // matched point by point
  CHECK(tf[1][2].get<double>() == doctest::Approx(0.5));
  CHECK(tf[1][4].get<double>() == doctest::Approx(0.75));
  CHECK(at(s, 0.99)["raycaster"]["mode"] == "mip");  // names step
  CHECK(j["raycaster"]["mode"] == "composite");
  CHECK(!j.contains("animation"));  // a still: what `vislab render --session` draws
  CHECK(at(s, 9.0)["raycaster"]["azimuth"].get<double>() == doctest::Approx(390.0));  // the last key holds

  std::vector<std::string> warnings;
  const AppState two = stateAt(s, 2.0, warnings);
  CHECK(warnings.empty());
  CHECK(two.a().raycaster.azimuth == doctest::Approx(210.0f));
  CHECK(two.a().raycaster.frame == 2);
  CHECK(two.a().raycaster.render.mode == vislab::render::Mode::Composite);
  CHECK(two.animation.tracks.size() == 4);  // it can go on playing
  CHECK(animationProblems(s).empty());
}

TEST_CASE("animation: a key records what changed since the previous key") {
  AppState before;
  before.a().raycaster.azimuth = 30.0f;
  AppState now = before;
  now.a().raycaster.azimuth = 90.0f;
  now.a().raycaster.render.step = 0.5f;
  now.a().shadertoy.time = 12.0f;  // the clock is not keyed
  AnimationSettings a;
  const auto keyed = addKeyframe(a, before, 0.0, now, 2.0);
  CHECK(keyed == std::vector<std::string>{"raycaster.azimuth", "raycaster.step"});
  REQUIRE(a.tracks.size() == 2);
  REQUIRE(a.tracks[0].keys.size() == 2);
  CHECK(a.tracks[0].keys[0].time == 0.0);
  CHECK(json::parse(a.tracks[0].keys[0].value).get<double>() == 30.0);
  CHECK(json::parse(a.tracks[0].keys[1].value).get<double>() == 90.0);
  // The next key only adds to the track that changes again.
  AppState later = now;
  later.a().raycaster.azimuth = 120.0f;
  CHECK(addKeyframe(a, now, 2.0, later, 3.0) == std::vector<std::string>{"raycaster.azimuth"});
  CHECK(a.tracks[0].keys.size() == 3);
  CHECK(a.tracks[1].keys.size() == 2);
}

TEST_CASE("animation: presets, and what is wrong with tracks is said") {
  AppState s;
  s.a().raycaster.azimuth = 30.0f;
  addOrbitPreset(s, 4.0);
  REQUIRE(s.animation.tracks.size() == 1);
  CHECK(at(s, 1.0)["raycaster"]["azimuth"].get<double>() == doctest::Approx(120.0));
  CHECK(s.animation.duration == 4.0f);
  addSweepPreset(s.animation, "raycaster.isoValue", 0.2, 0.8, 2.0);
  CHECK(at(s, 1.0)["raycaster"]["isoValue"].get<double>() == doctest::Approx(0.5));
  CHECK(animationProblems(s).empty());

  s.animation.tracks.push_back(track("raycaster.stepp", {{0.0, "1"}}, vislab::anim::Interp::Linear));
  s.animation.tracks.push_back(track("raycaster.step", {{0.0, "1"}, {1.0, "40"}}, vislab::anim::Interp::Linear));
  s.animation.tracks.push_back(track("raycaster.ortho", {{0.0, "\"yes\""}}, vislab::anim::Interp::Step));
  const auto problems = animationProblems(s);
  CHECK(mentions(problems, "'raycaster.stepp': no such session key"));
  CHECK(mentions(problems, "'raycaster.step' at 1 s: session key 'raycaster.step': 40 is outside"));
  CHECK(mentions(problems, "'raycaster.ortho' at 0 s: session key 'raycaster.ortho': expected true or false"));
  CHECK(problems.size() == 3);
}

TEST_CASE("animation: ParaView's camera position turns on the sphere about the focal point") {
  AppState s;
  s.a().raycaster.focalPoint = {1.0f, 2.0f, 3.0f};
  using vislab::anim::Interp;
  s.animation.tracks = {track("raycaster.cameraPosition", {{0.0, "[11, 2, 3]"}, {2.0, "[1, 22, 3]"}}, Interp::Linear)};
  // Offsets (10, 0, 0) and (0, 20, 0): halfway the direction is 45 degrees and the distance 15, so the position is
  // the focal point + 15 (cos 45, sin 45, 0), not the chord's middle (6, 12, 3).
  const json p = at(s, 1.0)["raycaster"]["cameraPosition"];
  const double r = 15.0 / std::sqrt(2.0);
  CHECK(p[0].get<double>() == doctest::Approx(1.0 + r).epsilon(1e-6));
  CHECK(p[1].get<double>() == doctest::Approx(2.0 + r).epsilon(1e-6));
  CHECK(p[2].get<double>() == doctest::Approx(3.0));
  // A focal point moving along its own track carries the sphere with it: at t = 1 it is (1, 2, 13).
  s.animation.tracks.push_back(
      track("raycaster.focalPoint", {{0.0, "[1, 2, 3]"}, {2.0, "[1, 2, 23]"}}, Interp::Linear));
  s.animation.tracks[0].keys[1].value = "[1, 22, 23]";  // the same offset from the moved focal point
  const json q = at(s, 1.0)["raycaster"]["cameraPosition"];
  CHECK(q[0].get<double>() == doctest::Approx(1.0 + r).epsilon(1e-6));
  CHECK(q[2].get<double>() == doctest::Approx(13.0));
}
