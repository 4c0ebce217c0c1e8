#pragma once
// The Keyframes panel's model: the animation's playhead moved by the lab's clock, the state following it whenever it
// moves (playing or scrubbed: between moves the user's edits stay), and keys added from what the user changed since
// the previous key (settings/animation.h).
#include <optional>
#include <string>

#include "settings/state.h"

namespace vislab::app {

struct KeyframePlayer {
  double appliedTime = -1.0;        // the animation time the state last followed (-1: none yet)
  std::optional<AppState> keyBase;  // the state when the last key was added: what the next key compares with
  double keyBaseTime = 0.0;
};

// dt seconds of the clock: the time moves on while playing (at the end it starts again with loop, else stops), and
// where it moved the state takes every track's value there (the tracks themselves untouched).
void advanceAnimation(AppState& s, KeyframePlayer& p, double dt);

// "Add key" at the animation's time: a key for each setting changed since the last key (the first press sets where
// the animation starts). Returns what the status line says.
std::string addKey(AppState& s, KeyframePlayer& p);

// A key's removal and a track's; the animation's keys all gone (the next key starts afresh).
void removeKey(AnimationSettings& a, size_t track, size_t key);
void clearKeys(AppState& s, KeyframePlayer& p);

}  // namespace vislab::app
