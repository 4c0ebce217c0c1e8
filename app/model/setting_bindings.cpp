#include "model/setting_bindings.h"

#include <algorithm>

#include "vislab/render/settings_fields.h"

namespace vislab::app {

namespace {
// The rows stored as elements of one session key ("material": ambient, diffuse, specular, specularPower), in
// element order, at most four (a GLSL vector's size).
std::vector<float> arrayKeyValues(const std::string& key, const render::RenderSettings& r) {
  std::vector<float> out;
  for (int index = 0; index < 4; ++index)
    for (const auto& f : render::renderFields())
      if (f.key == key && f.index == index) out.push_back(static_cast<float>(f.get(r).v[0]));
  return out;
}
}  // namespace

std::vector<float> settingUniform(const glsl::Annotation& a, const render::RenderSettings& r) {
  const auto* f = fields::find(render::renderFields(), a.setting);
  if (!f) return a.choices.empty() ? arrayKeyValues(a.setting, r) : std::vector<float>{};
  const fields::Value v = f->get(r);
  if (!a.choices.empty()) {
    const auto it = std::find(a.choices.begin(), a.choices.end(), fields::formatValue(*f, v));
    return {it == a.choices.end() ? 0.0f : static_cast<float>(it - a.choices.begin())};
  }
  std::vector<float> out;
  for (int i = 0; i < v.n; ++i) out.push_back(static_cast<float>(v.v[i]));
  return out;
}

bool settingDefined(const glsl::Annotation& a, const render::RenderSettings& r) {
  const auto* f = fields::find(render::renderFields(), a.setting);
  if (!f) return false;
  const fields::Value v = f->get(r);
  if (a.choices.empty()) return v.v[0] != 0.0;
  return std::find(a.choices.begin(), a.choices.end(), fields::formatValue(*f, v)) != a.choices.end();
}

std::map<std::string, bool> shaderToggles(const std::vector<glsl::Annotation>& annotations,
                                          const std::map<std::string, bool>& chosen, const render::RenderSettings& r) {
  std::map<std::string, bool> out = chosen;
  for (const auto& a : annotations)
    if (a.kind == glsl::AnnotationKind::Setting && a.type == "define") out[a.name] = settingDefined(a, r);
  return out;
}

}  // namespace vislab::app
