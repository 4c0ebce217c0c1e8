// Image comparison numbers against scikit-image (tests/reference/image_metrics.py printed them for the two
// pictures in tests/core/data) and against closed forms.
#include <doctest/doctest.h>

#include <cmath>

#include "vislab/filters/image_metrics.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"
#include "vislab/util/error.h"

namespace f = vislab::filters;

namespace {
vislab::io::Image load(const char* name) {
  const std::string path = std::string(VISLAB_SOURCE_DIR) + "/tests/core/data/" + name;
  return vislab::io::decodePng(vislab::io::readFileBytes(path), path);
}
f::Rgba8View view(const vislab::io::Image& img) {
  return {img.width, img.height, img.rgba.data()};
}
std::vector<uint8_t> grey(int w, int h, uint8_t v) {
  std::vector<uint8_t> px(static_cast<size_t>(w) * h * 4, v);
  for (size_t i = 3; i < px.size(); i += 4) px[i] = 255;
  return px;
}
}  // namespace

TEST_CASE("image metrics: SSIM, PSNR and the differences match scikit-image on a test pair") {
  const auto a = load("metrics_a.png"), b = load("metrics_b.png");
  const f::ImageDifference d = f::compareImages(view(a), view(b));
  CHECK(std::abs(d.ssim - 0.859907) < 1e-3);
  CHECK(std::abs(d.psnr - 21.072740) < 1e-3);
  CHECK(d.max[0] == doctest::Approx(40.0 / 255.0));
  CHECK(d.max[1] == doctest::Approx(202.0 / 255.0));
  CHECK(d.max[2] == doctest::Approx(44.0 / 255.0));
  CHECK(std::abs(d.mean[1] - 0.06726665) < 1e-6);
  CHECK(std::abs(d.over1of255 - 0.997070) < 1e-6);
}

TEST_CASE("image metrics: closed forms (identical, constant offset) and the difference picture") {
  const int w = 20, h = 12;
  const auto p = grey(w, h, 51), q = grey(w, h, 102);  // 0.2 and 0.4
  const f::Rgba8View a{w, h, p.data()}, b{w, h, q.data()};
  const f::ImageDifference same = f::compareImages(a, a);
  CHECK(std::isinf(same.psnr));
  CHECK(same.ssim == doctest::Approx(1.0));
  CHECK(same.max[0] == 0.0);
  CHECK(same.over1of255 == 0.0);
  const f::ImageDifference d = f::compareImages(a, b);
  CHECK(d.psnr == doctest::Approx(10.0 * std::log10(1.0 / (0.2 * 0.2))));  // MSE 0.04
  // No variance in either window: SSIM is the luminance term (2 mu_a mu_b + C1) / (mu_a^2 + mu_b^2 + C1).
  CHECK(d.ssim == doctest::Approx((2 * 0.2 * 0.4 + 1e-4) / (0.04 + 0.16 + 1e-4)));
  CHECK(d.mean[2] == doctest::Approx(0.2));
  CHECK(d.over1of255 == 1.0);
  const auto diff = f::differenceImage(a, b, 2.0f);
  CHECK(diff[0] == 102);  // |51 - 102| x 2
  CHECK(diff[3] == 255);
  CHECK(f::differenceImage(a, b, 10.0f)[1] == 255);  // clamped
  const auto small = grey(4, 4, 0);
  CHECK_THROWS_AS(f::compareImages(a, f::Rgba8View{4, 4, small.data()}), vislab::Error);
  // Smaller than one window: 1 when equal, 0 otherwise.
  CHECK(f::structuralSimilarity({0.1, 0.2}, {0.1, 0.2}, 2, 1) == 1.0);
  CHECK(f::structuralSimilarity({0.1, 0.2}, {0.1, 0.3}, 2, 1) == 0.0);
}
