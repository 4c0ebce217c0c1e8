#include "vislab/volume/histogram.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <type_traits>

namespace vislab::volume {

namespace {
inline int bin(float v, float lo, float hi, int n) {
  if (!(hi > lo)) return 0;
  return std::clamp(static_cast<int>((v - lo) / (hi - lo) * n), 0, n - 1);
}

// Integer voxels of at most 16 bits (exact as floats) over a range of at most 2^16 values: each value counted (a
// thread's own counts, no division per voxel), then each value's count added to its bin, as bin() places it.
template <typename T>
bool countIntegers(const T* d, size_t n, Histogram1D& h) {
  const double span = static_cast<double>(h.hi) - h.lo;
  if constexpr (std::is_floating_point_v<T> || sizeof(T) > 2) {
    return false;
  } else {
    if (!(span >= 0.0 && span < 65536.0)) return false;
    const auto lo = static_cast<int64_t>(h.lo);
    const size_t values = static_cast<size_t>(span) + 1;
    tbb::enumerable_thread_specific<std::vector<uint64_t>> counts([values] { return std::vector<uint64_t>(values); });
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, size_t{1} << 16), [&](const tbb::blocked_range<size_t>& r) {
      auto& c = counts.local();
      for (size_t i = r.begin(); i < r.end(); ++i) ++c[size_t(static_cast<int64_t>(d[i]) - lo)];
    });
    const int nb = static_cast<int>(h.counts.size());
    for (const auto& c : counts)
      for (size_t k = 0; k < values; ++k)
        if (c[k]) h.counts[size_t(bin(static_cast<float>(lo + int64_t(k)), h.lo, h.hi, nb))] += double(c[k]);
    return true;
  }
}

// Any voxels in parallel, each chunk counted in integers (exact) and the chunks added.
template <typename T>
void countValues(const T* d, size_t n, Histogram1D& h) {
  using Counts = std::vector<uint64_t>;
  const int nb = static_cast<int>(h.counts.size());
  const Counts total = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, n, size_t{1} << 16), Counts(size_t(nb), 0),
      [&](const tbb::blocked_range<size_t>& r, Counts c) {
        for (size_t i = r.begin(); i < r.end(); ++i)
          if (const float x = static_cast<float>(d[i]); !std::isnan(x)) ++c[size_t(bin(x, h.lo, h.hi, nb))];
        return c;
      },
      [](Counts a, const Counts& b) {
        for (size_t i = 0; i < a.size(); ++i) a[i] += b[i];
        return a;
      });
  for (size_t i = 0; i < total.size(); ++i) h.counts[i] = static_cast<double>(total[i]);
}
}  // namespace

// A series' frames are counted while one plays: in parallel, and integer voxels without a division per voxel.
Histogram1D histogram1D(const Volume& v, int bins) {
  Histogram1D h{v.minValue, v.maxValue, std::vector<double>(static_cast<size_t>(std::max(bins, 1)), 0.0)};
  if (v.empty()) return h;
  visitVoxels(v, [&](const auto* d) {
    if (!countIntegers(d, v.voxelCount(), h)) countValues(d, v.voxelCount(), h);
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
