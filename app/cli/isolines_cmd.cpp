#include <cmath>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "vislab/color/colormap.h"
#include "vislab/io/npy.h"
#include "vislab/isolines/export.h"
#include "vislab/util/error.h"

namespace vislab::cli {

namespace {
void parseRange(const std::string& s, float& lo, float& hi) {
  const auto comma = s.find(',');
  try {
    if (comma == std::string::npos) throw std::invalid_argument("no comma");
    size_t used = 0;
    lo = std::stof(s.substr(0, comma), &used);
    hi = std::stof(s.substr(comma + 1));
  } catch (const std::exception&) {
    throw Error("--range " + s, "expected MIN,MAX, e.g. --range 0,10");
  }
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw Error("--range " + s, "bounds must be finite");
  if (lo > hi) throw Error("--range " + s, "min is greater than max");
}
std::string hex(const color::Rgb& c) {
  char b[8];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", static_cast<int>(c.r * 255 + 0.5f), static_cast<int>(c.g * 255 + 0.5f),
                static_cast<int>(c.b * 255 + 0.5f));
  return b;
}
}  // namespace

void addIsolinesCommand(CLI::App& app, Runner& run) {
  struct Opts {
    std::string in, range, interp = "linear", decider = "asymptotic", out;
    int count = 1, repeat = 0;
    bool periodic = false;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand("isolines",
                                 "Extract isolines with marching squares (JSON or SVG out). Cells with a NaN corner "
                                 "give no segment; a constant field gives none");
  sub->add_option("input", o->in, "2D .npy field, rows = y, columns = x")->required();
  sub->add_option("--count", o->count, "number of isolines N >= 1: rho_k = min + k (max - min) / (N - 1)");
  sub->add_option("--range", o->range, "MIN,MAX of the isovalues (default: the field's range); MIN <= MAX");
  sub->add_option("--interp", o->interp, "linear (interpolated) | none (edge midpoints); default linear");
  sub->add_option("--decider", o->decider, "saddle decider: midpoint | asymptotic (default)");
  sub->add_flag("--periodic", o->periodic, "the field wraps around (also the cells across the border)");
  sub->add_option("--out", o->out, "FILE.json (segments) or FILE.svg (stitched lines)")->required();
  sub->add_option("--repeat", o->repeat, "run N more times and print the median time");
  sub->callback([o, &run] {
    run = [o] {
      const auto g = io::gridFromNpy(io::readNpy(o->in), o->in);
      if (o->count < 1 || o->count > 10000) throw Error("--count " + std::to_string(o->count), "must be in 1..10000");
      isolines::Options opt;
      if (o->interp == "linear")
        opt.placement = isolines::Placement::Linear;
      else if (o->interp == "none")
        opt.placement = isolines::Placement::Midpoint;
      else
        throw Error("--interp " + o->interp, "choose linear or none");
      if (o->decider == "asymptotic")
        opt.decider = isolines::Decider::Asymptotic;
      else if (o->decider == "midpoint")
        opt.decider = isolines::Decider::Midpoint;
      else
        throw Error("--decider " + o->decider, "choose midpoint or asymptotic");
      opt.periodic = o->periodic;
      float lo, hi;
      if (o->range.empty()) {
        const auto r = field::finiteRange(g);
        lo = r.min;
        hi = r.max;
      } else {
        parseRange(o->range, lo, hi);
      }
      const auto values = isolines::isolineLevels(o->count, lo, hi);
      std::vector<isolines::Level> levels;
      timedRepeat("isolines", o->repeat, [&] {
        levels.clear();
        for (float v : values) levels.push_back({v, isolines::marchingSquares(g, v, opt)});
      });
      const bool svg = o->out.size() >= 4 && o->out.compare(o->out.size() - 4, 4, ".svg") == 0;
      std::string text;
      if (svg) {
        const auto table = color::colormapTable(color::ColormapKind::Turbo, 256);
        std::vector<std::string> colors;
        for (size_t k = 0; k < levels.size(); ++k)
          colors.push_back(hex(table[levels.size() > 1 ? k * 255 / (levels.size() - 1) : 0]));
        text = isolines::toSvg(levels, g.width, g.height, colors);
      } else {
        text = isolines::toJson(levels);
      }
      io::writeFileAtomic(o->out, text.data(), text.size());
    };
  });
}

}  // namespace vislab::cli
