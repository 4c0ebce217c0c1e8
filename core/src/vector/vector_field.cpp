#include "vislab/vector/vector_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "vislab/util/error.h"

namespace vislab::vector {

namespace {
// floor(x) for a finite x well inside the int range, without a call: the baseline x86-64 has no instruction that
// rounds a double down, and this runs twice for every integrator stage.
inline int floorInt(double x) {
  const int i = static_cast<int>(x);
  return i - (x < static_cast<double>(i) ? 1 : 0);
}

// i mod n in [0, n) without an integer division (unwrapped periodic lines leave [0, n) for good).
inline int wrapInt(int i, int n, double inverse) {
  if (i >= 0 && i < n) return i;
  int r = i - n * floorInt(static_cast<double>(i) * inverse);
  r = r >= n ? r - n : r;
  return r < 0 ? r + n : r;
}
}  // namespace

glm::dvec2 sampleBilinear(const VectorGrid& v, glm::dvec2 p, bool periodic) {
  if (v.empty()) return glm::dvec2(0.0);
  constexpr double kFar = 1e9;  // beyond (and NaN): no cell, and no valid int either
  if (!(std::abs(p.x) < kFar && std::abs(p.y) < kFar)) return glm::dvec2(std::numeric_limits<double>::quiet_NaN());
  if (!periodic) p = glm::clamp(p, glm::dvec2(0.0), glm::dvec2(v.width - 1, v.height - 1));
  const int x0 = floorInt(p.x), y0 = floorInt(p.y);
  const double ax = p.x - x0, ay = p.y - y0;
  // The four corners' columns and rows, wrapped (or clamped) once each: this runs for every integrator stage.
  int xa = x0, ya = y0, xb = x0 + 1, yb = y0 + 1;
  if (periodic) {
    xa = wrapInt(x0, v.width, 1.0 / v.width), ya = wrapInt(y0, v.height, 1.0 / v.height);
    xb = xa + 1 == v.width ? 0 : xa + 1, yb = ya + 1 == v.height ? 0 : ya + 1;
  } else {
    xb = std::min(xb, v.width - 1), yb = std::min(yb, v.height - 1);
  }
  const glm::vec2* r0 = &v.data[static_cast<size_t>(ya) * v.width];
  const glm::vec2* r1 = &v.data[static_cast<size_t>(yb) * v.width];
  const glm::dvec2 lower = glm::mix(glm::dvec2(r0[xa]), glm::dvec2(r0[xb]), ax);
  const glm::dvec2 upper = glm::mix(glm::dvec2(r1[xa]), glm::dvec2(r1[xb]), ax);
  return glm::mix(lower, upper, ay);
}

glm::vec2 sampleBilinear(const VectorGrid& v, glm::vec2 p, bool periodic) {
  return glm::vec2(sampleBilinear(v, glm::dvec2(p), periodic));
}

float sampleBilinear(const field::ScalarGrid& g, glm::vec2 p, bool periodic) {
  if (g.empty()) return 0.0f;
  if (!periodic) p = glm::clamp(p, glm::vec2(0.0f), glm::vec2(g.width - 1, g.height - 1));
  const float fx = std::floor(p.x), fy = std::floor(p.y), ax = p.x - fx, ay = p.y - fy;
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  auto at = [&](int x, int y) {
    return periodic ? g.atWrap(x, y) : g.at(std::min(x, g.width - 1), std::min(y, g.height - 1));
  };
  const float lower = at(x0, y0) + ax * (at(x0 + 1, y0) - at(x0, y0));
  const float upper = at(x0, y0 + 1) + ax * (at(x0 + 1, y0 + 1) - at(x0, y0 + 1));
  return lower + ay * (upper - lower);
}

bool insideDomain(const VectorGrid& v, glm::dvec2 p, bool periodic) {
  if (periodic) return std::isfinite(p.x) && std::isfinite(p.y);
  return p.x >= 0.0 && p.y >= 0.0 && p.x <= v.width - 1.0 && p.y <= v.height - 1.0;
}

namespace {
// f(v at x, y; the neighbours' differences dv/dx and dv/dy) for every cell.
template <typename F>
field::ScalarGrid derive(const VectorGrid& v, F f) {
  field::ScalarGrid out(v.width, v.height);
  for (int y = 0; y < v.height; ++y)
    for (int x = 0; x < v.width; ++x) {
      const glm::vec2 dx = 0.5f * (v.atWrap(x + 1, y) - v.atWrap(x - 1, y));
      const glm::vec2 dy = 0.5f * (v.atWrap(x, y + 1) - v.atWrap(x, y - 1));
      out.at(x, y) = f(v.at(x, y), dx, dy);
    }
  return out;
}
}  // namespace

field::ScalarGrid magnitude(const VectorGrid& v) {
  return derive(v, [](glm::vec2 c, glm::vec2, glm::vec2) { return glm::length(c); });
}
field::ScalarGrid vorticity(const VectorGrid& v) {
  return derive(v, [](glm::vec2, glm::vec2 dx, glm::vec2 dy) { return dx.y - dy.x; });
}
field::ScalarGrid divergence(const VectorGrid& v) {
  return derive(v, [](glm::vec2, glm::vec2 dx, glm::vec2 dy) { return dx.x + dy.y; });
}
field::ScalarGrid angle(const VectorGrid& v) {
  return derive(v, [](glm::vec2 c, glm::vec2, glm::vec2) { return std::atan2(c.y, c.x); });
}

VectorGrid fromArray(const std::vector<size_t>& shape, const std::vector<float>& data, const std::string& name) {
  if (shape.size() != 3 || shape[2] != 2 || shape[0] == 0 || shape[1] == 0)
    throw Error(name, "expected a float array of shape (H, W, 2) holding (vx, vy) per cell");
  VectorGrid v(static_cast<int>(shape[1]), static_cast<int>(shape[0]));
  for (size_t i = 0; i < v.data.size(); ++i) v.data[i] = {data[2 * i], data[2 * i + 1]};
  return v;
}

}  // namespace vislab::vector
