#pragma once
// Glyphs of a 2D vector field: where they stand (a grid sampled at its cells' centres, jittered within the
// cells, or Poisson-disc points, Bridson 2007), how long they are (linear, logarithmic or clamped in the speed,
// or fixed with the colour carrying the speed) and their outlines (hedgehog lines, arrows, triangles), in cells
// (x along columns, y along rows, cell centres at integers) as the streamlines use.
#include <cstdint>
#include <string>
#include <vector>

#include "vislab/color/color_mapping.h"
#include "vislab/util/fields.h"
#include "vislab/vector/vector_field.h"

namespace vislab::vector {

enum class GlyphKind { Lines, Arrows, Triangles };
const fields::EnumNames& glyphKindNames();  // "lines", "arrows", "triangles"
enum class GlyphPlacement { Grid, Jittered, PoissonDisc };
const fields::EnumNames& glyphPlacementNames();  // "grid", "jitter", "poisson"
enum class GlyphLength { Linear, Log, Clamped, Fixed };
const fields::EnumNames& glyphLengthNames();  // "linear", "log", "clamped", "fixed"

struct GlyphOptions {
  int columns = 24, rows = 24;  // the grid (Poisson-disc: about as many points)
  GlyphPlacement placement = GlyphPlacement::Grid;
  uint32_t seed = 1;  // jitter and Poisson-disc points
  GlyphLength length = GlyphLength::Linear;
  float scale = 1.0f;    // the longest glyph's length, in glyph cells (the smaller side of a grid cell)
  float clampAt = 0.5f;  // Clamped: speeds from this fraction of the largest one on get the full length
  bool periodic = true;  // sample the field wrapping (the smoke's domain)
};

struct Glyph {
  glm::vec2 base{0.0f}, tip{0.0f};  // the glyph runs from base along the velocity to tip
  float speed = 0.0f;               // |v| at base
};

// The glyph positions for a w x h field.
std::vector<glm::vec2> glyphPositions(int w, int h, const GlyphOptions& o);
// The glyphs at glyphPositions, maxSpeed the speed that gets the full length (none where the flow stands still).
std::vector<Glyph> makeGlyphs(const VectorGrid& v, const GlyphOptions& o, float maxSpeed);
// A glyph's length for a speed, in cells: unit = scale x glyph cell.
float glyphLength(GlyphLength mode, float speed, float maxSpeed, float unit, float clampAt);

// The outline of a glyph: a segment (lines, arrows) and a filled triangle (arrows' heads, triangles).
struct GlyphOutline {
  bool hasLine = false, hasTriangle = false;
  glm::vec2 line[2]{}, triangle[3]{};
};
GlyphOutline glyphOutline(const Glyph& g, GlyphKind kind);

// The glyphs as SVG over a w x h field (row 0 at the bottom, as the streamlines' SVG), each coloured by
// colors[i], with a legend bar of the table over [m.clampMin, m.clampMax] titled `what`.
std::string glyphsSvg(const std::vector<Glyph>& glyphs, GlyphKind kind, const std::vector<color::Rgb>& colors, int w,
                      int h, const color::ColorMapping& m, const std::vector<color::Rgb>& table,
                      const std::string& what);

}  // namespace vislab::vector
