#pragma once
#include <cstddef>
#include <vector>

namespace vislab::field {

// Index that wraps into [0, n): the smoke grid is periodic left-right and top-bottom.
inline int wrapIndex(int i, int n) {
  int r = i % n;
  return r < 0 ? r + n : r;
}

// A 2D scalar grid, row-major: element (x, y) at data[y * width + x]; y = row, origin bottom-left.
template <typename T>
struct Grid2D {
  int width = 0;        // number of columns (x)
  int height = 0;       // number of rows (y)
  std::vector<T> data;  // width * height values, x fastest

  Grid2D() = default;
  Grid2D(int w, int h, T value = T{}) : width(w), height(h), data(static_cast<size_t>(w) * h, value) {}

  T& at(int x, int y) { return data[static_cast<size_t>(y) * width + x]; }
  const T& at(int x, int y) const { return data[static_cast<size_t>(y) * width + x]; }
  // Periodic access: any x, y wraps onto the grid.
  const T& atWrap(int x, int y) const { return at(wrapIndex(x, width), wrapIndex(y, height)); }
  size_t size() const { return data.size(); }
  bool empty() const { return data.empty(); }
};

using ScalarGrid = Grid2D<float>;

// Minimum and maximum of the finite values (NaN ignored); {0, 0} for an empty or all-NaN grid.
struct Range {
  float min = 0.0f;  // smallest finite value
  float max = 0.0f;  // largest finite value
};
Range finiteRange(const ScalarGrid& g);

}  // namespace vislab::field
