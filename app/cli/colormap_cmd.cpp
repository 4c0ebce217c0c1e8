#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "vislab/color/colormap.h"
#include "vislab/io/npy.h"
#include "vislab/util/error.h"

namespace vislab::cli {

void addColormapCommand(CLI::App& app, Runner& run) {
  struct Opts {
    std::string name, out;
    int colors = 256;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand("colormap", "Write N colours of a colormap as CSV lines r,g,b in [0, 1]");
  sub->add_option("name", o->name,
                  "turbo, grayscale, rainbow, heat, blue-yellow, custom, viridis, cividis, diverging, cyclic")
      ->required();
  sub->add_option("--colors", o->colors, "number of colours N, 2..256 (default 256)");
  sub->add_option("--out", o->out, "output CSV file")->required();
  sub->callback([o, &run] {
    run = [o] {
      if (o->colors < 2 || o->colors > 256) throw Error("--colors " + std::to_string(o->colors), "must be in 2..256");
      const auto table = color::colormapTable(color::colormapFromName(o->name), o->colors);
      std::string csv;
      char line[96];
      for (const auto& c : table) {
        std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f\n", c.r, c.g, c.b);
        csv += line;
      }
      io::writeFileAtomic(o->out, csv.data(), csv.size());
    };
  });
}

}  // namespace vislab::cli
