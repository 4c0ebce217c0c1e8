#include "settings/animation.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/glm.hpp>

#include <nlohmann/json.hpp>

#include "settings/session.h"
#include "vislab/io/volume_series.h"
#include "vislab/util/error.h"

namespace vislab::app {

using nlohmann::json;

namespace {
// One step of a dotted path: an object's key, and an element of the array it holds where the step says "[i]".
struct PathStep {
  std::string key;
  int index = -1;
};

// "shadertoy.buffers[2].file" as steps; empty when malformed.
std::vector<PathStep> parsePath(const std::string& path) {
  std::vector<PathStep> out;
  size_t at = 0;
  while (at <= path.size()) {
    const size_t dot = std::min(path.find('.', at), path.size());
    std::string part = path.substr(at, dot - at);
    PathStep step;
    if (const size_t open = part.find('['); open != std::string::npos) {
      if (part.back() != ']' || open + 2 > part.size() - 1) return {};
      const std::string digits = part.substr(open + 1, part.size() - open - 2);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 6) return {};
      step.index = std::stoi(digits);
      part = part.substr(0, open);
    }
    if (part.empty()) return {};
    step.key = part;
    out.push_back(step);
    at = dot + 1;
  }
  return out;
}

// The value at a path in j, or null where the path names nothing there.
json* find(json& j, const std::string& path) {
  const std::vector<PathStep> steps = parsePath(path);
  json* at = steps.empty() ? nullptr : &j;
  for (const auto& s : steps) {
    if (!at->is_object() || !at->contains(s.key)) return nullptr;
    at = &(*at)[s.key];
    if (s.index < 0) continue;
    if (!at->is_array() || static_cast<size_t>(s.index) >= at->size()) return nullptr;
    at = &(*at)[static_cast<size_t>(s.index)];
  }
  return at;
}

// The numbers of a value in order (nested arrays walked); false where it holds anything else. whole: all integers.
bool numbersOf(const json& x, std::vector<double>& out, bool& whole) {
  if (x.is_number()) {
    out.push_back(x.get<double>());
    whole = whole && x.is_number_integer();
    return true;
  }
  if (!x.is_array() || x.empty()) return false;
  for (const auto& e : x)
    if (!numbersOf(e, out, whole)) return false;
  return true;
}
// The value's structure: every number replaced by 0 (equal for values interpolated element by element).
json shapeOf(const json& x) {
  if (!x.is_array()) return 0;
  json out = json::array();
  for (const auto& e : x) out.push_back(shapeOf(e));
  return out;
}
// shape with its numbers taken from v in order.
json withNumbers(const json& shape, const std::vector<double>& v, size_t& i, bool whole) {
  if (!shape.is_array()) {
    const double x = v[i++];
    return whole ? json(static_cast<long long>(std::llround(x))) : json(x);
  }
  json out = json::array();
  for (const auto& e : shape) out.push_back(withNumbers(e, v, i, whole));
  return out;
}

json parsedOr(const std::string& text, const json& fallback) {
  try {
    return json::parse(text);
  } catch (const json::exception&) {
    return fallback;
  }
}

json sessionObject(const AppState& s) {
  return json::parse(sessionToJson(s));
}

// Leaves of a session (objects walked, arrays whole) as path -> compact JSON.
void leaves(const json& j, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object())
      leaves(*it, path, out);
    else
      out[path] = it->dump();
  }
}

// Settings a key never records: the animation itself, the view shown, the session's version, the clocks.
bool keyable(const std::string& path) {
  auto endsWith = [&](const char* tail) {
    const std::string t(tail);
    return path.size() >= t.size() && path.compare(path.size() - t.size(), t.size(), t) == 0;
  };
  return path.rfind("animation", 0) != 0 && path != "view" && path != "version" && !endsWith("shadertoy.time") &&
         path != "timeline.playing";
}

// The key of a track at time t (a new one in time order where none is that close).
void setKey(AnimationTrack& tr, double t, const std::string& value) {
  for (auto& k : tr.keys)
    if (std::abs(k.time - t) < 1e-6) {
      k.value = value;
      return;
    }
  tr.keys.push_back({t, value});
  std::stable_sort(tr.keys.begin(), tr.keys.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
}

AnimationTrack& trackFor(AnimationSettings& a, const std::string& key) {
  for (auto& tr : a.tracks)
    if (tr.key == key) return tr;
  a.tracks.emplace_back().key = key;
  return a.tracks.back();
}
}  // namespace

double animationLength(const AnimationSettings& a) {
  if (a.duration > 0.0f) return a.duration;
  double last = 0.0;
  for (const auto& tr : a.tracks)
    if (!tr.keys.empty()) last = std::max(last, tr.keys.back().time);
  return last;
}

