#include "vislab/render/settings.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "vislab/render/render_modes.h"
#include "vislab/render/volume_camera.h"
#include "vislab/util/error.h"

namespace vislab::render {

const fields::EnumNames& modeNames() {
  static const std::vector<const char*> names = [] {
    std::vector<const char*> n;
    for (const ModeRow& m : modeTable()) n.push_back(m.name);
    return n;
  }();
  static const std::vector<const char*> labels = [] {
    std::vector<const char*> n;
    for (const ModeRow& m : modeTable()) n.push_back(m.label);
    return n;
  }();
  static const fields::EnumNames enumNames{names, labels};
  return enumNames;
}

const fields::EnumNames& shadingNames() {
  static constexpr const char* kNames[] = {"none", "phong", "gooch", "blinn-phong"};
  static_assert(std::size(kNames) == static_cast<size_t>(Shading::BlinnPhong) + 1, "a name per value, in order");
  static constexpr const char* kLabels[] = {"none", "Phong", "Gooch", "Blinn-Phong"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}

const char* modeName(Mode m) {
  return modeNames().name(static_cast<int>(m));
}

Mode modeFromName(const std::string& s) {
  const int i = modeNames().find(s);
  if (i < 0) throw Error("--mode " + s, "choose " + modeNames().choices());
  return static_cast<Mode>(i);
}

const char* shadingName(Shading s) {
  return shadingNames().name(static_cast<int>(s));
}

bool visibleRange(const Ray& r, const RenderSettings& s, glm::vec3 hi, float& t0, float& t1) {
  const glm::vec3 lo = glm::clamp(s.cropMin, 0.0f, 1.0f) * hi, up = glm::clamp(s.cropMax, 0.0f, 1.0f) * hi;
  if (!intersectBox(r, glm::min(lo, up), glm::max(lo, up), t0, t1)) return false;
  if (!s.clip || glm::length(s.clipNormal) < 1e-6f) return true;
  // Removed where dot(p - c, n) > offset; along the ray f(t) = f(0) + t dot(d, n).
  const glm::vec3 n = glm::normalize(s.clipNormal);
  const float f0 = glm::dot(r.origin - 0.5f * hi, n) - s.clipOffset, dn = glm::dot(r.direction, n);
  if (std::fabs(dn) < 1e-12f) return f0 <= 0.0f;
  const float tc = -f0 / dn;
  if (dn > 0.0f)
    t1 = std::min(t1, tc);
  else
    t0 = std::max(t0, tc);
  return t0 <= t1;
}

}  // namespace vislab::render
