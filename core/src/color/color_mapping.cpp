#include "vislab/color/color_mapping.h"

#include <algorithm>
#include <cmath>

namespace vislab::color {

const fields::EnumNames& scalingNames() {
  static constexpr const char* kNames[] = {"linear", "log"};
  static_assert(std::size(kNames) == static_cast<size_t>(Scaling::Log) + 1, "a name per value, in order");
  static constexpr const char* kLabels[] = {"linear", "logarithmic"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}

float normalizedPosition(const ColorMapping& m, float v) {
  if (std::isnan(v)) return v;
  const float lo = m.clampMin, hi = m.clampMax;
  if (!(hi > lo)) return 0.0f;
  const float c = std::clamp(v, lo, hi);
  if (m.diverging && m.centerValue > lo && m.centerValue < hi) {
    // Each side of the centre gets half of the map, so the centre colour sits on centerValue.
    return c < m.centerValue ? 0.5f * (c - lo) / (m.centerValue - lo)
                             : 0.5f + 0.5f * (c - m.centerValue) / (hi - m.centerValue);
  }
  if (m.scaling == Scaling::Log) return std::log1p(c - lo) / std::log1p(hi - lo);
  return (c - lo) / (hi - lo);
}

Rgb mapValue(const ColorMapping& m, const std::vector<Rgb>& table, float v) {
  if (std::isnan(v)) return m.nanColor;
  if (m.distinctOutOfRange) {
    if (v < m.clampMin) return m.belowColor;
    if (v > m.clampMax) return m.aboveColor;
  }
  if (table.empty()) return {};
  const int n = static_cast<int>(table.size());
  const int band = std::min(n - 1, static_cast<int>(normalizedPosition(m, v) * static_cast<float>(n)));
  return table[std::max(0, band)];
}

std::vector<double> niceTicks(double lo, double hi, int maxTicks) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || maxTicks < 2) {
    if (std::isfinite(lo)) ticks.push_back(lo);
    return ticks;
  }
  auto nice = [](double x, bool round) {
    const double e = std::floor(std::log10(x)), f = x / std::pow(10.0, e);
    double nf;
    if (round)
      nf = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
    else
      nf = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
    return nf * std::pow(10.0, e);
  };
  const double step = nice(nice(hi - lo, false) / (maxTicks - 1), true);
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (double t = first; t <= hi + step * 1e-9; t += step) ticks.push_back(std::fabs(t) < step * 1e-9 ? 0.0 : t);
  return ticks;
}

}  // namespace vislab::color
