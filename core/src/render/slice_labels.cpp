#include "vislab/render/slice_labels.h"

#include <algorithm>
#include <cmath>

namespace vislab::render {

std::vector<glm::vec4> labelColors(std::span<const volume::Label> labels) {
  std::vector<glm::vec4> out;
  out.reserve(labels.size());
  for (const auto& l : labels) out.emplace_back(l.color, l.visible ? l.opacity : 0.0f);
  return out;
}

void planeSteps(glm::vec3 n, glm::vec3& u, glm::vec3& w) {
  n = glm::normalize(n);
  const glm::vec3 a = glm::abs(n);
  const int least = a.x <= a.y && a.x <= a.z ? 0 : a.y <= a.z ? 1 : 2;
  glm::vec3 axis(0.0f);
  axis[least] = 1.0f;
  u = glm::normalize(glm::cross(n, axis));
  w = glm::cross(n, u);
}

glm::vec4 sliceLabelColor(const SliceLabels& l, glm::vec3 p, glm::vec3 u, glm::vec3 w) {
  if (!l.indices || l.overlay == LabelOverlay::None || l.indices->empty()) return glm::vec4(0.0f);
  const volume::Volume& v = *l.indices;
  const glm::ivec3 i = glm::clamp(glm::ivec3(glm::round(p)), glm::ivec3(0), v.dims - 1);
  const int k = static_cast<int>(v.at(i.x, i.y, i.z));
  if (k < 1 || k > static_cast<int>(l.colors.size())) return glm::vec4(0.0f);
  bool border = false;
  for (const glm::vec3 step : {u, -u, w, -w}) {
    const glm::ivec3 n = glm::ivec3(glm::round(p + step));
    if (glm::any(glm::lessThan(n, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(n, v.dims))) continue;
    if (static_cast<int>(v.at(n.x, n.y, n.z)) != k) border = true;  // the grid's edge is no border
  }
  const glm::vec4 c = l.colors[static_cast<size_t>(k - 1)];
  const bool outline = border && (l.overlay == LabelOverlay::Outline || l.overlay == LabelOverlay::Both);
  const bool fill = l.overlay == LabelOverlay::Fill || l.overlay == LabelOverlay::Both;
  const float a = outline ? c.w : fill ? l.fill * c.w : 0.0f;
  return {glm::vec3(c), std::clamp(a, 0.0f, 1.0f)};
}

}  // namespace vislab::render
