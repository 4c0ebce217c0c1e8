// The CPU's one-pixel lines (util::rasterizeLines, util::countLines) against pixels worked out by hand: which
// pixels a segment lights, joints drawn once, the bands' borders, the premultiplied blending, the counts.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "vislab/util/line_raster.h"

namespace u = vislab::util;

namespace {
int countAt(const u::LineCounts& c, int x, int y) {
  return c.counts[static_cast<size_t>(y) * c.width + x];
}
int total(const u::LineCounts& c) {
  int n = 0;
  for (uint8_t v : c.counts) n += v;
  return n;
}
}  // namespace

TEST_CASE("line raster: one pixel per column whose centre lies in [a, b), in the row the segment crosses there") {
  u::LineCounts c;
  // Horizontal, (0.5, 2.5) -> (5.5, 2.5): centres 0.5 .. 4.5, columns 0..4 of row 2; column 5 is b's.
  const std::vector<glm::vec2> flat = {{0.5f, 2.5f}, {5.5f, 2.5f}};
  u::countLines(flat, 8, 8, c);
  for (int x = 0; x < 5; ++x) CHECK(countAt(c, x, 2) == 1);
  CHECK(total(c) == 5);
  // A polyline's joints once: (0.5, 2.5) -> (5.5, 2.5) -> (7.5, 2.5) lights columns 0..6 once each.
  const std::vector<glm::vec2> joined = {{0.5f, 2.5f}, {5.5f, 2.5f}, {5.5f, 2.5f}, {7.5f, 2.5f}};
  u::countLines(joined, 8, 8, c);
  for (int x = 0; x < 7; ++x) CHECK(countAt(c, x, 2) == 1);
  CHECK(total(c) == 7);
  // Steep, (1.5, 0.2) -> (2.5, 6.2): one pixel per row whose centre r + 0.5 is in [0.2, 6.2), at column
  // floor(1.5 + (r + 0.5 - 0.2) / 6).
  const std::vector<glm::vec2> steep = {{1.5f, 0.2f}, {2.5f, 6.2f}};
  u::countLines(steep, 8, 8, c);
  for (int r = 0; r < 6; ++r) CHECK(countAt(c, static_cast<int>(std::floor(1.5 + (r + 0.3) / 6.0)), r) == 1);
  CHECK(total(c) == 6);
  // Backwards, (6.5, 1.5) -> (1.5, 1.5): centres in (1.5, 6.5], columns 6..2.
  const std::vector<glm::vec2> back = {{6.5f, 1.5f}, {1.5f, 1.5f}};
  u::countLines(back, 8, 8, c);
  for (int x = 2; x <= 6; ++x) CHECK(countAt(c, x, 1) == 1);
  CHECK(total(c) == 5);
  // Off the picture, NaN and a point: nothing.
  const std::vector<glm::vec2> none = {{-5.0f, -5.0f}, {-1.0f, -2.0f}, {NAN, 1.0f},
                                       {3.0f, 3.0f},   {4.0f, 4.0f},   {4.0f, 4.0f}};
  u::countLines(none, 8, 8, c);
  CHECK(total(c) == 0);
  // In other units: (0, 0.5) -> (2.5, 0.5) in cells of 2 pixels, offset by 0.25 cells, is (0.5, 1.5) -> (5.5, 1.5)
  // in pixels: columns 0..4 of row 1.
  const std::vector<glm::vec2> cells = {{0.0f, 0.5f}, {2.5f, 0.5f}};
  u::countLines(cells, 8, 8, c, glm::vec2(2.0f), glm::vec2(0.25f));
  for (int x = 0; x < 5; ++x) CHECK(countAt(c, x, 1) == 1);
  CHECK(total(c) == 5);
}

TEST_CASE("line raster: short segments, as streamlines' steps are, light the pixels worked out by hand") {
  u::LineCounts c;
  // (1.5, 1.5) -> (4.5, 2.5): centres 1.5, 2.5, 3.5 at y = 1.5 + (x - 1.5) / 3 = 1.5, 1.83, 2.17: rows 1, 1, 2.
  const std::vector<glm::vec2> shallow = {{1.5f, 1.5f}, {4.5f, 2.5f}};
  u::countLines(shallow, 8, 8, c);
  CHECK(countAt(c, 1, 1) == 1);
  CHECK(countAt(c, 2, 1) == 1);
  CHECK(countAt(c, 3, 2) == 1);
  CHECK(total(c) == 3);
  // Steep and backwards, (5.5, 6.5) -> (5.0, 3.5): row centres 6.5, 5.5, 4.5 in (3.5, 6.5], at x = 5.5 + (y - 6.5)
  // / 6 = 5.5, 5.33, 5.17: column 5 of rows 6, 5, 4.
  const std::vector<glm::vec2> steep = {{5.5f, 6.5f}, {5.0f, 3.5f}};
  u::countLines(steep, 8, 8, c);
  for (int y = 4; y <= 6; ++y) CHECK(countAt(c, 5, y) == 1);
  CHECK(total(c) == 3);
  // Four pixels: (1.2, 3.5) -> (5.2, 3.5) lights columns 1..4. (6.6, 3.5) ->
  // (7.4, 3.5) holds no centre (6.5 and 7.5 lie outside [6.6, 7.4)), and a point lights nothing.
  const std::vector<glm::vec2> four = {{1.2f, 3.5f}, {5.2f, 3.5f}, {6.6f, 3.5f},
                                       {7.4f, 3.5f}, {3.0f, 3.0f}, {3.0f, 3.0f}};
  u::countLines(four, 8, 8, c);
  for (int x = 1; x <= 4; ++x) CHECK(countAt(c, x, 3) == 1);
  CHECK(total(c) == 4);
  // Saturation: 300 copies of a two-pixel segment.
  std::vector<glm::vec2> many;
  for (int i = 0; i < 300; ++i) many.insert(many.end(), {{2.5f, 2.5f}, {4.5f, 2.5f}});
  u::countLines(many, 8, 8, c);
  CHECK(countAt(c, 2, 2) == 255);
  CHECK(countAt(c, 3, 2) == 255);
  CHECK(total(c) == 510);
}

