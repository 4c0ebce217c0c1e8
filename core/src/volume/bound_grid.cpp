#include "vislab/volume/bound_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <tbb/parallel_for.h>

#include "vislab/volume/dilated_max.h"

namespace vislab::volume {

namespace {
constexpr float kLow = -std::numeric_limits<float>::infinity();

// A voxel as the bound sees it: NaN as +inf (never skipped past).
template <typename T>
float boundValue(T x) {
  if constexpr (std::is_floating_point_v<T>)
    return std::isnan(x) ? std::numeric_limits<float>::infinity() : static_cast<float>(x);
  else
    return static_cast<float>(x);
}

// The voxels cell c's bound covers along an axis of n voxels: [c kCell - kBoundBelow, (c + 1) kCell - 1 + kBoundAbove].
struct Span {
  int lo, hi;
};
Span spanOf(int c, int n) {
  return {std::max(0, c * BoundGrid::kCell - kBoundBelow),
          std::min(n - 1, (c + 1) * BoundGrid::kCell - 1 + kBoundAbove)};
}

// Row maxima of one line of n voxels: out[c] = the largest voxel of spanOf(c, n), from the maxima of whole cells
// (each voxel read once) and the voxels of the span's partial cells at both ends; integers compared in their own
// type (a conversion per run, not per voxel), floats with NaN as +inf.
template <typename T>
void rowBounds(const T* line, int n, int cells, float* cellMax, float* out) {
  constexpr bool kFloat = std::is_floating_point_v<T>;
  using A = std::conditional_t<kFloat, float, T>;
  auto maxOf = [line](int a, int b) {  // over [a, b), b > a
    if constexpr (kFloat) {
      float m = kLow;
      for (int x = a; x < b; ++x) m = std::max(m, boundValue(line[x]));
      return m;
    } else {
      A m = line[a];
      for (int x = a + 1; x < b; ++x) m = std::max(m, line[x]);
      return static_cast<float>(m);
    }
  };
  constexpr int k = BoundGrid::kCell;
  const int whole = n / k;  // cells of k voxels inside the row
  if constexpr (kFloat) {
    for (int c = 0; c < cells; ++c) cellMax[c] = maxOf(c * k, std::min(n, c * k + k));
  } else {
    static_assert(k == 4);
    // Whole cells as one loop of fixed-size maxima (the compiler vectorises it; the loop of maxOf did not).
    for (int c = 0; c < whole; ++c) {
      const T* q = line + 4 * c;
      cellMax[c] = static_cast<float>(std::max(std::max(q[0], q[1]), std::max(q[2], q[3])));
    }
    if (whole < cells) cellMax[whole] = maxOf(whole * k, n);
  }
  // A span of kBoundBelow = k and kBoundAbove = k + 1 is the cells c - 1 .. c + 1 and the voxel after them: inside
  // the row, three cell maxima and one voxel.
  int c0 = 0;
  if constexpr (kBoundBelow == k && kBoundAbove == k + 1) {
    const int inner = std::min(cells - 1, (n - 1 - 2 * k) / k);  // the last c with (c + 2) k <= n - 1
    for (int c = 1; c <= inner; ++c)
      out[c] = std::max(std::max(cellMax[c - 1], cellMax[c]), std::max(cellMax[c + 1], boundValue(line[(c + 2) * k])));
    if (inner >= 1) c0 = inner + 1;  // the first cell and those after `inner` by the general rule below
  }
  for (int c = 0; c < cells; ++c) {
    if (c > 0 && c < c0) continue;
    const Span s = spanOf(c, n);
    const int first = (s.lo + k - 1) >> BoundGrid::kShift, last = ((s.hi + 1) >> BoundGrid::kShift) - 1;
    if (first > last) {
      out[c] = maxOf(s.lo, s.hi + 1);
      continue;
    }
    float m = kLow;
    if (s.lo < first * k) m = maxOf(s.lo, first * k);
    for (int j = first; j <= last; ++j) m = std::max(m, cellMax[j]);
    if ((last + 1) * k <= s.hi) m = std::max(m, maxOf((last + 1) * k, s.hi + 1));
    out[c] = m;
  }
}

// out[i] = max over rows [lo, hi] of rows of `width` values each (x fastest), row r at in + r * width.
void maxOfRows(const float* in, Span rows, int width, float* out) {
  std::fill_n(out, width, kLow);
  for (int r = rows.lo; r <= rows.hi; ++r) {
    const float* row = in + static_cast<size_t>(r) * width;
    for (int i = 0; i < width; ++i) out[i] = std::max(out[i], row[i]);
  }
}

// The x pass over slice z's rows, then the y pass over the cells' rows: the slice's c.x x c.y cell maxima.
template <typename T>
void sliceBounds(const T* voxels, glm::ivec3 d, glm::ivec3 c, int z, std::vector<float>& rows,
                 std::vector<float>& cellMax, float* slice) {
  for (int y = 0; y < d.y; ++y)
    rowBounds(voxels + (static_cast<size_t>(z) * d.y + y) * d.x, d.x, c.x, cellMax.data(),
              rows.data() + static_cast<size_t>(y) * c.x);
  for (int cy = 0; cy < c.y; ++cy) maxOfRows(rows.data(), spanOf(cy, d.y), c.x, slice + static_cast<size_t>(cy) * c.x);
}

// Layers of cells per task: each task reduces the slices its layers reach (its own and a few more at each end,
// a fifth more slices than there are for 16 layers of 4) and keeps only those, not the whole volume's.
constexpr int kLayersPerTask = 16;

template <typename T>
BoundGrid boundGridOf(const T* voxels, glm::ivec3 d) {
  BoundGrid b;
  b.dims = d;
  b.cells = (d + BoundGrid::kCell - 1) / BoundGrid::kCell;
  const glm::ivec3 c = b.cells;
  const size_t plane = static_cast<size_t>(c.x) * c.y;
  b.max.resize(static_cast<size_t>(c.z) * plane);
  const int tasks = (c.z + kLayersPerTask - 1) / kLayersPerTask;
  tbb::parallel_for(0, tasks, [&](int task) {
    const int cz0 = task * kLayersPerTask, cz1 = std::min(c.z, cz0 + kLayersPerTask);
    const int z0 = spanOf(cz0, d.z).lo, z1 = spanOf(cz1 - 1, d.z).hi;
    std::vector<float> rows(static_cast<size_t>(d.y) * c.x), cellMax(static_cast<size_t>(c.x));
    std::vector<float> slices(static_cast<size_t>(z1 - z0 + 1) * plane);
    for (int z = z0; z <= z1; ++z) sliceBounds(voxels, d, c, z, rows, cellMax, slices.data() + (z - z0) * plane);
    for (int cz = cz0; cz < cz1; ++cz) {
      const Span zs = spanOf(cz, d.z);
      maxOfRows(slices.data(), {zs.lo - z0, zs.hi - z0}, static_cast<int>(plane), b.max.data() + cz * plane);
    }
  });
  return b;
}
}  // namespace

BoundGrid boundGrid(const Volume& v) {
  if (v.empty()) return {};
  return visitVoxels(v, [&](const auto* d) { return boundGridOf(d, v.dims); });
}

Volume voxelSkipBound(const Volume& v) {
  return dilatedMax(v, kBoundReach);
}

}  // namespace vislab::volume
