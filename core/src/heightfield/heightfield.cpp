#include "vislab/heightfield/heightfield.h"

#include <algorithm>
#include <cmath>

namespace vislab::heightfield {

Gradient centralGradient(const field::ScalarGrid& h) {
  Gradient g{field::ScalarGrid(h.width, h.height), field::ScalarGrid(h.width, h.height)};
  for (int y = 0; y < h.height; ++y)
    for (int x = 0; x < h.width; ++x) {
      g.dx.at(x, y) = 0.5f * (h.atWrap(x + 1, y) - h.atWrap(x - 1, y));
      g.dy.at(x, y) = 0.5f * (h.atWrap(x, y + 1) - h.atWrap(x, y - 1));
    }
  return g;
}

void buildVertices(const field::ScalarGrid& h, const field::ScalarGrid& color, float scale, std::vector<Vertex>& out) {
  out.resize(h.size());
  const bool ownColor = color.size() == h.size();
  for (int y = 0; y < h.height; ++y)
    for (int x = 0; x < h.width; ++x) {
      const float dx = 0.5f * (h.atWrap(x + 1, y) - h.atWrap(x - 1, y));
      const float dy = 0.5f * (h.atWrap(x, y + 1) - h.atWrap(x, y - 1));
      // Normal of z = s h(x, y): the cross product of (1, 0, s dx) and (0, 1, s dy).
      const float nx = -scale * dx, ny = -scale * dy, len = std::sqrt(nx * nx + ny * ny + 1.0f);
      const size_t i = static_cast<size_t>(y) * h.width + x;
      out[i] = {static_cast<float>(x), static_cast<float>(y), scale * h.data[i], nx / len, ny / len, 1.0f / len,
                ownColor ? color.data[i] : h.data[i], dx, dy};
    }
}

std::vector<unsigned> gridIndices(int w, int h) {
  std::vector<unsigned> idx;
  if (w < 2 || h < 2) return idx;
  idx.reserve(static_cast<size_t>(w - 1) * (h - 1) * 6);
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      const unsigned a = y * w + x, b = a + 1, c = a + w, d = c + 1;
      idx.insert(idx.end(), {a, b, d, a, d, c});
    }
  return idx;
}

float bilinear(const field::ScalarGrid& g, float x, float y) {
  if (g.empty()) return 0.0f;
  x = std::clamp(x, 0.0f, static_cast<float>(g.width - 1));
  y = std::clamp(y, 0.0f, static_cast<float>(g.height - 1));
  const int x0 = std::min(static_cast<int>(x), g.width - 1), y0 = std::min(static_cast<int>(y), g.height - 1);
  const int x1 = std::min(x0 + 1, g.width - 1), y1 = std::min(y0 + 1, g.height - 1);
  const float s = x - x0, t = y - y0;
  return (1 - s) * ((1 - t) * g.at(x0, y0) + t * g.at(x0, y1)) + s * ((1 - t) * g.at(x1, y0) + t * g.at(x1, y1));
}

}  // namespace vislab::heightfield
