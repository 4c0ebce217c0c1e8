// vislab compare a.png b.png [--json] [--out diff.png] [--gain G]: how far apart two pictures are.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <stb_image.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "vislab/filters/image_metrics.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"
#include "vislab/util/error.h"

namespace vislab::cli {

namespace {
// Any PNG (or JPEG, BMP, ...) stb_image reads, as 8-bit RGBA: palettes, grey, 16-bit and interlaced included.
struct LoadedImage {
  int width = 0, height = 0;
  std::unique_ptr<uint8_t, void (*)(void*)> pixels{nullptr, stbi_image_free};
  filters::Rgba8View view() const { return {width, height, pixels.get()}; }
};

LoadedImage loadImage(const std::string& path) {
  const auto bytes = io::readFileBytes(path);
  LoadedImage img;
  int channels = 0;
  img.pixels.reset(
      stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &img.width, &img.height, &channels, 4));
  if (!img.pixels) throw Error(path, std::string("not a readable image: ") + stbi_failure_reason());
  return img;
}

std::string jsonText(const filters::ImageDifference& d) {
  nlohmann::json j = {{"max", d.max}, {"mean", d.mean}, {"ssim", d.ssim}, {"over_1_255", d.over1of255}};
  j["psnr"] = std::isfinite(d.psnr) ? nlohmann::json(d.psnr) : nlohmann::json(nullptr);  // equal: no finite PSNR
  return j.dump() + "\n";
}

void printText(const filters::ImageDifference& d) {
  std::printf("max    r %.6f  g %.6f  b %.6f\n", d.max[0], d.max[1], d.max[2]);
  std::printf("mean   r %.6f  g %.6f  b %.6f\n", d.mean[0], d.mean[1], d.mean[2]);
  if (std::isfinite(d.psnr))
    std::printf("PSNR   %.3f dB\n", d.psnr);
  else
    std::printf("PSNR   infinite (identical)\n");
  std::printf("SSIM   %.6f\n", d.ssim);
  std::printf("over 1/255: %.4f%% of pixels\n", 100.0 * d.over1of255);
}
}  // namespace

void addCompareCommand(CLI::App& app, Runner& run) {
  struct Opts {
    std::string a, b, out;
    bool json = false;
    float gain = 1.0f;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand("compare",
                                 "How far apart two pictures are: max and mean difference per channel, "
                                 "PSNR, SSIM, share of pixels off by more than 1/255");
  sub->add_option("a", o->a, "first picture (PNG)")->required();
  sub->add_option("b", o->b, "second picture, the same size")->required();
  sub->add_flag("--json", o->json,
                "print {\"max\": [r, g, b], \"mean\": [r, g, b], \"psnr\": dB, \"ssim\": s, \"over_1_255\": share} "
                "(0..1 units; psnr null when identical)");
  sub->add_option("--out", o->out, "write |A - B| x gain as a PNG");
  sub->add_option("--gain", o->gain, "difference image amplification, 1..1000 (default 1)");
  sub->callback([o, &run] {
    run = [o] {
      if (!(o->gain >= 1.0f && o->gain <= 1000.0f))
        throw Error("--gain " + std::to_string(o->gain), "must be in [1, 1000]");
      const LoadedImage a = loadImage(o->a), b = loadImage(o->b);
      if (a.width != b.width || a.height != b.height)
        throw Error(o->b, "is " + std::to_string(b.width) + "x" + std::to_string(b.height) + ", " + o->a + " is " +
                              std::to_string(a.width) + "x" + std::to_string(a.height) + ": compare needs one size");
      const filters::ImageDifference d = filters::compareImages(a.view(), b.view());
      if (!o->out.empty()) {
        const auto diff = filters::differenceImage(a.view(), b.view(), o->gain);
        io::writePng(o->out, a.width, a.height, 4, diff.data());
      }
      if (o->json)
        std::fputs(jsonText(d).c_str(), stdout);
      else
        printText(d);
    };
  });
}

}  // namespace vislab::cli
