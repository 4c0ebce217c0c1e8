#include "model/keyframe_player.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "settings/animation.h"

namespace vislab::app {

void advanceAnimation(AppState& s, KeyframePlayer& p, double dt) {
  AnimationSettings& a = s.animation;
  const double length = animationLength(a);
  if (a.playing && length > 0.0) {
    double t = a.time + dt;
    if (t > length) {
      t = a.loop ? std::fmod(t, length) : length;
      a.playing = a.loop;
    }
    a.time = static_cast<float>(t);
  }
  if (a.tracks.empty() || a.time == p.appliedTime) return;
  std::vector<std::string> ignored;  // out-of-range values are clamped, as a session's are; the panel lists problems
  s = stateAt(s, a.time, ignored);
  p.appliedTime = s.animation.time;
}

std::string addKey(AppState& s, KeyframePlayer& p) {
  const double t = s.animation.time;
  char when[32];
  std::snprintf(when, sizeof when, "%.2f s", t);
  if (!p.keyBase) {
    p.keyBase = s, p.keyBaseTime = t;
    return std::string("the animation starts from here at ") + when +
           ": move the time, change settings (camera, TF, step ...) and add the next key";
  }
  // What the key compares with: the animation's values at t where a track has them, the last key's state elsewhere
  // (so a key at a time between keys records what the user changed, not the curve's own values).
  AppState expected = *p.keyBase;
  expected.animation = s.animation;
  std::vector<std::string> ignored;
  if (!s.animation.tracks.empty()) expected = stateAt(expected, t, ignored);
  const auto keyed = addKeyframe(s.animation, expected, p.keyBaseTime, s, t);
  p.keyBase = s, p.keyBaseTime = t, p.appliedTime = t;
  if (keyed.empty()) return std::string("nothing changed since the last key: no key at ") + when;
  std::string out = std::string("key at ") + when + ":";
  for (size_t i = 0; i < keyed.size() && i < 4; ++i) out += " " + keyed[i];
  if (keyed.size() > 4) out += " and " + std::to_string(keyed.size() - 4) + " more";
  return out;
}

void removeKey(AnimationSettings& a, size_t track, size_t key) {
  if (track >= a.tracks.size()) return;
  auto& keys = a.tracks[track].keys;
  if (key < keys.size()) keys.erase(keys.begin() + static_cast<std::ptrdiff_t>(key));
  if (keys.empty()) a.tracks.erase(a.tracks.begin() + static_cast<std::ptrdiff_t>(track));
}

void clearKeys(AppState& s, KeyframePlayer& p) {
  s.animation.tracks.clear();
  s.animation.playing = false;
  p = KeyframePlayer{};
}

}  // namespace vislab::app
