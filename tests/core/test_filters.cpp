#include <doctest/doctest.h>

#include <cmath>

#include "vislab/filters/gaussian.h"
#include "vislab/filters/pipeline.h"
#include "vislab/filters/quantize.h"
#include "vislab/filters/sobel.h"
#include "vislab/util/error.h"

using vislab::field::ScalarGrid;
namespace f = vislab::filters;

namespace {
// 4x3 grid with values v(x, y) = x + 10 y.
ScalarGrid ramp() {
  ScalarGrid g(4, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) g.at(x, y) = static_cast<float>(x + 10 * y);
  return g;
}
}  // namespace

TEST_CASE("quantize: every bit depth against hand-computed levels") {
  // Values 0..255 map to u = x exactly (min 0, max 255); q = floor(u / 2^(8-n)).
  ScalarGrid g(256, 1);
  for (int i = 0; i < 256; ++i) g.data[i] = static_cast<float>(i);
  for (int bits : {1, 2, 4, 8}) {
    const ScalarGrid q = f::quantize(g, bits);
    for (int i = 0; i < 256; ++i) CHECK(q.data[i] == static_cast<float>(i / (1 << (8 - bits))));
    CHECK(q.data[255] == static_cast<float>(f::quantizationMax(bits)));
  }
  // A general range: min 2, max 6, x = 3 -> u = round(255 / 4) = 64 -> 2 bits: floor(64 / 64) = 1.
  ScalarGrid h(3, 1);
  h.data = {2.0f, 3.0f, 6.0f};
  const ScalarGrid q2 = f::quantize(h, 2);
  CHECK(q2.data[0] == 0.0f);
  CHECK(q2.data[1] == 1.0f);
  CHECK(q2.data[2] == 3.0f);
  // 1 bit: u = 64 < 128 -> 0.
  CHECK(f::quantize(h, 1).data[1] == 0.0f);
}

TEST_CASE("quantize: constant field gives 0, invalid bits throw") {
  ScalarGrid g(2, 2, 5.0f);
  for (float v : f::quantize(g, 4).data) CHECK(v == 0.0f);
  CHECK_THROWS_AS(f::quantize(g, 3), vislab::Error);
  CHECK_THROWS_AS(f::quantize(g, 0), vislab::Error);
}

TEST_CASE("gaussian: hand values including the wrap-around cells") {
  // A single 16 at (0, 0) of a 4x4 grid spreads as the kernel, wrapped to the opposite borders.
  ScalarGrid g(4, 4, 0.0f);
  g.at(0, 0) = 16.0f;
  const ScalarGrid b = f::gaussianBlur3x3(g);
  CHECK(b.at(0, 0) == doctest::Approx(4.0));
  CHECK(b.at(1, 0) == doctest::Approx(2.0));
  CHECK(b.at(3, 0) == doctest::Approx(2.0));  // wraps left
  CHECK(b.at(0, 3) == doctest::Approx(2.0));  // wraps down
  CHECK(b.at(3, 3) == doctest::Approx(1.0));  // diagonal wrap
  CHECK(b.at(1, 1) == doctest::Approx(1.0));
  CHECK(b.at(2, 2) == doctest::Approx(0.0));
  double sum = 0;
  for (float v : b.data) sum += v;
  CHECK(sum == doctest::Approx(16.0));  // the kernel sums to one
}

TEST_CASE("sobel: signs, magnitude and direction on a ramp, wrap at the borders") {
  const ScalarGrid g = ramp();
  const auto s = f::sobel(g);
  // Interior cell (1, 1): gx = (1 + 2 + 1) * (f(x+1) - f(x-1)) = 4 * 2 = 8 (grows with x: positive).
  CHECK(s.gx.at(1, 1) == doctest::Approx(8.0));
  // gy = 4 * (f(y+1) - f(y-1)) = 4 * 20 = 80.
  CHECK(s.gy.at(1, 1) == doctest::Approx(80.0));
  // Wrap at x = 0: f(x+1) - f(x-1) = 1 - 3 = -2 -> gx = -8.
  CHECK(s.gx.at(0, 1) == doctest::Approx(-8.0));
  // Wrap at y = 0 of a 3-row grid: rows y+1 = 1 and y-1 = 2: 4 * (10 - 20) = -40.
  CHECK(s.gy.at(1, 0) == doctest::Approx(-40.0));
  const ScalarGrid mag = f::sobelPart(g, f::GradientPart::Magnitude);
  CHECK(mag.at(1, 1) == doctest::Approx(std::sqrt(64.0 + 6400.0)));
  const ScalarGrid dir = f::sobelPart(g, f::GradientPart::Direction);
  CHECK(dir.at(1, 1) == doctest::Approx(std::atan2(80.0, 8.0)));
}

TEST_CASE("pipeline: quantization forces the clamp range, gradients lift it") {
  ScalarGrid g = ramp();
  f::PreprocessOptions o;
  o.quantize = true;
  o.bits = 2;
  auto r = f::preprocess(g, o);
  REQUIRE(r.forcedRange.has_value());
  CHECK(r.forcedRange->max == 3.0f);
  o.gradients = true;
  r = f::preprocess(g, o);
  CHECK_FALSE(r.forcedRange.has_value());
}
