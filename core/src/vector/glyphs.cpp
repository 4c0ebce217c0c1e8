#include "vislab/vector/glyphs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace vislab::vector {

const fields::EnumNames& glyphKindNames() {
  static constexpr const char* kNames[] = {"lines", "arrows", "triangles"};
  static_assert(std::size(kNames) == static_cast<size_t>(GlyphKind::Triangles) + 1, "a name per value, in order");
  static constexpr const char* kLabels[] = {"hedgehog lines", "arrows", "triangles (cones)"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}
const fields::EnumNames& glyphPlacementNames() {
  static constexpr const char* kNames[] = {"grid", "jitter", "poisson"};
  static_assert(std::size(kNames) == static_cast<size_t>(GlyphPlacement::PoissonDisc) + 1,
                "a name per value, in order");
  static constexpr const char* kLabels[] = {"grid", "jittered grid", "Poisson disc"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}
const fields::EnumNames& glyphLengthNames() {
  static constexpr const char* kNames[] = {"linear", "log", "clamped", "fixed"};
  static_assert(std::size(kNames) == static_cast<size_t>(GlyphLength::Fixed) + 1, "a name per value, in order");
  static constexpr const char* kLabels[] = {"linear", "logarithmic", "clamped", "fixed (colour = speed)"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}

namespace {
glm::vec2 glyphCell(int w, int h, const GlyphOptions& o) {
  return {static_cast<float>(w) / std::max(1, o.columns), static_cast<float>(h) / std::max(1, o.rows)};
}

// Bridson 2007: points at least r apart over [0, w) x [0, h), grown from a first point by up to 30 tries in the
// annulus [r, 2r) around each active one; a background grid of side r / sqrt(2) holds at most one point a cell.
std::vector<glm::vec2> poissonDisc(float w, float h, float r, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const float side = r / std::sqrt(2.0f);
  const int gx = std::max(1, static_cast<int>(std::ceil(w / side))),
            gy = std::max(1, static_cast<int>(std::ceil(h / side)));
  std::vector<int> grid(static_cast<size_t>(gx) * gy, -1);
  std::vector<glm::vec2> points;
  std::vector<int> active;
  auto cellOf = [&](glm::vec2 p) {
    return glm::ivec2(std::min(gx - 1, static_cast<int>(p.x / side)), std::min(gy - 1, static_cast<int>(p.y / side)));
  };
  auto fits = [&](glm::vec2 p) {
    if (p.x < 0.0f || p.y < 0.0f || p.x >= w || p.y >= h) return false;
    const glm::ivec2 c = cellOf(p);
    for (int j = std::max(0, c.y - 2); j <= std::min(gy - 1, c.y + 2); ++j)
      for (int i = std::max(0, c.x - 2); i <= std::min(gx - 1, c.x + 2); ++i) {
        const int k = grid[static_cast<size_t>(j) * gx + i];
        if (k >= 0 && glm::length(points[static_cast<size_t>(k)] - p) < r) return false;
      }
    return true;
  };
  auto add = [&](glm::vec2 p) {
    const glm::ivec2 c = cellOf(p);
    grid[static_cast<size_t>(c.y) * gx + c.x] = static_cast<int>(points.size());
    active.push_back(static_cast<int>(points.size()));
    points.push_back(p);
  };
  add({unit(rng) * w, unit(rng) * h});
  while (!active.empty()) {
    const size_t pick = static_cast<size_t>(unit(rng) * static_cast<float>(active.size())) % active.size();
    const glm::vec2 from = points[static_cast<size_t>(active[pick])];
    bool found = false;
    for (int t = 0; t < 30 && !found; ++t) {
      const float a = 6.2831853f * unit(rng), d = r * (1.0f + unit(rng));
      const glm::vec2 p = from + d * glm::vec2(std::cos(a), std::sin(a));
      if (fits(p)) {
        add(p);
        found = true;
      }
    }
    if (!found) {
      active[pick] = active.back();
      active.pop_back();
    }
  }
  return points;
}
}  // namespace

std::vector<glm::vec2> glyphPositions(int w, int h, const GlyphOptions& o) {
  const int nx = std::max(1, o.columns), ny = std::max(1, o.rows);
  const glm::vec2 cell = glyphCell(w, h, o);
  std::vector<glm::vec2> out;
  if (o.placement == GlyphPlacement::PoissonDisc) {
    // r so that about nx ny points fit: a maximal Poisson-disc set leaves about 0.65 r^2 of area per point.
    const float r = std::sqrt(0.65f * static_cast<float>(w) * h / (static_cast<float>(nx) * ny));
    for (const glm::vec2 p : poissonDisc(static_cast<float>(w), static_cast<float>(h), r, o.seed))
      out.push_back(p - glm::vec2(0.5f));  // the domain [-0.5, w - 0.5) of the cells' extent
    return out;
  }
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<float> jitter(-0.4f, 0.4f);  // within the cell, clear of its border
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      glm::vec2 p((i + 0.5f) * cell.x - 0.5f, (j + 0.5f) * cell.y - 0.5f);
      if (o.placement == GlyphPlacement::Jittered) {
        const float jx = jitter(rng), jy = jitter(rng);
        p += cell * glm::vec2(jx, jy);
      }
      out.push_back(p);
    }
  return out;
}

float glyphLength(GlyphLength mode, float speed, float maxSpeed, float unit, float clampAt) {
  const float top = std::max(maxSpeed, 1e-30f);
  switch (mode) {
    case GlyphLength::Linear:
      return unit * std::min(speed / top, 1.0f);
    case GlyphLength::Log:
      return unit * std::min(std::log1p(100.0f * speed / top) / std::log1p(100.0f), 1.0f);
    case GlyphLength::Clamped:
      return unit * std::min(speed / (std::max(clampAt, 1e-6f) * top), 1.0f);
    case GlyphLength::Fixed:
      return unit;
  }
  return unit;
}

std::vector<Glyph> makeGlyphs(const VectorGrid& v, const GlyphOptions& o, float maxSpeed) {
  std::vector<Glyph> out;
  if (v.empty()) return out;
  const glm::vec2 cell = glyphCell(v.width, v.height, o);
  const float unit = o.scale * std::min(cell.x, cell.y);
  for (const glm::vec2 p : glyphPositions(v.width, v.height, o)) {
    const glm::vec2 u = sampleBilinear(v, p, o.periodic);
    const float speed = glm::length(u);
    if (!std::isfinite(speed) || speed <= 1e-6f * maxSpeed || speed == 0.0f) continue;
    out.push_back({p, p + glyphLength(o.length, speed, maxSpeed, unit, o.clampAt) * (u / speed), speed});
  }
  return out;
}

GlyphOutline glyphOutline(const Glyph& g, GlyphKind kind) {
  GlyphOutline s;
  const glm::vec2 d = g.tip - g.base, side = 0.25f * glm::vec2(-d.y, d.x);
  if (kind == GlyphKind::Triangles) {
    s.hasTriangle = true;
    s.triangle[0] = g.base + side;
    s.triangle[1] = g.base - side;
    s.triangle[2] = g.tip;
    return s;
  }
  s.hasLine = true;
  s.line[0] = g.base;
  s.line[1] = g.tip;
  if (kind == GlyphKind::Arrows) {  // a head of 30% of the length, half as wide as a triangle glyph
    const glm::vec2 back = g.tip - 0.3f * d;
    s.hasTriangle = true;
    s.triangle[0] = back + 0.5f * side;
    s.triangle[1] = back - 0.5f * side;
    s.triangle[2] = g.tip;
  }
  return s;
}

namespace {
std::string hex(const color::Rgb& c) {
  char buf[8];
  auto byte = [](float x) { return static_cast<int>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}
}  // namespace

std::string glyphsSvg(const std::vector<Glyph>& glyphs, GlyphKind kind, const std::vector<color::Rgb>& colors, int w,
                      int h, const color::ColorMapping& m, const std::vector<color::Rgb>& table,
                      const std::string& what) {
  const float legend = std::max(2.0f, 0.08f * static_cast<float>(h));  // the bar and its labels below the field
  char buf[256];
  std::snprintf(buf, sizeof buf, "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"-0.5 -0.5 %d %.4g\">\n", w,
                h + legend);
  std::string out = buf;
  std::snprintf(buf, sizeof buf, "<rect x=\"-0.5\" y=\"-0.5\" width=\"%d\" height=\"%d\" fill=\"white\"/>\n", w, h);
  out += buf;
  const float stroke = 0.04f * std::max(w, h) / 24.0f;
  auto at = [&](glm::vec2 p) { return glm::vec2(p.x, (h - 1) - p.y); };  // row 0 at the bottom
  for (size_t i = 0; i < glyphs.size(); ++i) {
    const std::string c = hex(i < colors.size() ? colors[i] : color::Rgb{0, 0, 0});
    const GlyphOutline s = glyphOutline(glyphs[i], kind);
    if (s.hasLine) {
      const glm::vec2 a = at(s.line[0]), b = at(s.line[1]);
      std::snprintf(buf, sizeof buf,
                    "<line x1=\"%.4g\" y1=\"%.4g\" x2=\"%.4g\" y2=\"%.4g\" stroke=\"%s\" stroke-width=\"%.3g\"/>\n",
                    a.x, a.y, b.x, b.y, c.c_str(), stroke);
      out += buf;
    }
    if (s.hasTriangle) {
      const glm::vec2 a = at(s.triangle[0]), b = at(s.triangle[1]), t = at(s.triangle[2]);
      std::snprintf(buf, sizeof buf, "<polygon points=\"%.4g,%.4g %.4g,%.4g %.4g,%.4g\" fill=\"%s\"/>\n", a.x, a.y, b.x,
                    b.y, t.x, t.y, c.c_str());
      out += buf;
    }
  }
  // The legend: the colormap over its range, the ends labelled.
  const float y0 = h + 0.15f * legend, bh = 0.35f * legend;
  const int n = static_cast<int>(std::max<size_t>(1, table.size()));
  for (int i = 0; i < n && !table.empty(); ++i) {
    std::snprintf(buf, sizeof buf, "<rect x=\"%.4g\" y=\"%.4g\" width=\"%.4g\" height=\"%.4g\" fill=\"%s\"/>\n",
                  -0.5 + static_cast<double>(w) * i / n, y0, static_cast<double>(w) / n * 1.02, bh,
                  hex(table[static_cast<size_t>(i)]).c_str());
    out += buf;
  }
  std::snprintf(buf, sizeof buf,
                "<text x=\"-0.5\" y=\"%.4g\" font-size=\"%.3g\">%.4g</text>\n<text x=\"%.4g\" y=\"%.4g\" "
                "font-size=\"%.3g\" text-anchor=\"end\">%.4g</text>\n",
                y0 + bh + 0.4f * legend, 0.35f * legend, m.clampMin, w - 0.5, y0 + bh + 0.4f * legend, 0.35f * legend,
                m.clampMax);
  out += buf;
  std::snprintf(buf, sizeof buf, "<text x=\"%.4g\" y=\"%.4g\" font-size=\"%.3g\" text-anchor=\"middle\">",
                0.5 * (w - 1), y0 + bh + 0.4f * legend, 0.35f * legend);
  return out + buf + what + "</text>\n</svg>\n";
}

}  // namespace vislab::vector
