#pragma once
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace vislab::tf {

// One control point of a 1D transfer function: a value in data units and its RGBA.
struct ControlPoint {
  float value;     // data value
  glm::vec4 rgba;  // colour and opacity, each in [0, 1]
  bool operator==(const ControlPoint& o) const { return value == o.value && rgba == o.rgba; }
};

// A 1D transfer function: RGBA interpolated linearly between control points (sorted by value, ties
// kept in order so two points at one value make a step), constant beyond the first and last point.
class TransferFunction1D {
 public:
  TransferFunction1D() = default;
  // Sorts the points (stable) and clamps colour and opacity to [0, 1]. No points: transparent black.
  explicit TransferFunction1D(std::vector<ControlPoint> points);
  // The course default over [a, max] with a = 0 (a = the minimum where the whole range is below 0, so an
  // all-negative volume gets a ramp, not a white box): (a, black, 0), (a + 0.7 (max - a), grey 0.7, 0.03),
  // (max, white, 1).
  static TransferFunction1D courseDefault(float minValue, float maxValue);
  // A starting TF from a value histogram: transparent below the most common (background) value,
  // rising opacity over the upper 60 % of the rest, colours from blue to white.
  static TransferFunction1D fromHistogram(const std::vector<double>& counts, float lo, float hi);
  glm::vec4 evaluate(float value) const;
  const std::vector<ControlPoint>& points() const { return points_; }

 private:
  std::vector<ControlPoint> points_;
};

// A lookup table of a TF over [lo, hi] with n entries (entry k at lo + k (hi - lo) / (n - 1)), read with
// linear interpolation: what the ray casters (CPU and GPU) use per sample.
struct TfTable {
  float lo = 0.0f, hi = 1.0f;
  std::vector<glm::vec4> entries;
  glm::vec4 lookup(float v) const;
  // Largest opacity of the table over [a, b] (for empty-space skipping).
  float maxOpacity(float a, float b) const;
  // The entries that values in [a, b] interpolate between: first and last index (entries not empty).
  std::pair<int, int> entryRange(float a, float b) const;
  // The largest value v with opacity 0 on everything up to v (the leading run of transparent entries; values
  // below lo read the first entry): lowest() when the first entry is not transparent, max() when none is opaque.
  float transparentBelow() const;
};
TfTable makeTable(const TransferFunction1D& tf, float lo, float hi, int n = 1024);

// TF JSON: {"points": [[value, r, g, b, a], ...]}. Throws vislab::Error(name, why) on bad input.
TransferFunction1D parseTf(const std::string& text, const std::string& name);
std::string tfToJson(const TransferFunction1D& tf);
TransferFunction1D readTfFile(const std::string& path);

}  // namespace vislab::tf
