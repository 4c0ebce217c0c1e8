#include "vislab/tf/preset_tf.h"

#include <algorithm>
#include <cmath>

#include "vislab/util/error.h"

namespace vislab::tf {

namespace {
// x of [a, b] onto [lo, hi] (the middle of it when the span is empty).
float rescale(double x, double a, double b, float lo, float hi) {
  if (!(b > a)) return 0.5f * (lo + hi);
  return static_cast<float>(lo + (x - a) / (b - a) * (hi - lo));
}

float gap(const color::Rgb& a, const color::Rgb& b) {
  return std::max({std::fabs(a.r - b.r), std::fabs(a.g - b.g), std::fabs(a.b - b.b)});
}

// Nodes between x0 (colour c0, already added) and x1 until the straight RGB line stays within a quarter of 1/255 of
// the preset at the quarter points; then x1.
void subdivide(const color::Preset& p, double x0, color::Rgb c0, double x1, color::Rgb c1, int depth,
               std::vector<std::pair<double, color::Rgb>>& out) {
  bool straight = true;
  for (double f : {0.25, 0.5, 0.75}) {
    const float t = static_cast<float>(f);
    const color::Rgb line{c0.r + (c1.r - c0.r) * t, c0.g + (c1.g - c0.g) * t, c0.b + (c1.b - c0.b) * t};
    straight = straight && gap(color::presetColorAt(p, x0 + (x1 - x0) * f), line) <= 0.25f / 255.0f;
  }
  if (!straight && depth < 12) {
    const double xm = 0.5 * (x0 + x1);
    const color::Rgb cm = color::presetColorAt(p, xm);
    subdivide(p, x0, c0, xm, cm, depth + 1, out);
    subdivide(p, xm, cm, x1, c1, depth + 1, out);
    return;
  }
  out.push_back({x1, c1});
}

// The colour nodes in the preset's units: its nodes, subdivided where the colour space is not RGB; Step presets as
// steps (the colour of node i over (x_i-1, x_i]: two points at x_i-1).
std::vector<std::pair<double, color::Rgb>> colourNodes(const color::Preset& p) {
  std::vector<std::pair<double, color::Rgb>> out;
  const auto& v = p.rgbPoints;
  const bool step = p.space == color::PresetSpace::Step, rgb = p.space == color::PresetSpace::Rgb;
  for (size_t i = 0; i < v.size(); i += 4) {
    const color::Rgb c = color::presetColorAt(p, v[i]);
    if (i == 0) {
      out.push_back({v[i], c});
    } else if (step) {
      out.push_back({v[i - 4], c});
      out.push_back({v[i], c});
    } else if (rgb) {
      out.push_back({v[i], c});
    } else {
      subdivide(p, v[i - 4], out.back().second, v[i], c, 0, out);
    }
  }
  return out;
}
}  // namespace

TransferFunction1D tfFromPreset(const color::Preset& p, float lo, float hi, const TransferFunction1D* opacity) {
  if (p.categorical())
    throw Error("preset '" + p.name + "'", "is categorical (colours for labels): use it in the Colormap panel");
  std::vector<ControlPoint> points;
  for (const auto& [x, c] : colourNodes(p)) points.push_back({rescale(x, p.lo(), p.hi(), lo, hi), {c.r, c.g, c.b, 0}});
  // The opacity nodes, rescaled from their own range (ParaView rescales colours and opacities to the data
  // separately), where no colour node is: their colour from the colour points (a step stays a step).
  const double pa = p.points.empty() ? 0.0 : p.points.front(),
               pb = p.points.empty() ? 1.0 : p.points[p.points.size() - 4];
  const TransferFunction1D colours(points);
  const float tol = 1e-6f * std::max(1.0f, std::fabs(hi - lo));
  for (size_t i = 0; i < p.points.size(); i += 4) {
    const float value = rescale(p.points[i], pa, pb, lo, hi);
    if (std::none_of(points.begin(), points.end(),
                     [&](const ControlPoint& c) { return std::fabs(c.value - value) < tol; }))
      points.push_back({value, colours.evaluate(value)});
  }
  for (auto& c : points) {
    if (!p.points.empty())
      c.rgba.w =
          static_cast<float>(color::presetOpacityAt(p, pa + (c.value - lo) / (hi > lo ? hi - lo : 1.0f) * (pb - pa)));
    else
      c.rgba.w = opacity ? opacity->evaluate(c.value).w : 1.0f;
  }
  return TransferFunction1D(std::move(points));
}

color::Preset presetFromTf(const TransferFunction1D& tf, const std::string& name) {
  color::Preset p;
  p.name = name;
  for (const auto& c : tf.points()) {
    p.rgbPoints.insert(p.rgbPoints.end(), {c.value, c.rgba.x, c.rgba.y, c.rgba.z});
    p.points.insert(p.points.end(), {c.value, c.rgba.w, 0.5, 0.0});
  }
  return p;
}

}  // namespace vislab::tf
