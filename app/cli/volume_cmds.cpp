// vislab info / convert / sample: the volume subcommands.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"
#include "vislab/volume/sampling.h"

namespace vislab::cli {

void addInfoCommand(CLI::App& app, Runner& run) {
  auto path = std::make_shared<std::string>();
  auto* sub = app.add_subcommand("info", "Print a volume's dims, spacing, voxel type and value range");
  sub->add_option("volume", *path, "volume file (.fld .nrrd .nhdr .nii .nii.gz .mha .mhd .vti .npy) or builtin:NAME")
      ->required();
  sub->callback([path, &run] {
    run = [path] {
      const auto v = io::readVolume(*path);
      std::printf("dims: %d %d %d\nspacing: %g %g %g\ntype: %s\nrange: %g %g\n", v.dims.x, v.dims.y, v.dims.z,
                  v.spacing.x, v.spacing.y, v.spacing.z, v.type.c_str(), v.minValue, v.maxValue);
    };
  });
}

void addConvertCommand(CLI::App& app, Runner& run) {
  auto in = std::make_shared<std::string>(), out = std::make_shared<std::string>();
  auto* sub = app.add_subcommand("convert", "Convert a volume between formats (chosen by extension)");
  sub->add_option("input", *in, "volume file or builtin:NAME")->required();
  sub->add_option("output", *out, "output: .fld .nrrd .nhdr .nii .nii.gz .mha .mhd .vti .npy")->required();
  sub->callback([in, out, &run] { run = [in, out] { io::writeVolume(*out, io::readVolume(*in)); }; });
}

void addSampleCommand(CLI::App& app, Runner& run) {
  struct Opts {
    std::string volume, points, interp = "linear", out;
    int repeat = 0;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand("sample", "Sample a volume at points (x y z voxel coordinates); 0 outside the box");
  sub->add_option("volume", o->volume, "volume file or builtin:NAME")->required();
  sub->add_option("--points", o->points, "float .npy of shape (M, 3): x y z per row")->required();
  sub->add_option("--interp", o->interp, "nearest | linear (trilinear) | cubic (Catmull-Rom); default linear");
  sub->add_option("--out", o->out, "float32 .npy of shape (M,)")->required();
  sub->add_option("--repeat", o->repeat, "run N more times and print the median time");
  sub->callback([o, &run] {
    run = [o] {
      const auto interp = volume::interpolationFromName(o->interp);
      const auto v = io::readVolume(o->volume);
      const auto pts = io::readNpy(o->points);
      if (pts.shape.size() != 2 || pts.shape[1] != 3) throw Error(o->points, "expected a float array of shape (M, 3)");
      const size_t m = pts.shape[0];
      std::vector<float> values(m);
      timedRepeat("sample", o->repeat, [&] { volume::sampleMany(v, pts.data.data(), m, interp, values.data()); });
      io::writeNpy(o->out, {m}, values.data());
    };
  });
}

}  // namespace vislab::cli
