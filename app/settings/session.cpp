#include "settings/session.h"

#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

#include "settings/raycaster_fields.h"
#include "settings/shadertoy_fields.h"
#include "settings/view_fields.h"
#include "vislab/io/npy.h"
#include "vislab/render/settings_fields.h"
#include "vislab/util/error.h"

namespace vislab::app {

using nlohmann::json;

namespace {
json rgb(const color::Rgb& c) {
  return json::array({c.r, c.g, c.b});
}
void rgbFrom(const json& j, color::Rgb& c) {
  if (j.is_array() && j.size() == 3 && j[0].is_number() && j[1].is_number() && j[2].is_number())
    c = {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()};
}
void str(const json& j, const char* key, std::string& out) {
  if (j.contains(key) && j[key].is_string()) out = j[key].get<std::string>();
}
const json& sub(const json& j, const char* key) {
  static const json empty = json::object();
  return j.contains(key) && j[key].is_object() ? j[key] : empty;
}

// A field's value as JSON: enums by name, bools as booleans, vectors as arrays.
template <typename S>
json fieldJson(const fields::Field<S>& f, const fields::Value& v) {
  switch (f.kind) {
    case fields::Kind::Enum:
      return f.names->name(static_cast<int>(v.v[0]));
    case fields::Kind::Bool:
      return v.v[0] != 0.0;
    case fields::Kind::Int:
      return static_cast<int>(v.v[0]);
    case fields::Kind::Float:
      return static_cast<float>(v.v[0]);
    default: {
      json a = json::array();
      for (int i = 0; i < v.n; ++i) a.push_back(static_cast<float>(v.v[i]));
      return a;
    }
  }
}

// Reads a field's JSON form into v; false with `why` when it has the wrong shape.
template <typename S>
bool fieldFrom(const fields::Field<S>& f, const json& x, fields::Value& v, std::string& why) {
  v = fields::Value{};
  v.n = fields::components(f.kind);
  if (f.kind == fields::Kind::Enum) {
    const int i = x.is_string() ? f.names->find(x.get<std::string>()) : -1;
    if (i < 0) why = x.dump() + " is not " + f.names->choices();
    v.v[0] = i;
    return i >= 0;
  }
  if (f.kind == fields::Kind::Bool) {
    if (!x.is_boolean())
      why = "expected true or false";
    else
      v.v[0] = x.get<bool>();
    return x.is_boolean();
  }
  if (v.n == 1) {
    if (!x.is_number())
      why = "expected a number";
    else
      v.v[0] = f.kind == fields::Kind::Int ? x.get<double>() : static_cast<float>(x.get<double>());
    return x.is_number();
  }
  const bool ok = x.is_array() && x.size() == static_cast<size_t>(v.n) &&
                  std::all_of(x.begin(), x.end(), [](const json& e) { return e.is_number(); });
  if (!ok) why = "expected " + std::to_string(v.n) + " numbers";
  for (int i = 0; ok && i < v.n; ++i) v.v[i] = static_cast<float>(x[i].get<double>());
  return ok;
}

// Every field of a table into object j (array-valued keys gather their elements).
template <typename S>
void writeFields(std::span<const fields::Field<S>> table, const S& s, json& j) {
  for (const auto& f : table) {
    const json x = fieldJson(f, f.get(s));
    if (f.index < 0) {
      j[f.key] = x;
      continue;
    }
    json& a = j[f.key];
    if (!a.is_array()) a = json::array();
    while (a.size() <= static_cast<size_t>(f.index)) a.push_back(0);
    a[f.index] = x;
  }
}

// Every field of a table that object j states, clamped into its range. A value of the wrong shape is
// refused and an out-of-range one clamped, each with a warning that names the key ("raycaster.gooch[4]").
template <typename S>
void readFields(std::span<const fields::Field<S>> table, const json& j, const std::string& prefix, S& s,
                std::vector<std::string>& warnings) {
  for (const auto& f : table) {
    if (!j.contains(f.key)) continue;
    const json* x = &j[f.key];
    std::string name = prefix + f.key;
    if (f.index >= 0) {
      name += "[" + std::to_string(f.index) + "]";
      if (!x->is_array() || x->size() <= static_cast<size_t>(f.index)) {
        warnings.push_back("session key '" + name + "': missing (expected an array); kept " +
                           fields::formatValue(f, f.get(s)));
        continue;
      }
      x = &(*x)[f.index];
    }
    fields::Value v;
    std::string why;
    if (!fieldFrom(f, *x, v, why)) {
      warnings.push_back("session key '" + name + "': " + why + "; kept " + fields::formatValue(f, f.get(s)));
      continue;
    }
    bool changed = false;
    v = fields::clampValue(f, v, changed);
    if (changed)
      warnings.push_back("session key '" + name + "': " + x->dump() + " is outside " + fields::rangeText(f) +
                         "; clamped to " + fields::formatValue(f, v));
    f.set(s, v);
  }
}

json raycasterJson(const RaycasterSettings& r) {
  json pts = json::array(), ws = json::array();
  for (const auto& p : r.tfPoints) pts.push_back({p.value, p.rgba.x, p.rgba.y, p.rgba.z, p.rgba.w});
  for (const auto& w : r.tf2dWidgets)
    ws.push_back({{"intensity", w.intensity},
                  {"radius", w.radius},
                  {"color", {w.color.x, w.color.y, w.color.z, w.color.w}},
                  {"shape", w.shape == tf::WidgetShape::Rectangle ? "rectangle" : "triangle"},
                  {"gradient", {w.gradientLo, w.gradientHi}},
                  {"second", {w.secondLo, w.secondHi}}});
  json j = {{"volume", r.volume},
            {"volumeArray", r.volumeArray},
            {"tf", pts},
            {"tf2d", ws},
            {"tfPath", r.tfPath},
            {"tf2dPath", r.tf2dPath},
            {"browseFolder", r.browseFolder},
            {"mesh", r.meshFile},
            {"labels", r.labels},
            {"labelTable", r.labelTable},
            {"labelsShown", r.labelsShown}};
  writeFields(render::renderFields(), r.render, j);
  writeFields(raycasterFields(), r, j);
  return j;
}

void raycasterFrom(const json& j, RaycasterSettings& r, const std::string& prefix, std::vector<std::string>& warnings) {
  str(j, "volume", r.volume);
  str(j, "volumeArray", r.volumeArray);
  readFields(render::renderFields(), j, prefix, r.render, warnings);
  readFields(raycasterFields(), j, prefix, r, warnings);
  if (j.contains("tf") && j["tf"].is_array() && j["tf"].empty()) r.tfPoints.clear();  // the course's default
  if (j.contains("tf") && j["tf"].is_array() && !j["tf"].empty()) {
    try {
      r.tfPoints = tf::parseTf(json{{"points", j["tf"]}}.dump(), "session").points();
    } catch (const Error& e) {
      warnings.push_back(std::string("session key '") + prefix + "tf' ignored: " + e.what());
    }
  }
  if (j.contains("tf2d") && j["tf2d"].is_array()) {
    try {
      r.tf2dWidgets = tf::parseTf2d(json{{"widgets", j["tf2d"]}}.dump(), "session").widgets;
    } catch (const Error& e) {
      warnings.push_back(std::string("session key '") + prefix + "tf2d' ignored: " + e.what());
    }
  }
  str(j, "tfPath", r.tfPath);
  str(j, "tf2dPath", r.tf2dPath);
  str(j, "browseFolder", r.browseFolder);
  str(j, "mesh", r.meshFile);
  str(j, "labels", r.labels);
  str(j, "labelTable", r.labelTable);
  str(j, "labelsShown", r.labelsShown);
}

json channelsJson(const std::array<ChannelSettings, 4>& cs) {
  json a = json::array();
  for (const auto& c : cs) {
    json j = {{"file", c.file}};
    writeFields(channelFields(), c, j);
    a.push_back(j);
  }
  return a;
}

void channelsFrom(const json& j, const std::string& prefix, std::array<ChannelSettings, 4>& cs,
                  std::vector<std::string>& warnings) {
  if (!j.is_array()) return;
  for (size_t i = 0; i < 4 && i < j.size(); ++i) {
    const json& c = j[i];
    if (!c.is_object()) continue;
    readFields(channelFields(), c, prefix + "channels[" + std::to_string(i) + "].", cs[i], warnings);
    str(c, "file", cs[i].file);
  }
}

json passJson(const BufferPass& b) {
  json j = {{"file", b.file}, {"channels", channelsJson(b.channels)}};
  writeFields(passFields(), b, j);
  return j;
}

json buffersJson(const std::array<BufferPass, 4>& bs) {
  json a = json::array();
  for (const auto& b : bs) a.push_back(passJson(b));
  return a;
}

void passFrom(const json& b, const std::string& prefix, BufferPass& pass, std::vector<std::string>& warnings) {
  if (!b.is_object()) return;
  readFields(passFields(), b, prefix, pass, warnings);
  str(b, "file", pass.file);
  if (b.contains("channels")) channelsFrom(b["channels"], prefix, pass.channels, warnings);
}

json shadertoyJson(const ShadertoySettings& s) {
  json j = {{"file", s.file},
            {"uniforms", s.uniforms},
            {"toggles", s.toggles},
            {"channels", channelsJson(s.channels)},
            {"buffers", buffersJson(s.buffers)},
            {"cubeA", passJson(s.cubeA)},
            {"sound", s.soundFile}};
  writeFields(shadertoyFields(), s, j);
  return j;
}

json viewJson(const ViewSettings& s) {
  json pp = json::object(), cm = json::object(), hp = json::object(), cam = json::object(), il = json::object(),
       vf = json::object();
  writeFields(preprocessingFields(), s.preprocessing, pp);
  writeFields(colormapFields(), s.colormap, cm);
  writeFields(colorMappingFields(), s.colormap.mapping, cm);
  cm["custom"] = json::array({rgb(s.colormap.custom[0]), rgb(s.colormap.custom[1]), rgb(s.colormap.custom[2])});
  json presetColors = json::array();
  for (const auto& c : s.colormap.presetColors) presetColors.push_back(rgb(c));
  cm["preset"] = {{"name", s.colormap.presetName}, {"colors", presetColors}};
  writeFields(heightplotFields(), s.heightplot, hp);
  writeFields(orbitCameraFields(), s.heightplot.camera, cam);
  hp["camera"] = cam;
  writeFields(isolineFields(), s.isolines, il);
  writeFields(vectorFields(), s.vectors, vf);
  vf["seedPoints"] = json::array();
  for (const auto& p : s.vectors.seedPoints) vf["seedPoints"].push_back({p.x, p.y});
  il["exportPath"] = s.isolines.exportPath;
  return json{
      {"preprocessing", pp},
      {"colormap", cm},
      {"heightplot", hp},
      {"isolines", il},
      {"vectors", vf},
      {"raycaster", raycasterJson(s.raycaster)},
      {"shadertoy", shadertoyJson(s.shadertoy)},
  };
}

json animationJson(const AnimationSettings& a) {
  json j = json::object(), tracks = json::array();
  writeFields(animationFields(), a, j);
  for (const auto& tr : a.tracks) {
    json t = {{"key", tr.key}}, keys = json::array();
    writeFields(animationTrackFields(), tr, t);
    for (const auto& k : tr.keys) {
      json value;
      try {
        value = json::parse(k.value);
      } catch (const json::exception&) {
        value = k.value;  // kept as text: animationProblems names it
      }
      keys.push_back({{"t", k.time}, {"value", value}});
    }
    t["keys"] = keys;
    tracks.push_back(t);
  }
  j["tracks"] = tracks;
  return j;
}

// "session key 'NAME<what>": appended, not chained with +, which GCC 12 warns about (-Wrestrict) in this file.
std::string keyWarning(const std::string& name, const char* what) {
  std::string out = "session key '";
  out.append(name).append("'").append(what);
  return out;
}

// One track of a session's "animation": its key, interpolation and keys by time; false with a warning when malformed.
bool trackFrom(const json& t, const std::string& name, AnimationTrack& tr, std::vector<std::string>& warnings) {
  if (!t.is_object() || !t.contains("key") || !t["key"].is_string() || !t.contains("keys") || !t["keys"].is_array()) {
    warnings.push_back(keyWarning(name, R"(: expected {"key": "raycaster.azimuth", "keys": [...]}; ignored)"));
    return false;
  }
  tr.key = t["key"].get<std::string>();
  readFields(animationTrackFields(), t, name + ".", tr, warnings);
  for (const auto& k : t["keys"]) {
    if (!k.is_object() || !k.contains("t") || !k["t"].is_number() || !k.contains("value")) {
      warnings.push_back(keyWarning(name, R"(.keys: a key is {"t": SECONDS, "value": ...}; one ignored)"));
      continue;
    }
    tr.keys.push_back({k["t"].get<double>(), k["value"].dump()});
  }
  std::stable_sort(tr.keys.begin(), tr.keys.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  return true;
}

void animationFrom(const json& j, AnimationSettings& a, std::vector<std::string>& warnings) {
  readFields(animationFields(), j, "animation.", a, warnings);
  if (!j.contains("tracks") || !j["tracks"].is_array()) return;
  a.tracks.clear();
  for (size_t i = 0; i < j["tracks"].size(); ++i) {
    AnimationTrack tr;
    if (trackFrom(j["tracks"][i], "animation.tracks[" + std::to_string(i) + "]", tr, warnings))
      a.tracks.push_back(std::move(tr));
  }
}

json toJson(const AppState& s) {
  json j = viewJson(s.a());
  j["version"] = 1;
  writeFields(appFields(), s, j);
  json sim = json::object(), c = json::object();
  writeFields(simulationFields(), s.simulation, sim);
  writeFields(smokeParamsFields(), s.simulation.params, sim);
  sim["replay"] = s.simulation.replay;
  writeFields(compareFields(), s.compare, c);
  json timeline = json::object();
  writeFields(timelineFields(), s.timeline, timeline);
  j["timeline"] = timeline;
  j["animation"] = animationJson(s.animation);
  c["b"] = viewJson(s.b());
  j["simulation"] = sim;
  j["compare"] = c;
  return j;
}

// The 2D pipeline's sections, each from its tables (view_fields.h); the custom colours, the camera object
// and the export path by hand.
void pipelineFrom(const json& j, ViewSettings& s, const std::string& prefix, std::vector<std::string>& warnings) {
  readFields(preprocessingFields(), sub(j, "preprocessing"), prefix + "preprocessing.", s.preprocessing, warnings);
  const json& cm = sub(j, "colormap");
  readFields(colormapFields(), cm, prefix + "colormap.", s.colormap, warnings);
  readFields(colorMappingFields(), cm, prefix + "colormap.", s.colormap.mapping, warnings);
  if (cm.contains("custom") && cm["custom"].is_array())
    for (size_t i = 0; i < 3 && i < cm["custom"].size(); ++i) rgbFrom(cm["custom"][i], s.colormap.custom[i]);
  const json& preset = sub(cm, "preset");
  str(preset, "name", s.colormap.presetName);
  if (preset.contains("colors") && preset["colors"].is_array()) {
    s.colormap.presetColors.clear();
    for (size_t i = 0; i < preset["colors"].size() && i < 4096; ++i)
      rgbFrom(preset["colors"][i], s.colormap.presetColors.emplace_back());
  }
  const json& hp = sub(j, "heightplot");
  readFields(heightplotFields(), hp, prefix + "heightplot.", s.heightplot, warnings);
  readFields(orbitCameraFields(), sub(hp, "camera"), prefix + "heightplot.camera.", s.heightplot.camera, warnings);
  const json& il = sub(j, "isolines");
  readFields(isolineFields(), il, prefix + "isolines.", s.isolines, warnings);
  readFields(vectorFields(), sub(j, "vectors"), prefix + "vectors.", s.vectors, warnings);
  if (const json& pts = sub(j, "vectors").value("seedPoints", json::array()); pts.is_array()) {
    s.vectors.seedPoints.clear();
    for (const auto& p : pts)
      if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number())
        s.vectors.seedPoints.emplace_back(p[0].get<float>(), p[1].get<float>());
  }
  str(il, "exportPath", s.isolines.exportPath);
}

void shadertoyFrom(const json& j, ViewSettings& s, const std::string& prefix, std::vector<std::string>& warnings) {
  const json& st = sub(j, "shadertoy");
  str(st, "file", s.shadertoy.file);
  readFields(shadertoyFields(), st, prefix + "shadertoy.", s.shadertoy, warnings);
  if (st.contains("uniforms") && st["uniforms"].is_object())
    for (auto it = st["uniforms"].begin(); it != st["uniforms"].end(); ++it) {
      std::vector<float> v;
      if (it->is_array())
        for (const auto& x : *it)
          if (x.is_number()) v.push_back(x.get<float>());
      if (!v.empty() && v.size() <= 4) s.shadertoy.uniforms[it.key()] = v;
    }
  if (st.contains("toggles") && st["toggles"].is_object())
    for (auto it = st["toggles"].begin(); it != st["toggles"].end(); ++it)
      if (it->is_boolean()) s.shadertoy.toggles[it.key()] = it->get<bool>();
  if (st.contains("channels")) channelsFrom(st["channels"], prefix + "shadertoy.", s.shadertoy.channels, warnings);
  if (st.contains("buffers") && st["buffers"].is_array())
    for (size_t i = 0; i < 4 && i < st["buffers"].size(); ++i)
      passFrom(st["buffers"][i], prefix + "shadertoy.buffers[" + std::to_string(i) + "].", s.shadertoy.buffers[i],
               warnings);
  if (st.contains("cubeA")) passFrom(st["cubeA"], prefix + "shadertoy.cubeA.", s.shadertoy.cubeA, warnings);
  str(st, "sound", s.shadertoy.soundFile);
}

void viewFrom(const json& j, ViewSettings& s, const std::string& prefix, std::vector<std::string>& warnings) {
  pipelineFrom(j, s, prefix, warnings);
  raycasterFrom(sub(j, "raycaster"), s.raycaster, prefix + "raycaster.", warnings);
  shadertoyFrom(j, s, prefix, warnings);
}

void fromJson(const json& j, AppState& s, std::vector<std::string>& warnings) {
  readFields(appFields(), j, "", s, warnings);
  const json& sim = sub(j, "simulation");
  readFields(simulationFields(), sim, "simulation.", s.simulation, warnings);
  readFields(smokeParamsFields(), sim, "simulation.", s.simulation.params, warnings);
  str(sim, "replay", s.simulation.replay);
  s.simulation.params.dim = smoke::sanitizeDim(s.simulation.params.dim);
  viewFrom(j, s.a(), "", warnings);
  readFields(timelineFields(), sub(j, "timeline"), "timeline.", s.timeline, warnings);
  animationFrom(sub(j, "animation"), s.animation, warnings);
  const json& c = sub(j, "compare");
  readFields(compareFields(), c, "compare.", s.compare, warnings);
  if (c.contains("b") && c["b"].is_object()) {
    s.b() = s.a();  // B = A, then what the session says B changes
    viewFrom(c["b"], s.b(), "compare.b.", warnings);
  }
  shareCameraAndTime(s.a(), s.b());
}

// Leaves of a JSON object as dotted paths -> compact values.
void flatten(const json& j, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object() && !it->empty())
      flatten(*it, path, out);
    else
      out[path] = it->is_string() ? it->get<std::string>() : it->dump();
  }
}

