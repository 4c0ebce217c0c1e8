// vislab glyphs FIELD.npy --grid NxM ... --out glyphs.svg: the glyphs of a (H, W, 2) vector field as SVG.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "vislab/color/colormap.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"
#include "vislab/util/format.h"
#include "vislab/vector/glyphs.h"

namespace vislab::cli {

namespace {
struct GlyphOpts {
  std::string field, grid = "24x24", placement = "grid", kind = "arrows", length = "linear", colorBy = "speed",
                     colormap = "viridis", out;
  vector::GlyphOptions o;
  bool clamp = false;
};

// The scalar each glyph is coloured by, at its base: speed, vorticity, divergence or angle.
field::ScalarGrid colourField(const vector::VectorGrid& v, const std::string& by) {
  if (by == "speed") return vector::magnitude(v);
  if (by == "vorticity") return vector::vorticity(v);
  if (by == "divergence") return vector::divergence(v);
  if (by == "angle") return vector::angle(v);
  throw Error("--color " + by, "choose speed, vorticity, divergence or angle");
}

void runGlyphs(GlyphOpts& s) {
  char rest = 0;
  if (std::sscanf(s.grid.c_str(), "%dx%d%c", &s.o.columns, &s.o.rows, &rest) != 2 || s.o.columns < 1 || s.o.rows < 1 ||
      s.o.columns > 4096 || s.o.rows > 4096)
    throw Error("--grid " + s.grid, "expected NxM with N, M in 1..4096");
  if (!(s.o.scale > 0.0f && s.o.scale <= 100.0f))
    throw Error("--scale " + util::formatNumber(s.o.scale), "must be in (0, 100]");
  s.o.placement = enumOption<vector::GlyphPlacement>(vector::glyphPlacementNames(), "--placement", s.placement);
  s.o.length = enumOption<vector::GlyphLength>(vector::glyphLengthNames(), "--length", s.length);
  const auto kind = enumOption<vector::GlyphKind>(vector::glyphKindNames(), "--kind", s.kind);
  const auto map = enumOption<color::ColormapKind>(color::colormapNames(), "--colormap", s.colormap);
  if (io::detail::extensionOf(s.out) != ".svg") throw Error("--out " + s.out, "write .svg");
  s.o.periodic = !s.clamp;
  const io::NpyArray a = io::readNpy(s.field);
  const vector::VectorGrid v = vector::fromArray(a.shape, a.data, s.field);
  const field::ScalarGrid speed = vector::magnitude(v), by = colourField(v, s.colorBy);
  float maxSpeed = 0.0f;
  for (float x : speed.data)
    if (std::isfinite(x)) maxSpeed = std::max(maxSpeed, x);
  const auto glyphs = vector::makeGlyphs(v, s.o, maxSpeed);
  std::vector<float> values;
  for (const auto& g : glyphs) values.push_back(vector::sampleBilinear(by, g.base, s.o.periodic));
  color::ColorMapping m;
  m.clampMin = values.empty() ? 0.0f : *std::min_element(values.begin(), values.end());
  m.clampMax = values.empty() ? 1.0f : *std::max_element(values.begin(), values.end());
  const auto table = color::colormapTable(map, 256);
  std::vector<color::Rgb> colors;
  for (float x : values) colors.push_back(color::mapValue(m, table, x));
  const std::string text = vector::glyphsSvg(glyphs, kind, colors, v.width, v.height, m, table, s.colorBy);
  io::writeFileAtomic(s.out, text.data(), text.size());
  std::printf("%zu glyphs\n", glyphs.size());
}
}  // namespace

void addGlyphsCommand(CLI::App& app, Runner& run) {
  auto s = std::make_shared<GlyphOpts>();
  auto* sub = app.add_subcommand("glyphs", "Glyphs of a (H, W, 2) vector field as SVG, coloured through a colormap");
  sub->add_option("field", s->field, "FIELD.npy, float (H, W, 2): (vx, vy) per cell")->required();
  sub->add_option("--grid", s->grid, "NxM glyphs (default 24x24; Poisson disc: about as many)");
  sub->add_option("--placement", s->placement, "grid | jitter | poisson (default grid)");
  sub->add_option("--kind", s->kind, "lines | arrows | triangles (default arrows)");
  sub->add_option("--length", s->length, "linear | log | clamped | fixed (default linear)");
  sub->add_option("--scale", s->o.scale, "the longest glyph in glyph cells (default 1)");
  sub->add_option("--color", s->colorBy, "speed | vorticity | divergence | angle (default speed)");
  sub->add_option("--colormap", s->colormap, "a colormap name (default viridis)");
  sub->add_option("--seed", s->o.seed, "jitter and Poisson-disc seed (default 1)");
  sub->add_flag("--clamp", s->clamp, "the field does not wrap; default: periodic");
  sub->add_option("--out", s->out, "glyphs.svg")->required();
  sub->callback([s, &run] { run = [s] { runGlyphs(*s); }; });
}

}  // namespace vislab::cli