std::string trackValueAt(const AnimationTrack& track, double t, bool whole) {
  if (track.keys.empty()) return "null";
  std::vector<double> times;
  std::vector<std::vector<double>> values;
  json shape;
  bool numeric = track.interp != anim::Interp::Step, ignored = true;
  for (const auto& k : track.keys) {
    times.push_back(k.time);
    if (!numeric) continue;
    const json x = parsedOr(k.value, json());
    std::vector<double> v;
    numeric = numbersOf(x, v, ignored) && (values.empty() || shapeOf(x) == shape);
    if (numeric && values.empty()) shape = shapeOf(x);
    values.push_back(std::move(v));
  }
  if (!numeric) return track.keys[static_cast<size_t>(anim::segmentAt(times, t).index)].value;
  const std::vector<double> v = anim::interpolate(times, values, track.interp, track.ease, t);
  size_t i = 0;
  return withNumbers(shape, v, i, whole).dump();
}

namespace {
// A 3-vector key value, false where it is none.
bool vec3Of(const std::string& text, glm::dvec3& out) {
  const json x = parsedOr(text, json());
  if (!x.is_array() || x.size() != 3 || !x[0].is_number() || !x[1].is_number() || !x[2].is_number()) return false;
  out = {x[0].get<double>(), x[1].get<double>(), x[2].get<double>()};
  return true;
}

// ParaView's camera (raycaster.cameraPosition) moves on the sphere about the focal point, not on the chord: the
// offset from the focal point at each key's time turns by slerp and its length is interpolated linearly (the focal
// point's own track, or its value, gives the centre). False where the keys are not 3-vectors (then they stay linear).
bool cameraOnSphere(const AnimationTrack& tr, const AnimationTrack* focal, glm::dvec3 focalValue, double t,
                    glm::dvec3& out) {
  if (tr.interp == anim::Interp::Step || tr.keys.size() < 2) return false;
  std::vector<double> times;
  for (const auto& k : tr.keys) times.push_back(k.time);
  const anim::Segment seg = anim::segmentAt(times, t);
  if (seg.u == 0.0 || seg.index + 1 >= static_cast<int>(tr.keys.size())) return false;
  auto focalAt = [&](double when) {
    glm::dvec3 f = focalValue;
    if (focal) vec3Of(trackValueAt(*focal, when), f);
    return f;
  };
  glm::dvec3 p0, p1;
  const auto& k0 = tr.keys[static_cast<size_t>(seg.index)];
  const auto& k1 = tr.keys[static_cast<size_t>(seg.index) + 1];
  if (!vec3Of(k0.value, p0) || !vec3Of(k1.value, p1)) return false;
  const glm::dvec3 o0 = p0 - focalAt(k0.time), o1 = p1 - focalAt(k1.time);
  const double r0 = glm::length(o0), r1 = glm::length(o1), u = anim::ease(tr.ease, seg.u);
  if (r0 <= 0.0 || r1 <= 0.0) return false;
  const glm::dvec3 a = o0 / r0, b = o1 / r1;
  const double angle = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
  const glm::dvec3 dir =
      angle < 1e-9 ? a : (std::sin((1.0 - u) * angle) * a + std::sin(u * angle) * b) / std::sin(angle);
  out = focalAt(t) + dir * (r0 + u * (r1 - r0));
  return true;
}

const AnimationTrack* trackNamed(const AnimationSettings& a, const std::string& key) {
  for (const auto& tr : a.tracks)
    if (tr.key == key && !tr.keys.empty()) return &tr;
  return nullptr;
}
}  // namespace

std::string sessionJsonAt(const AppState& s, double t) {
  json j = sessionObject(s);
  const glm::vec3 focal = s.a().raycaster.focalPoint;  // before any track moves it: the centre when none does
  for (const auto& tr : s.animation.tracks) {
    json* at = find(j, tr.key);
    if (!at || tr.keys.empty()) continue;
    glm::dvec3 p;
    if (tr.key == "raycaster.cameraPosition" &&
        cameraOnSphere(tr, trackNamed(s.animation, "raycaster.focalPoint"), glm::dvec3(focal), t, p)) {
      *at = json::array({p.x, p.y, p.z});
      continue;
    }
    std::vector<double> ignored;
    bool whole = true;  // an integer setting (the frame of a series, a count) stays whole
    whole = numbersOf(*at, ignored, whole) && whole;
    *at = parsedOr(trackValueAt(tr, t, whole), *at);
  }
  j.erase("animation");
  return j.dump(2) + "\n";
}

AppState stateAt(const AppState& s, double t, std::vector<std::string>& warnings) {
  AppState out = s;
  sessionFromJson(sessionJsonAt(s, t), "animation", out, warnings);
  return out;
}