// Keys of `in` that `ref` does not know, as dotted paths.
void unknownKeys(const json& in, const json& ref, const std::string& prefix, std::vector<std::string>& out) {
  for (auto it = in.begin(); it != in.end(); ++it) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (!ref.contains(it.key()))
      out.push_back("unknown session key '" + path + "' ignored");
    else if (it->is_object() && ref[it.key()].is_object() && it.key() != "uniforms" && it.key() != "toggles")
      unknownKeys(*it, ref[it.key()], path, out);
  }
}
}  // namespace

std::vector<std::string> settingsDifferences(const ViewSettings& a, const ViewSettings& b, ViewKind view) {
  const std::vector<std::string> sections = viewSections(view);
  ViewSettings shared = b;
  shareCameraAndTime(a, shared);
  const json ja = viewJson(a), jb = viewJson(shared);
  std::vector<std::string> out;
  for (const auto& sec : sections) {
    std::map<std::string, std::string> fa, fb;
    flatten(ja[sec], sec, fa);
    flatten(jb[sec], sec, fb);
    auto shortValue = [](std::string v) { return v.size() > 40 ? v.substr(0, 37) + "..." : v; };
    for (const auto& [key, va] : fa) {
      const auto it = fb.find(key);
      const std::string vb = it == fb.end() ? "-" : it->second;
      if (va != vb) out.push_back(key + ": " + shortValue(va) + " | " + shortValue(vb));
    }
    for (const auto& [key, vb] : fb)
      if (!fa.count(key)) out.push_back(key + ": - | " + shortValue(vb));
  }
  return out;
}

std::string sessionToJson(const AppState& s) {
  return toJson(s).dump(2) + "\n";
}

void sessionFromJson(const std::string& text, const std::string& name, AppState& s,
                     std::vector<std::string>& warnings) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(name, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw Error(name, "a session must be a JSON object");
  unknownKeys(j, toJson(s), "", warnings);
  fromJson(j, s, warnings);
}

void saveSession(const std::string& path, const AppState& s) {
  const std::string text = sessionToJson(s);
  io::writeFileAtomic(path, text.data(), text.size());
}

void loadSession(const std::string& path, AppState& s, std::vector<std::string>& warnings) {
  const auto bytes = io::readFileBytes(path);
  sessionFromJson(std::string(bytes.begin(), bytes.end()), path, s, warnings);
}

}  // namespace vislab::app
