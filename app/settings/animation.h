#pragma once
// Keyframes evaluated (AnimationSettings in state.h): the session at an animation time, keys added from the lab's
// state, and the presets. A track's key is a dotted path into the session JSON, so every setting a session holds
// (each table row, the TFs, ShaderToy uniforms, the frame of a series) can be animated, and the state at time t is
// exactly what `vislab render --session` of sessionJsonAt(t) draws.
#include <string>
#include <vector>

#include "settings/state.h"

namespace vislab::app {

// Seconds the animation lasts: its duration, else its last key's time (0 without keys).
double animationLength(const AnimationSettings& a);

// A track's value at t as JSON text: interpolated (interp, ease) where every key holds numbers in the same shape (a
// number, an array of them, a TF's array of points: matched element by element), rounded with `whole` (an integer
// setting); otherwise the value of the key at or before t (a name, a switch, a path).
std::string trackValueAt(const AnimationTrack& track, double t, bool whole = false);

// The session JSON text of s at time t: each track's value at its key, the animation itself left out (a still).
std::string sessionJsonAt(const AppState& s, double t);
// s at time t (s's tracks kept, so it can go on playing); warnings: what a value gave (clamped into range ...).
AppState stateAt(const AppState& s, double t, std::vector<std::string>& warnings);

// What is wrong with the tracks, one line each ("animation track 'raycaster.stepp': no such session key"; a value
// outside its setting's range or of the wrong shape, keys out of time order); empty when they are fine.
std::vector<std::string> animationProblems(const AppState& s);

// A key at time t for every setting that differs between `before` (the state at the previous key, at beforeTime)
// and `now`; a new track starts with its value from `before` at beforeTime. The animation itself, the view shown and
// the ShaderToy clock are not keyed, nor B's settings that equal A's (the shared camera: A's track moves both).
// Returns the session keys that got a key.
std::vector<std::string> addKeyframe(AnimationSettings& a, const AppState& before, double beforeTime,
                                     const AppState& now, double t);

// Presets: a full turn of the volume view's camera about its up axis over `seconds` (raycaster.azimuth from its
// value to 360 degrees more, linear), and a sweep of one numeric session key between two values.
void addOrbitPreset(AppState& s, double seconds);
void addSweepPreset(AnimationSettings& a, const std::string& key, double from, double to, double seconds);

// A session made ready to animate: its keyframes checked, a series that no track plays given a step track that shows
// each frame for an equal share of the duration, and the frame times.
struct Animation {
  AppState state;
  double seconds = 0.0;  // the movie's length
  int frames = 1;        // n = round(seconds x fps), at least 1
  double timeOf(int k) const { return seconds * k / frames; }
};
// The animation of session s (named `name` in errors) at fps frames a second for `duration` seconds (0: the session's
// animation, else a series' frames at the Timeline's rate). Its keyframe problems: the first thrown as
// vislab::Error(name, ...), the others in `more`; a session where nothing moves is an error that says what to add
// (durationOption: "--duration SECONDS", the caller's way to give a duration).
Animation prepareAnimation(AppState s, const std::string& name, double duration, int fps,
                           std::vector<std::string>& more, const std::string& durationOption);

// The volume view at each frame of a: the raycaster settings of the session's side at t_k.
std::vector<RaycasterSettings> volumeViews(const Animation& a, Side side = Side::A);

}  // namespace vislab::app
