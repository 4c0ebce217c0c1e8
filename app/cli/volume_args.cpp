// The volume options of the subcommands (commands.h: --spacing, --origin, --array, --frame, --time) and the read
// they state; beside the render scene in the vislab_cli_scene library, which the Python module links too.
#include <cmath>
#include <cstdio>

#include <string>

#include "cli/commands.h"
#include "vislab/io/volume_io.h"
#include "vislab/io/volume_series.h"
#include "vislab/util/error.h"

namespace vislab::cli {

glm::dvec3 parseTriple(const std::string& text, const std::string& option) {
  double a, b, c;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &a, &b, &c, &rest) != 3 || !std::isfinite(a) || !std::isfinite(b) ||
      !std::isfinite(c))
    throw Error(option + " " + text, "expected X,Y,Z (three numbers)");
  return {a, b, c};
}

void addVolumeReadOptions(CLI::App* sub, VolumeArgs& args) {
  sub->add_option("--spacing", args.spacing, "X,Y,Z voxel size in world units (for .npy and raw; replaces a file's)");
  sub->add_option("--origin", args.origin, "X,Y,Z world position of voxel (0, 0, 0) (replaces a file's)");
  sub->add_option("--array,--series", args.array,
                  "the array of a legacy .vtk file (default: its first scalar one), or the Series Instance UID of a "
                  "DICOM folder (default: the largest series; `vislab info FOLDER` lists them)");
  sub->add_option("--frame", args.frame,
                  "the frame K (from 0) of a series: a 4D NIfTI, 'dir/rho_%04d.vti', 'dir/*.vti', a .pvd or a "
                  ".series file (`vislab info` lists its times); default the first")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--time", args.time, "the frame of a series shown at data time T (the last at or before it)")
      ->excludes("--frame");
}

io::ReadOptions readOptionsOf(const VolumeArgs& args) {
  io::ReadOptions o;
  o.array = args.array;
  if (!args.spacing.empty()) o.spacing = parseTriple(args.spacing, "--spacing");
  if (!args.origin.empty()) o.origin = parseTriple(args.origin, "--origin");
  return o;
}

volume::Volume readVolumeWith(const std::string& path, const VolumeArgs& args, io::LoadProgress* progress,
                              io::VolumeSeries* series) {
  const io::ReadOptions o = readOptionsOf(args);
  const io::VolumeSeries s = io::openSeries(path);
  const size_t k = args.frame >= 0 ? static_cast<size_t>(args.frame) : args.time ? io::frameAtTime(s, *args.time) : 0;
  if (s.size() > 1 && args.frame < 0 && !args.time && !series)
    std::fprintf(stderr, "note: %s: a series of %zu frames: the first is read (--frame K or --time T reads another)\n",
                 path.c_str(), s.size());
  volume::Volume v = io::readFrame(s, k, progress, o);
  for (const auto& w : v.warnings) std::fprintf(stderr, "warning: %s: %s\n", path.c_str(), w.c_str());
  if (series) *series = s;
  return v;
}

}  // namespace vislab::cli
