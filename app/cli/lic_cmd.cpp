// vislab lic FIELD.npy --length L [--seed N] [--ripple W --phase P] --out lic.npy|lic.png: line integral
// convolution of a vector field.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"
#include "vislab/util/format.h"
#include "vislab/vector/lic.h"

namespace vislab::cli {

void addLicCommand(CLI::App& app, Runner& run) {
  struct Opts {
    std::string field, out;
    vector::LicOptions lic;
    bool clamp = false;
    int repeat = 0;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand("lic", "Line integral convolution (Cabral and Leedom 1993) of a (H, W, 2) field");
  sub->add_option("field", o->field, "FIELD.npy, float (H, W, 2): (vx, vy) per cell")->required();
  sub->add_option("--length", o->lic.length, "kernel half-length in cells, each way along the line (default 20)");
  sub->add_option("--seed", o->lic.seed, "white-noise seed (default 1)");
  sub->add_option("--step", o->lic.step, "cells between samples along the line, 0.05..1 (default 1)");
  sub->add_option("--ripple", o->lic.ripple,
                  "wavelength in cells of a ripple on the kernel, 1 + cos(2 pi m / W + phase) (animation); default "
                  "0, the box kernel");
  sub->add_option("--phase", o->lic.phase,
                  "the ripple's phase in radians: + 2 pi d / W moves the picture d cells "
                  "downstream (default 0)");
  sub->add_flag("--clamp", o->clamp, "the field does not wrap (lines stop at the border); default: periodic");
  sub->add_option("--repeat", o->repeat, "compute N more times and print the median time");
  sub->add_option("--out", o->out, "lic.npy (float (H, W) in [0, 1], rows = y) or lic.png (grey, row 0 at the top)")
      ->required();
  sub->callback([o, &run] {
    run = [o] {
      if (!(o->lic.length >= 0.0f && o->lic.length <= 256.0f))
        throw Error("--length " + util::formatNumber(o->lic.length), "must be in [0, 256] cells");
      if (!(o->lic.step >= 0.05f && o->lic.step <= 1.0f))
        throw Error("--step " + util::formatNumber(o->lic.step), "must be in [0.05, 1] cells");
      if (!(o->lic.ripple == 0.0f || (o->lic.ripple >= 2.0f * o->lic.step && o->lic.ripple <= 256.0f)))
        throw Error("--ripple " + util::formatNumber(o->lic.ripple), "must be 0 (none) or in [2 x step, 256] cells");
      if (!std::isfinite(o->lic.phase)) throw Error("--phase", "must be a finite number of radians");
      const std::string ext = io::detail::extensionOf(o->out);
      if (ext != ".npy" && ext != ".png") throw Error("--out " + o->out, "write .npy or .png");
      o->lic.periodic = !o->clamp;
      const io::NpyArray a = io::readNpy(o->field);
      const vector::VectorGrid v = vector::fromArray(a.shape, a.data, o->field);
      field::ScalarGrid result;
      vector::LicWorkspace ws;  // kept across --repeat runs, as the lab keeps it across frames
      timedRepeat("lic", o->repeat, [&] { vector::lineIntegralConvolution(v, o->lic, ws, result); });
      if (ext == ".npy") {
        io::writeGridNpy(o->out, result);
        return;
      }
      std::vector<uint8_t> grey(result.data.size());
      for (int y = 0; y < result.height; ++y)  // row 0 of the picture is the top row, y = height - 1
        for (int x = 0; x < result.width; ++x)
          grey[static_cast<size_t>(result.height - 1 - y) * result.width + x] =
              static_cast<uint8_t>(std::clamp(result.at(x, y), 0.0f, 1.0f) * 255.0f + 0.5f);
      io::writePng(o->out, result.width, result.height, 1, grey.data());
    };
  });
}

}  // namespace vislab::cli
