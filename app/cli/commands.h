#pragma once
// The headless subcommands (docs/conventions.md#command-line), one file each. Each add* registers its options on
// the CLI11 app and sets `run` to the work it does when chosen; errors are thrown as vislab::Error.
#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>

#include "vislab/io/volume_io.h"
#include "vislab/io/volume_series.h"
#include "vislab/surface/mesh.h"
#include "vislab/util/error.h"
#include "vislab/util/fields.h"

namespace vislab::cli {

using Runner = std::function<void()>;

void addColormapCommand(CLI::App& app, Runner& run);
void addFilterCommand(CLI::App& app, Runner& run);
void addSmokeCommand(CLI::App& app, Runner& run);
void addIsolinesCommand(CLI::App& app, Runner& run);
void addInfoCommand(CLI::App& app, Runner& run);
void addConvertCommand(CLI::App& app, Runner& run);
void addSampleCommand(CLI::App& app, Runner& run);
void addRenderCommand(CLI::App& app, Runner& run);
void addAnimateCommand(CLI::App& app, Runner& run);
void addCompareCommand(CLI::App& app, Runner& run);
void addStreamlinesCommand(CLI::App& app, Runner& run);
void addLicCommand(CLI::App& app, Runner& run);
void addGlyphsCommand(CLI::App& app, Runner& run);
void addParaViewExportCommand(CLI::App& app, Runner& run);
void addShadertoyCheckCommand(CLI::App& app, Runner& run);
void addIsosurfaceCommand(CLI::App& app, Runner& run);

// The options every volume-reading subcommand takes: --spacing X,Y,Z, --origin X,Y,Z (for .npy and raw, which
// have none; they replace a file's own), --array NAME (legacy .vtk files with several arrays) and, for a series
// (io/volume_series.h), --frame K or --time T.
struct VolumeArgs {
  std::string spacing, origin, array;
  int frame = -1;              // -1: by --time, else the first
  std::optional<double> time;  // data time: the frame shown then (io::frameAtTime)
};
void addVolumeReadOptions(CLI::App* sub, VolumeArgs& args);
// The reader's options those state (spacing and origin parsed; errors name the option).
io::ReadOptions readOptionsOf(const VolumeArgs& args);
// Reads the volume (a series' frame: --frame, --time, else the first, with a note) with those options; the reader's
// warnings go to stderr as "warning: <file>: <what>". `progress` (optional) follows the read and carries the memory
// check's helpers (io::LoadProgress). series: where given, the series the path names.
volume::Volume readVolumeWith(const std::string& path, const VolumeArgs& args, io::LoadProgress* progress = nullptr,
                              io::VolumeSeries* series = nullptr);
// "X,Y,Z" as three finite numbers; errors name the option.
glm::dvec3 parseTriple(const std::string& text, const std::string& option);

// The enum value that `value` names among names; throws vislab::Error("<flag> <value>", "choose ...").
template <typename E>
E enumOption(const fields::EnumNames& names, const std::string& flag, const std::string& value) {
  const int i = names.find(value);
  if (i < 0) throw Error(flag + " " + value, "choose " + names.choices());
  return static_cast<E>(i);
}

// Parses "WxH" with each side in [minSide, maxSide]; false when malformed or out of range.
bool parseSize(const std::string& text, int& w, int& h, int minSide, int maxSide);

// Runs work once, then `repeat` more times, and prints "<name>: median X ms over N runs" (computation only).
void timedRepeat(const char* name, int repeat, const std::function<void()>& work);

// "NAME: T triangles, V vertices, area, enclosed volume, closed or open, Euler characteristic" and the bounds: what
// isosurface, info and convert print of a mesh.
void printMeshSummary(const std::string& name, const surface::MeshStats& s);

}  // namespace vislab::cli
