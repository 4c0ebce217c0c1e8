// The Keyframes panel's model (model/keyframe_player.h) as the lab drives it: the clock moves the animation's time
// and the settings follow, a loop wraps and a single play stops, scrubbing applies once and leaves edits alone, Add
// key records what changed, and a playing animation records no undo steps.
#include <doctest/doctest.h>

#include "model/keyframe_player.h"
#include "model/lab_model.h"
#include "settings/animation.h"

using namespace vislab::app;

namespace {
AnimationTrack turn() {
  AnimationTrack t;
  t.key = "raycaster.azimuth";
  t.keys = {{0.0, "0.0"}, {2.0, "360.0"}};
  return t;
}
}  // namespace

TEST_CASE("keyframes: playing moves the time and the settings follow; a loop wraps, a single play stops") {
  AppState s;
  s.animation.tracks = {turn()};
  s.animation.playing = true;
  KeyframePlayer p;
  advanceAnimation(s, p, 0.5);
  CHECK(s.animation.time == doctest::Approx(0.5));
  CHECK(s.a().raycaster.azimuth == doctest::Approx(90.0f));
  advanceAnimation(s, p, 2.0);  // 2.5 s: past the end, again from the start
  CHECK(s.animation.time == doctest::Approx(0.5));
  CHECK(s.animation.playing);
  s.animation.loop = false;
  advanceAnimation(s, p, 3.0);
  CHECK(s.animation.time == doctest::Approx(2.0));
  CHECK(!s.animation.playing);
  CHECK(s.a().raycaster.azimuth == doctest::Approx(360.0f));
}

TEST_CASE("keyframes: a scrubbed time applies once; edits after it stay until the time moves") {
  AppState s;
  s.animation.tracks = {turn()};
  KeyframePlayer p;
  s.animation.time = 1.0f;  // the slider
  advanceAnimation(s, p, 0.016);
  CHECK(s.a().raycaster.azimuth == doctest::Approx(180.0f));
  s.a().raycaster.azimuth = 45.0f;  // the user turns the camera
  advanceAnimation(s, p, 0.016);
  CHECK(s.a().raycaster.azimuth == 45.0f);
}

TEST_CASE("keyframes: Add key marks the start, then keys what changed; Clear starts afresh") {
  AppState s;
  KeyframePlayer p;
  CHECK(addKey(s, p).find("the animation starts from here at 0.00 s") == 0);
  CHECK(s.animation.tracks.empty());
  s.animation.time = 3.0f;
  s.a().raycaster.zoom = 2.0f;
  CHECK(addKey(s, p) == "key at 3.00 s: raycaster.zoom");
  REQUIRE(s.animation.tracks.size() == 1);
  CHECK(s.animation.tracks[0].keys.size() == 2);  // 1 at 0 s, 2 at 3 s
  s.animation.time = 1.5f;
  advanceAnimation(s, p, 0.0);
  CHECK(s.a().raycaster.zoom == doctest::Approx(1.5f));
  CHECK(addKey(s, p) == "nothing changed since the last key: no key at 1.50 s");
  removeKey(s.animation, 0, 0);
  CHECK(s.animation.tracks[0].keys.size() == 1);
  removeKey(s.animation, 0, 0);
  CHECK(s.animation.tracks.empty());  // the track goes with its last key
  clearKeys(s, p);
  CHECK(!p.keyBase);
}

TEST_CASE("keyframes: the lab's clock plays them, and playing records no undo steps") {
  LabModel m;
  m.state.animation.tracks = {turn()};
  m.recordEdit();
  const bool before = m.history.canUndo();
  m.state.animation.playing = true;
  m.advance(0.25);
  CHECK(m.state.a().raycaster.azimuth == doctest::Approx(45.0f));
  m.recordEdit();
  CHECK(m.history.canUndo() == before);
}
