#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "vislab/color/colormap.h"
#include "vislab/color/paraview_preset.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

namespace vislab::cli {

namespace {
struct ColormapOpts {
  std::string name, out, presetFile, presetName;
  int colors = 256;
  bool list = false;
};

void writeCsv(const std::string& path, const std::vector<color::Rgb>& table) {
  std::string csv;
  char line[96];
  for (const auto& c : table) {
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f\n", c.r, c.g, c.b);
    csv += line;
  }
  io::writeFileAtomic(path, csv.data(), csv.size());
}

// --preset-file: list the names, or sample one preset as ParaView looks it up.
void runPreset(const ColormapOpts& o) {
  const auto presets = color::readPresetFile(o.presetFile);
  if (o.list) {
    for (const auto& p : presets)
      std::printf("%s\t%s%s\n", p.name.c_str(), p.categorical() ? "categorical" : color::presetSpaceName(p.space),
                  p.points.empty() ? "" : ", with opacity");
    return;
  }
  if (o.presetName.empty()) throw Error("--preset-file", "name the preset with --name N (or --list the names)");
  if (o.out.empty()) throw Error("colormap", "--out c.csv|preset.json is required");
  if (o.colors < 2 || o.colors > 4096) throw Error("--colors " + std::to_string(o.colors), "must be in 2..4096");
  const color::Preset& p = color::findPreset(presets, o.presetName, o.presetFile);
  if (io::detail::extensionOf(o.out) == ".json")
    io::writeFileAtomic(o.out, color::presetsToJson({p}).data(), color::presetsToJson({p}).size());
  else
    writeCsv(o.out, color::presetTable(p, o.colors));
}

void runColormap(const ColormapOpts& o) {
  if (!o.presetFile.empty()) return runPreset(o);
  if (o.name.empty()) throw Error("colormap", "name a map (turbo, viridis, ...) or give --preset-file F --name N");
  if (o.out.empty()) throw Error("colormap", "--out c.csv|preset.json is required");
  if (o.colors < 2 || o.colors > 256) throw Error("--colors " + std::to_string(o.colors), "must be in 2..256");
  if (o.name == "preset") throw Error("colormap preset", "give the preset's file and name: --preset-file F --name N");
  const auto table = color::colormapTable(color::colormapFromName(o.name), o.colors);
  if (io::detail::extensionOf(o.out) == ".json") {  // ParaView's preset format, over [0, 1]
    const std::string text = color::presetsToJson({color::presetFromTable("vislab " + o.name, table, 0.0, 1.0)});
    io::writeFileAtomic(o.out, text.data(), text.size());
  } else {
    writeCsv(o.out, table);
  }
}
}  // namespace

void addColormapCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<ColormapOpts>();
  auto* sub = app.add_subcommand(
      "colormap",
      "Write N colours of a colormap or a ParaView preset as CSV lines r,g,b in [0, 1] (or a preset .json)");
  sub->add_option("name", o->name,
                  "turbo, grayscale, rainbow, heat, blue-yellow, custom, viridis, cividis, diverging, cyclic");
  sub->add_option("--colors", o->colors,
                  "number of colours N, 2..256 (presets: 2..4096; categorical presets give their own colours)");
  sub->add_option("--out", o->out,
                  "output: CSV (r,g,b per line), or .json: the map as a ParaView preset (Choose Preset > Import)");
  sub->add_option("--preset-file", o->presetFile,
                  "a ParaView preset JSON (Choose Preset > Export): sample its preset --name N at N values from the "
                  "first RGBPoint to the last, in the preset's colour space as ParaView does");
  sub->add_option("--name", o->presetName, "the preset to take from --preset-file");
  sub->add_flag("--list", o->list, "with --preset-file: print each preset's name and colour space");
  sub->callback([o, &run] { run = [o] { runColormap(*o); }; });
}

}  // namespace vislab::cli