std::vector<std::string> animationProblems(const AppState& s) {
  std::vector<std::string> out;
  json base = sessionObject(s);
  base.erase("animation");
  for (const auto& tr : s.animation.tracks) {
    const std::string name = "animation track '" + tr.key + "'";
    if (!find(base, tr.key)) {
      out.push_back(name + ": no such session key (a dotted path such as raycaster.azimuth)");
      continue;
    }
    for (size_t i = 0; i < tr.keys.size(); ++i) {
      const AnimationKey& k = tr.keys[i];
      char when[48];
      std::snprintf(when, sizeof when, " at %g s: ", k.time);
      if (!std::isfinite(k.time) || k.time < 0.0 || (i > 0 && k.time < tr.keys[i - 1].time)) {
        out.push_back(name + when + "key times must be finite, >= 0 and in order");
        continue;
      }
      json j = base;
      const json value = parsedOr(k.value, json::value_t::discarded);
      if (value.is_discarded()) {
        out.push_back(name + when + "the value is not JSON: " + k.value);
        continue;
      }
      *find(j, tr.key) = value;
      AppState probe = s;
      std::vector<std::string> warnings;
      sessionFromJson(j.dump(), "animation", probe, warnings);
      for (const auto& w : warnings) out.push_back(name + when + w);
    }
  }
  return out;
}

std::vector<std::string> addKeyframe(AnimationSettings& a, const AppState& before, double beforeTime,
                                     const AppState& now, double t) {
  std::map<std::string, std::string> was, is;
  leaves(sessionObject(before), "", was);
  leaves(sessionObject(now), "", is);
  std::vector<std::string> keyed;
  for (const auto& [path, value] : is) {
    const auto old = was.find(path);
    if (!keyable(path) || old == was.end() || old->second == value) continue;
    // B's settings that equal A's follow A (the shared camera): A's track moves both.
    if (const auto a = is.find(path.substr(std::min(path.size(), sizeof("compare.b.") - 1)));
        path.rfind("compare.b.", 0) == 0 && a != is.end() && a->second == value)
      continue;
    AnimationTrack& tr = trackFor(a, path);
    if (tr.keys.empty() && std::abs(t - beforeTime) > 1e-6) setKey(tr, beforeTime, old->second);
    setKey(tr, t, value);
    keyed.push_back(path);
  }
  return keyed;
}

void addSweepPreset(AnimationSettings& a, const std::string& key, double from, double to, double seconds) {
  AnimationTrack& tr = trackFor(a, key);
  tr.keys = {{0.0, json(from).dump()}, {seconds, json(to).dump()}};
  tr.interp = anim::Interp::Linear;
  if (a.duration < seconds) a.duration = static_cast<float>(seconds);
}

void addOrbitPreset(AppState& s, double seconds) {
  const double az = s.a().raycaster.azimuth;
  addSweepPreset(s.animation, "raycaster.azimuth", az, az + 360.0, seconds);
}

namespace {
// The frames of the session's series, if its volume names one of several frames (1 otherwise).
size_t seriesFrames(const app::AppState& s) {
  try {
    return io::openSeries(s.a().raycaster.volume).size();
  } catch (const Error&) {
    return 1;  // not a series (or unreadable: the first frame's read says why)
  }
}

}  // namespace

Animation prepareAnimation(AppState s, const std::string& name, double duration, int fps,
                           std::vector<std::string>& more, const std::string& durationOption) {
  auto problems = animationProblems(s);
  if (!problems.empty()) {
    more.assign(problems.begin() + 1, problems.end());
    throw Error(name, problems[0]);
  }
  const size_t frames = seriesFrames(s);
  bool framePlayed = false;
  for (const auto& tr : s.animation.tracks) framePlayed = framePlayed || tr.key == "raycaster.frame";
  Animation a;
  a.seconds = duration > 0.0                       ? duration
              : animationLength(s.animation) > 0.0 ? animationLength(s.animation)
              : frames > 1                         ? static_cast<double>(frames) / s.timeline.framesPerSecond
                                                   : 0.0;
  if (a.seconds <= 0.0)
    throw Error(name, "nothing moves: no keyframes (add them in the Keyframes panel) and no series; give " +
                          durationOption + " for a still movie");
  if (frames > 1 && !framePlayed) {
    AnimationTrack& tr = s.animation.tracks.emplace_back();
    tr.key = "raycaster.frame";
    tr.interp = anim::Interp::Step;
    for (size_t k = 0; k < frames; ++k)
      tr.keys.push_back({a.seconds * static_cast<double>(k) / static_cast<double>(frames), std::to_string(k)});
  }
  a.frames = std::max(1, static_cast<int>(std::lround(a.seconds * fps)));
  a.state = std::move(s);
  return a;
}

std::vector<RaycasterSettings> volumeViews(const Animation& a, Side side) {
  std::vector<RaycasterSettings> out;
  std::vector<std::string> warnings;  // the values were checked by prepareAnimation
  for (int k = 0; k < a.frames; ++k) out.push_back(stateAt(a.state, a.timeOf(k), warnings).side(side).raycaster);
  return out;
}

}  // namespace vislab::app
