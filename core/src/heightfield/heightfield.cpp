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
      out[i] = {static_cast<float>(x),
                static_cast<float>(y),
                scale * h.data[i],
                nx / len,
                ny / len,
                1.0f / len,
                ownColor ? color.data[i] : h.data[i],
                dx,
                dy};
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

std::vector<unsigned> gridIndicesBanded(int w, int h, int stride, int band) {
  std::vector<unsigned> idx;
  if (w < 2 || h < 2 || stride < w) return idx;
  band = std::max(band, 1);
  idx.reserve(static_cast<size_t>(w - 1) * (h - 1) * 6);
  for (int x0 = 0; x0 + 1 < w; x0 += band)
    for (int y = 0; y + 1 < h; ++y)
      for (int x = x0; x < std::min(x0 + band, w - 1); ++x) {
        const unsigned a = static_cast<unsigned>(y * stride + x), b = a + 1, c = a + static_cast<unsigned>(stride),
                       d = c + 1;
        idx.insert(idx.end(), {a, b, d, a, d, c});
      }
  return idx;
}

int cacheFriendlyStride(int width, int band) {
  // Two consecutive rows of a band occupy cache slots (y stride + x) mod 256 for x over band + 1 columns; they
  // collide when stride mod 256 is within band + 1 of 0 (or of 256).
  const int r = width % 256;
  return (r <= band + 1 || r >= 256 - band - 1) ? width + band + 2 : width;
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

bool intersectSurface(const field::ScalarGrid& h, float scale, glm::vec3 o, glm::vec3 d, glm::vec3& hit) {
  if (h.width < 2 || h.height < 2 || glm::length(d) <= 0.0f) return false;
  d = glm::normalize(d);
  // The part of the ray over the grid's footprint (slab test in x and y).
  float t0 = 0.0f, t1 = 1e30f;
  const float hi[2] = {static_cast<float>(h.width - 1), static_cast<float>(h.height - 1)};
  for (int k = 0; k < 2; ++k) {
    if (std::fabs(d[k]) < 1e-12f) {
      if (o[k] < 0.0f || o[k] > hi[k]) return false;
      continue;
    }
    const float a = (0.0f - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  }
  if (t0 > t1) return false;
  if (t1 > 1e29f) t1 = t0 + 1e4f;  // straight down or up: a finite march along z
  // Above the surface: f > 0. A vertical ray in the footprint still crosses quickly: step in z too.
  auto f = [&](float t) {
    const glm::vec3 p = o + t * d;
    return p.z - scale * bilinear(h, p.x, p.y);
  };
  const float horizontal = std::hypot(d.x, d.y);
  const float step = horizontal > 1e-3f ? 0.25f / horizontal : 0.25f;
  float prevT = t0;
  if (f(t0) <= 0.0f) {  // starts under the surface (inside the plot's volume): report the entry point
    hit = o + t0 * d;
    return true;
  }
  for (float t = t0 + step; t <= t1 + step; t += step) {
    const float tc = std::min(t, t1), fc = f(tc);
    if (fc <= 0.0f) {
      float a = prevT, b = tc;
      for (int i = 0; i < 30; ++i) {
        const float m = 0.5f * (a + b);
        (f(m) > 0.0f ? a : b) = m;
      }
      hit = o + b * d;
      return true;
    }
    prevT = tc;
    if (tc >= t1) break;
  }
  return false;
}

}  // namespace vislab::heightfield
