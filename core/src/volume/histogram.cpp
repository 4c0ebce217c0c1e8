#include "vislab/volume/histogram.h"

#include <algorithm>
#include <cmath>

namespace vislab::volume {

namespace {
inline int bin(float v, float lo, float hi, int n) {
  if (!(hi > lo)) return 0;
  return std::clamp(static_cast<int>((v - lo) / (hi - lo) * n), 0, n - 1);
}
}  // namespace

Histogram1D histogram1D(const Volume& v, int bins) {
  Histogram1D h{v.minValue, v.maxValue, std::vector<double>(static_cast<size_t>(std::max(bins, 1)), 0.0)};
  if (v.empty()) return h;
  visitVoxels(v, [&](const auto* d) {
    for (size_t i = 0, n = v.voxelCount(); i < n; ++i)
      if (const float x = static_cast<float>(d[i]); !std::isnan(x)) h.counts[bin(x, h.lo, h.hi, bins)] += 1.0;
  });
  return h;
}

void addRebinned(const Histogram1D& src, Histogram1D& dst) {
  const int n = static_cast<int>(dst.counts.size()), m = static_cast<int>(src.counts.size());
  if (n == 0 || m == 0) return;
  const double width = (static_cast<double>(src.hi) - src.lo) / m;
  for (int i = 0; i < m; ++i)
    if (src.counts[size_t(i)] != 0.0)
      dst.counts[size_t(bin(static_cast<float>(src.lo + (i + 0.5) * width), dst.lo, dst.hi, n))] +=
          src.counts[size_t(i)];
}

// Counts over value (x) and a second per-voxel quantity y(i) binned over [yLo, yHi]; hi is kept in gradientHi.
template <typename Y>
Histogram2D valueHistogram(const Volume& v, size_t ySize, int binsX, int binsY, float yLo, float yHi, float hi, Y y) {
  Histogram2D h;
  h.binsX = std::max(binsX, 1);
  h.binsY = std::max(binsY, 1);
  h.valueLo = v.minValue;
  h.valueHi = v.maxValue;
  h.gradientHi = hi;
  h.counts.assign(static_cast<size_t>(h.binsX) * h.binsY, 0.0);
  if (v.empty() || ySize != v.voxelCount()) return h;
  visitVoxels(v, [&](const auto* d) {
    for (size_t i = 0; i < ySize; ++i) {
      const float x = static_cast<float>(d[i]);
      if (std::isnan(x)) continue;
      const int bx = bin(x, h.valueLo, h.valueHi, h.binsX), by = bin(y(i), yLo, yHi, h.binsY);
      h.counts[static_cast<size_t>(by) * h.binsX + bx] += 1.0;
    }
  });
  return h;
}

Histogram2D histogram2D(const Volume& v, const GradientVolume& g, int binsX, int binsY) {
  return valueHistogram(v, g.data.size(), binsX, binsY, 0.0f, g.maxMagnitude, g.maxMagnitude,
                        [&](size_t i) { return glm::length(g.data[i]); });
}

Histogram2D histogramValueSecond(const Volume& v, const SecondDerivativeVolume& d, int binsX, int binsY) {
  return valueHistogram(v, d.data.size(), binsX, binsY, -d.maxAbs, d.maxAbs, d.maxAbs,
                        [&](size_t i) { return d.data[i]; });
}

std::vector<float> logNormalized(const std::vector<double>& counts) {
  double mx = 0.0;
  for (double c : counts) mx = std::max(mx, std::log1p(c));
  std::vector<float> out(counts.size(), 0.0f);
  if (mx > 0.0)
    for (size_t i = 0; i < counts.size(); ++i) out[i] = static_cast<float>(std::log1p(counts[i]) / mx);
  return out;
}

}  // namespace vislab::volume