TEST_CASE("line raster: a line across every band of rows lights each row once; counts add up and saturate") {
  u::LineCounts c;
  // Vertical through 203 rows: the eight bands' borders neither drop nor repeat a row.
  const std::vector<glm::vec2> tall = {{10.5f, 0.0f}, {10.5f, 203.0f}};
  u::countLines(tall, 32, 203, c);
  for (int y = 0; y < 203; ++y) CHECK(countAt(c, 10, y) == 1);
  CHECK(total(c) == 203);
  // 300 copies of one segment: 255 at most.
  std::vector<glm::vec2> many;
  for (int i = 0; i < 300; ++i) many.insert(many.end(), {{0.5f, 0.5f}, {3.5f, 0.5f}});
  u::countLines(many, 4, 4, c);
  CHECK(countAt(c, 0, 0) == 255);
  CHECK(countAt(c, 2, 0) == 255);
}

TEST_CASE("line raster: colours go over in order, premultiplied; one colour's counts give the same picture") {
  u::LineOverlay o;
  // Red then blue, both at alpha 0.5, over pixel (1, 0): red leaves (128, 0, 0, 128); blue over it adds 128 to
  // blue and keeps round(x 127 / 255) of the rest: (64, 0, 128, 192).
  const std::vector<glm::vec2> two = {{0.5f, 0.5f}, {3.5f, 0.5f}, {0.5f, 0.5f}, {3.5f, 0.5f}};
  const std::vector<glm::vec4> colors = {{1, 0, 0, 0.5f}, {1, 0, 0, 0.5f}, {0, 0, 1, 0.5f}, {0, 0, 1, 0.5f}};
  u::rasterizeLines(two, colors, glm::vec4(1.0f), 4, 2, o);
  const uint8_t* px = &o.rgba[4 * 1];
  CHECK(int(px[0]) == 64);
  CHECK(int(px[1]) == 0);
  CHECK(int(px[2]) == 128);
  CHECK(int(px[3]) == 192);
  CHECK(int(o.rgba[4 * 5 + 3]) == 0);  // row 1 untouched
  // A colour along the segment: (0, 0, 0, 1) to (1, 1, 1, 1) over columns 0..3 of (0.5, 0.5) -> (4.5, 0.5): red
  // at step i of 4 is i / 4 of 255 (rounded within a unit of the fixed point).
  const std::vector<glm::vec2> ramp = {{0.5f, 0.5f}, {4.5f, 0.5f}};
  const std::vector<glm::vec4> ends = {{0, 0, 0, 1}, {1, 1, 1, 1}};
  u::rasterizeLines(ramp, ends, glm::vec4(1.0f), 8, 1, o);
  for (int i = 0; i < 4; ++i) CHECK(std::abs(int(o.rgba[4 * i]) - int(std::lround(255.0 * i / 4))) <= 1);
  // One colour, three lines over a pixel: the overlay's colour x (1 - a) + rgb equals the counts' mix by
  // (1 - a)^n, over any background, within a unit of rounding.
  const glm::vec4 white(1.0f, 1.0f, 1.0f, 0.8f);
  std::vector<glm::vec2> three;
  for (int i = 0; i < 3; ++i) three.insert(three.end(), {{0.5f, 0.5f}, {2.5f, 0.5f}});
  u::rasterizeLines(three, {}, white, 4, 1, o);
  u::LineCounts c;
  u::countLines(three, 4, 1, c);
  CHECK(int(c.counts[0]) == 3);
  for (const float bg : {0.0f, 0.3f, 1.0f}) {
    const double overlay = o.rgba[0] / 255.0 + bg * (1.0 - o.rgba[3] / 255.0);
    const double through = std::pow(1.0 - 0.8, c.counts[0]);
    CHECK(overlay == doctest::Approx(1.0 * (1.0 - through) + bg * through).epsilon(0.01));
  }
}

TEST_CASE("line raster: counts light the pixels the ordered drawing lights, for many short random segments") {
  // rasterizeLines draws in bands of rows, countLines in shares of the segments over the whole picture. Each
  // segment alone, opaque, partly off the picture or not: the same pixels, one count each.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(-2.0f, 34.0f), len(-4.5f, 4.5f);
  u::LineCounts c;
  u::LineOverlay o;
  int drawn = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const glm::vec2 a(pos(rng), pos(rng));
    const std::vector<glm::vec2> seg = {a, a + glm::vec2(len(rng), len(rng))};
    u::countLines(seg, 32, 32, c);
    u::rasterizeLines(seg, {}, glm::vec4(1.0f), 32, 32, o);
    int differ = 0, lit = 0;
    for (size_t i = 0; i < c.counts.size(); ++i) {
      differ += (c.counts[i] != 0) != (o.rgba[4 * i + 3] != 0);
      lit += c.counts[i];
    }
    CHECK(differ == 0);
    CHECK(lit <= 5);
    drawn += lit > 0;
  }
  CHECK(drawn > 1000);  // most segments light pixels
}
