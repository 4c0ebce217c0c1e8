#include <memory>
#include <string>

#include "cli/commands.h"
#include "vislab/filters/gaussian.h"
#include "vislab/filters/quantize.h"
#include "vislab/filters/sobel.h"
#include "vislab/io/npy.h"
#include "vislab/util/error.h"

namespace vislab::cli {

void addFilterCommand(CLI::App& app, Runner& run) {
  struct Opts {
    std::string in, op, out;
    int bits = 0, repeat = 0;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand("filter", "Apply a preprocessing filter to a 2D .npy field (periodic borders)");
  sub->add_option("input", o->in, "2D .npy array, rows = y, columns = x (float32/float64/integer)")->required();
  sub->add_option("--op", o->op, "quantize | gaussian | sobel-x | sobel-y | sobel-magnitude | sobel-direction")
      ->required();
  sub->add_option("--bits", o->bits, "bits for quantize: 1, 2, 4 or 8");
  sub->add_option("--out", o->out, "output .npy (float32)")->required();
  sub->add_option("--repeat", o->repeat, "run N more times and print the median time");
  sub->callback([o, &run] {
    run = [o] {
      const field::ScalarGrid g = io::gridFromNpy(io::readNpy(o->in), o->in);
      field::ScalarGrid result;
      std::function<void()> work;
      if (o->op == "quantize") {
        if (!filters::isValidQuantizationBits(o->bits))
          throw Error("--bits " + std::to_string(o->bits), "quantize needs --bits 1, 2, 4 or 8");
        work = [&] { result = filters::quantize(g, o->bits); };
      } else if (o->op == "gaussian") {
        work = [&] { result = filters::gaussianBlur3x3(g); };
      } else {
        filters::GradientPart part;
        if (o->op == "sobel-x")
          part = filters::GradientPart::X;
        else if (o->op == "sobel-y")
          part = filters::GradientPart::Y;
        else if (o->op == "sobel-magnitude")
          part = filters::GradientPart::Magnitude;
        else if (o->op == "sobel-direction")
          part = filters::GradientPart::Direction;
        else
          throw Error("--op " + o->op,
                      "choose quantize, gaussian, sobel-x, sobel-y, sobel-magnitude or sobel-direction");
        work = [&, part] { result = filters::sobelPart(g, part); };
      }
      timedRepeat("filter", o->repeat, work);
      io::writeGridNpy(o->out, result);
    };
  });
}

}  // namespace vislab::cli
