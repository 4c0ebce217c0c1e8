#include "vislab/util/simplify.h"

#include <algorithm>
#include <utility>

namespace vislab::util {

namespace {
// Distance from p to the segment ab.
float segmentDistance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 d = b - a;
  const float len2 = glm::dot(d, d);
  const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, d) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * d));
}
}  // namespace

std::vector<glm::vec2> simplifyPolyline(const std::vector<glm::vec2>& points, float tolerance) {
  const size_t n = points.size();
  if (n < 3) return points;
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  std::vector<std::pair<size_t, size_t>> stack = {{0, n - 1}};  // an explicit stack: lines may be long
  while (!stack.empty()) {
    const auto [first, last] = stack.back();
    stack.pop_back();
    float worst = -1.0f;
    size_t at = first;
    for (size_t i = first + 1; i < last; ++i) {
      const float d = segmentDistance(points[i], points[first], points[last]);
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (worst > tolerance) {
      keep[at] = 1;
      stack.push_back({first, at});
      stack.push_back({at, last});
    }
  }
  std::vector<glm::vec2> out;
  for (size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(points[i]);
  return out;
}

}  // namespace vislab::util
