// Streamlines against analytic fields: a rigid rotation (circles), a saddle (hyperbolas), a uniform flow
// (straight parallel lines), the periodic wrap. The fields are linear, so bilinear sampling is exact and what
// remains is the integrator's own error.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "vislab/util/error.h"
#include "vislab/vector/streamlines.h"

namespace v = vislab::vector;

namespace {
template <typename F>
v::VectorGrid sampled(int w, int h, F f) {
  v::VectorGrid g(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) g.at(x, y) = f(static_cast<float>(x), static_cast<float>(y));
  return g;
}
// Largest distance along one turn of the rotation about the grid's centre from radius r, at arc-length step h,
// between point k and the exact solution after an arc of k h: c + r (cos(k h / r), sin(k h / r)).
double turnError(v::Integrator m, float h, float r = 8.0f) {
  const int n = 2 * static_cast<int>(r) + 25;
  const glm::vec2 c(0.5f * (n - 1), 0.5f * (n - 1));
  const auto rot = sampled(n, n, [&](float x, float y) { return glm::vec2(-(y - c.y), x - c.x); });
  v::StreamlineOptions o;
  o.integrator = m;
  o.step = h;
  o.maxLength = 2.0f * 3.14159265f * r;
  o.maxSteps = 1000000;
  const auto lines = v::traceStreamlines(rot, {c + glm::vec2(r, 0.0f)}, o);
  double worst = 0.0;
  // The last point is where the turn's length cuts the last step (on its chord, not the circle): left out.
  for (size_t k = 0; k + 1 < lines[0].points.size(); ++k) {
    const double a = m == v::Integrator::RK45 ? std::atan2(lines[0].points[k].y - c.y, lines[0].points[k].x - c.x)
                                              : static_cast<double>(k) * h / r;  // RK45 chooses its steps
    const glm::dvec2 exact(c.x + r * std::cos(a), c.y + r * std::sin(a));
    worst = std::max(worst, glm::length(lines[0].points[k] - exact));
  }
  return worst;
}
}  // namespace

TEST_CASE("streamlines: a rigid rotation gives circles; RK4, RK2 and Euler converge at orders 4, 2 and 1") {
  CHECK(turnError(v::Integrator::RK4, 0.1f) < 1e-4 * 8.0);
  // Halving the step: ~16x, ~4x, ~2x less error (on a radius of 64, where the steps are in the asymptotic range).
  const double rk4 = turnError(v::Integrator::RK4, 2.0f, 64.0f) / turnError(v::Integrator::RK4, 1.0f, 64.0f);
  const double rk2 = turnError(v::Integrator::RK2, 1.0f, 64.0f) / turnError(v::Integrator::RK2, 0.5f, 64.0f);
  const double euler = turnError(v::Integrator::Euler, 1.0f, 64.0f) / turnError(v::Integrator::Euler, 0.5f, 64.0f);
  MESSAGE("error ratios per halved step: RK4 " << rk4 << ", RK2 " << rk2 << ", Euler " << euler);
  CHECK(rk4 > 12.0);
  CHECK(rk4 < 20.0);
  CHECK(rk2 > 3.0);
  CHECK(rk2 < 5.0);
  CHECK(euler > 1.7);
  CHECK(euler < 2.3);
  // RK45 keeps to its tolerance with steps it chooses itself.
  CHECK(turnError(v::Integrator::RK45, 0.5f) < 1e-3);
}

TEST_CASE("streamlines: a saddle's lines follow its hyperbolas; a uniform flow gives straight parallel lines") {
  const auto saddle = sampled(41, 41, [](float x, float y) { return glm::vec2(x - 20.0f, -(y - 20.0f)); });
  v::StreamlineOptions o;
  o.step = 0.05f;
  o.maxLength = 15.0f;
  const auto s = v::traceStreamlines(saddle, {{21.0f, 30.0f}}, o);
  REQUIRE(s[0].points.size() > 100);
  for (const auto& p : s[0].points) CHECK((p.x - 20.0f) * (p.y - 20.0f) == doctest::Approx(10.0).epsilon(1e-3));
  const auto uniform = sampled(32, 32, [](float, float) { return glm::vec2(1.0f, 0.5f); });
  o.step = 0.7f;
  const auto lines = v::traceStreamlines(uniform, {{2.0f, 3.0f}, {2.0f, 6.0f}}, o);
  const glm::vec2 d = glm::normalize(glm::vec2(1.0f, 0.5f));
  for (const auto& l : lines) {
    REQUIRE(l.points.size() > 10);
    for (const auto& p : l.points) {
      const glm::dvec2 q = p - glm::dvec2(l.seed);
      CHECK(std::abs(q.x * d.y - q.y * d.x) < 1e-4);  // on the seed's line
    }
    CHECK(glm::length(l.points[1] - l.points[0]) == doctest::Approx(0.7));  // arc-length steps
  }
  // Parallel: the second line is the first shifted by the seeds' offset.
  CHECK(lines[1].points[5].y - lines[0].points[5].y == doctest::Approx(3.0));
}

TEST_CASE("streamlines traced into kept lines: each line starts afresh, in float lanes and in double") {
  // A uniform flow along x at half-cell steps: from seed (x, y) the points are (x + 0.5 k, y), k = 0..steps.
  const auto uniform = sampled(32, 32, [](float, float) { return glm::vec2(1.0f, 0.0f); });
  for (const bool lanes : {true, false}) {
    v::StreamlineOptions o;
    o.step = 0.5f;
    o.singlePrecision = lanes;
    o.direction = v::Direction::Both;
    o.maxSteps = 20;
    std::vector<v::Streamline> kept;
    v::traceStreamlines(uniform, {{3.0f, 4.0f}, {5.0f, 6.0f}, {7.0f, 8.0f}}, o, kept);
    REQUIRE(kept.size() == 6);
    CHECK(kept[1].backward);
    // Fewer seeds, one direction, fewer steps: what the earlier lines held (the backward flags, 21 points each)
    // is gone.
    o.direction = v::Direction::Forward;
    o.maxSteps = 4;
    v::traceStreamlines(uniform, {{10.0f, 2.0f}, {12.0f, 9.0f}}, o, kept);
    REQUIRE(kept.size() == 2);
    for (size_t i = 0; i < 2; ++i) {
      CHECK_FALSE(kept[i].backward);
      REQUIRE(kept[i].points.size() == 5);
      for (int k = 0; k < 5; ++k) {
        CHECK(kept[i].points[k].x == doctest::Approx(kept[i].seed.x + 0.5 * k).epsilon(1e-6));
        CHECK(kept[i].points[k].y == doctest::Approx(kept[i].seed.y).epsilon(1e-6));
      }
    }
    CHECK(kept[1].seed == glm::vec2(12.0f, 9.0f));
  }
}

TEST_CASE("streamlines: the periodic wrap joins lines across the border; stopping rules; both directions") {
  const auto flow = sampled(16, 8, [](float, float) { return glm::vec2(1.0f, 0.0f); });
  v::StreamlineOptions o;
  o.step = 0.5f;
  o.maxLength = 6.0f;
  o.periodic = true;
  auto l = v::traceStreamlines(flow, {{13.0f, 3.0f}}, o)[0];
  CHECK(l.points.back().x == doctest::Approx(19.0));  // continuous across x = 15.5 .. 0
  CHECK(l.points.size() == 13);
  o.periodic = false;
  l = v::traceStreamlines(flow, {{13.0f, 3.0f}}, o)[0];
  CHECK(l.points.back().x <= 15.0f);  // stops where it would leave the domain
  CHECK(l.points.back().x == doctest::Approx(15.0));
  o.maxSteps = 3;
  CHECK(v::traceStreamlines(flow, {{1.0f, 3.0f}}, o)[0].points.size() == 4);  // the seed and 3 steps
  o.maxSteps = 2000;
  o.direction = v::Direction::Both;
  const auto both = v::traceStreamlines(flow, {{8.0f, 3.0f}}, o);
  REQUIRE(both.size() == 2);
  CHECK(!both[0].backward);
  CHECK(both[1].backward);
  CHECK(both[1].points.back().x < both[1].seed.x);
  const auto still = sampled(8, 8, [](float, float) { return glm::vec2(0.0f); });
  CHECK(v::traceStreamlines(still, {{3.0f, 3.0f}}, o)[0].points.size() == 1);  // terminal speed at the seed
  // A time step follows the field as given: twice the speed, twice the distance per step.
  const auto fast = sampled(32, 8, [](float, float) { return glm::vec2(2.0f, 0.0f); });
  o.direction = v::Direction::Forward;
  o.unit = v::StepUnit::Time;
  CHECK(v::traceStreamlines(fast, {{1.0f, 3.0f}}, o)[0].points[1].x == doctest::Approx(2.0));
}

TEST_CASE("streamlines: seeds on a rake and a grid; vorticity and divergence of a rotation") {
  const auto rake = v::parseSeeds("rake:0,0,4,2,5", 10, 10);
  REQUIRE(rake.size() == 5);
  CHECK(rake[0] == glm::vec2(0.0f, 0.0f));
  CHECK(rake[4] == glm::vec2(4.0f, 2.0f));
  CHECK(rake[2] == glm::vec2(2.0f, 1.0f));
  CHECK(v::parseSeeds("grid:3x2", 10, 7).size() == 6);
  CHECK_THROWS_AS(v::parseSeeds("rake:0,0,4", 10, 10), vislab::Error);
  CHECK_THROWS_AS(v::parseSeeds("grid:0x2", 10, 10), vislab::Error);
  CHECK_THROWS_AS(v::parseSeeds("ring:5", 10, 10), vislab::Error);
  const auto rot = sampled(16, 16, [](float x, float y) { return glm::vec2(-(y - 8.0f), x - 8.0f); });
  CHECK(v::vorticity(rot).at(8, 8) == doctest::Approx(2.0));
  CHECK(v::divergence(rot).at(5, 9) == doctest::Approx(0.0));
  CHECK(v::magnitude(rot).at(11, 12) == doctest::Approx(5.0));
  const std::string json = v::streamlinesJson(v::traceStreamlines(rot, {{10.0f, 8.0f}}, v::StreamlineOptions{}));
  CHECK(json.rfind("{\"streamlines\":[{\"points\":[[10.0,8.0],", 0) == 0);
}

#include "vislab/vector/lic.h"

TEST_CASE("LIC of a rotation correlates strongly along circles and weakly across them") {
  const int n = 129;
  const auto rot = sampled(n, n, [](float x, float y) { return glm::vec2(-(y - 64.0f), x - 64.0f); });
  v::LicOptions o;
  o.length = 10.0f;
  o.periodic = false;
  const auto lic = v::lineIntegralConvolution(rot, o);
  // Pearson correlation of the pixels at radius 20..50 with the pixel 2 cells further along the circle, and
  // with the pixel 2 cells further out.
  auto correlation = [&](bool along) {
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    int count = 0;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double dx = x - 64.0, dy = y - 64.0, r = std::hypot(dx, dy);
        if (r < 20.0 || r > 50.0) continue;
        const double a = std::atan2(dy, dx) + (along ? 2.0 / r : 0.0), rr = along ? r : r + 2.0;
        const int qx = static_cast<int>(std::lround(64.0 + rr * std::cos(a)));
        const int qy = static_cast<int>(std::lround(64.0 + rr * std::sin(a)));
        const double p = lic.at(x, y), q = lic.at(qx, qy);
        sx += p, sy += q, sxx += p * p, syy += q * q, sxy += p * q, ++count;
      }
    const double cov = sxy / count - sx / count * sy / count;
    return cov / std::sqrt((sxx / count - sx * sx / count / count) * (syy / count - sy * sy / count / count));
  };
  const double along = correlation(true), across = correlation(false);
  MESSAGE("LIC correlation along " << along << ", across " << across);
  CHECK(along > 0.7);
  CHECK(std::abs(across) < 0.2);
  // The noise is what the seed says: the same seed, the same picture; another seed, another.
  CHECK(v::lineIntegralConvolution(rot, o).data == lic.data);
  o.seed = 2;
  CHECK(v::lineIntegralConvolution(rot, o).data != lic.data);
  for (float x : lic.data) {
    CHECK(x >= 0.0f);
    CHECK(x <= 1.0f);
  }
}

TEST_CASE("LIC: eight lanes at once trace what one line at a time traces; a kept workspace changes nothing") {
  // A periodic field with every direction in it: the lanes (AVX2 where the processor has it) must follow the
  // same cells as the scalar lines, so the pictures agree; a workspace reused across calls and sizes gives what
  // a fresh one gives.
  const int n = 96;
  const float wave = 2.0f * 3.14159265f / n;
  const auto swirl = sampled(n, n, [&](float x, float y) { return glm::vec2(std::sin(wave * y), std::cos(wave * x)); });
  v::LicOptions o;
  o.length = 8.0f;
  const auto lanes = v::lineIntegralConvolution(swirl, o);
  o.vectorised = false;
  const auto scalar = v::lineIntegralConvolution(swirl, o);
  double diff = 0.0;
  for (size_t i = 0; i < lanes.data.size(); ++i) diff += std::abs(lanes.data[i] - scalar.data[i]);
  MESSAGE("mean |lanes - scalar| " << diff / lanes.data.size());
  CHECK(diff / lanes.data.size() < 1e-4);
  v::LicWorkspace ws;
  vislab::field::ScalarGrid out;
  const auto small = sampled(40, 24, [](float, float) { return glm::vec2(1.0f, 0.5f); });
  v::lineIntegralConvolution(small, o, ws, out);
  CHECK(out.data == v::lineIntegralConvolution(small, o).data);
  v::lineIntegralConvolution(swirl, o, ws, out);
  CHECK(out.data == scalar.data);
  // A uniform flow along x at one-cell steps: every line runs along its row through whole cells, so each pixel
  // is the mean of the noise over the 2k + 1 cells of its row centred on it (the row wraps), k = length / step.
  const auto flow = v::lineIntegralConvolution(sampled(64, 48, [](float, float) { return glm::vec2(1.0f, 0.0f); }), o);
  const auto noise = v::whiteNoise(64, 48, o.seed);
  const int kernel = static_cast<int>(o.length / o.step);
  double worst = 0.0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      double mean = 0.0;
      for (int i = -kernel; i <= kernel; ++i) mean += noise.atWrap(x + i, y);
      worst = std::max(worst, std::abs(flow.at(x, y) - mean / (2 * kernel + 1)));
    }
  CHECK(o.step == 1.0f);
  CHECK(worst < 1e-5);
}

TEST_CASE("LIC with a rippled kernel: the weighted mean by hand, and the phase moves the picture downstream") {
  // A uniform flow along x at one-cell steps: each pixel is the noise of its row weighted by
  // 1 + cos(2 pi m / ripple + phase) over m = -k..k, divided by the weights' sum (worked out here directly).
  const auto flow = sampled(64, 48, [](float, float) { return glm::vec2(1.0f, 0.0f); });
  const auto noise = v::whiteNoise(64, 48, 1);
  v::LicOptions o;
  o.length = 9.0f;
  o.ripple = 6.0f;
  for (const bool vectorised : {true, false})
    for (const float phase : {0.0f, 1.0f, 2.5f}) {
      o.phase = phase;
      o.vectorised = vectorised;
      const auto lic = v::lineIntegralConvolution(flow, o);
      double worst = 0.0;
      for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
          double sum = 0.0, weights = 0.0;
          for (int m = -9; m <= 9; ++m) {
            const double w = 1.0 + std::cos(2.0 * 3.14159265358979 * m / 6.0 + phase);
            sum += w * noise.atWrap(x + m, y);
            weights += w;
          }
          worst = std::max(worst, std::abs(lic.at(x, y) - sum / weights));
        }
      CHECK(worst < 1e-5);
    }
  // On a ring of 63 cells with a kernel of all 63 (k = 31) and a ripple of 9 (seven periods a turn), raising the
  // phase by 2 pi / 9 moves the picture one cell downstream exactly (up to float rounding).
  const auto ring = sampled(63, 8, [](float, float) { return glm::vec2(1.0f, 0.0f); });
  o.length = 31.0f;
  o.ripple = 9.0f;
  o.phase = 0.4f;
  const auto before = v::lineIntegralConvolution(ring, o);
  o.phase += 2.0f * 3.14159265f / 9.0f;
  const auto after = v::lineIntegralConvolution(ring, o);
  double moved = 0.0, still = 0.0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 63; ++x) {
      moved = std::max(moved, static_cast<double>(std::abs(after.at((x + 1) % 63, y) - before.at(x, y))));
      still = std::max(still, static_cast<double>(std::abs(after.at(x, y) - before.at(x, y))));
    }
  CHECK(moved < 1e-5);
  CHECK(still > 0.01);  // the picture did change
  // No ripple: the box kernel, whatever the phase.
  o.ripple = 0.0f;
  const auto box = v::lineIntegralConvolution(ring, o);
  o.phase = 0.0f;
  CHECK(v::lineIntegralConvolution(ring, o).data == box.data);
}

TEST_CASE("LIC: a field with NaN, infinite and zero vectors gives finite values in [0, 1]") {
  auto odd = sampled(32, 32, [](float x, float y) { return glm::vec2(1.0f, 0.3f * (x - y)); });
  odd.at(3, 4) = glm::vec2(std::nanf(""), 1.0f);
  odd.at(10, 10) = glm::vec2(std::numeric_limits<float>::infinity(), 0.0f);
  for (int x = 0; x < 32; ++x) odd.at(x, 20) = glm::vec2(0.0f);
  for (bool periodic : {true, false})
    for (bool vectorised : {true, false}) {
      v::LicOptions o;
      o.periodic = periodic;
      o.vectorised = vectorised;
      o.step = 5.0f;  // clamped to one cell
      for (float x : v::lineIntegralConvolution(odd, o).data) {
        REQUIRE(std::isfinite(x));
        CHECK(x >= 0.0f);
        CHECK(x <= 1.0f);
      }
    }
}

#include "vislab/vector/even_streamlines.h"

namespace {
// The smallest distance between points of different lines (a line's two entries count as one line).
double closestOtherLine(const std::vector<v::Streamline>& lines) {
  double best = 1e30;
  for (size_t a = 0; a < lines.size(); ++a)
    for (size_t b = a + 1; b < lines.size(); ++b) {
      if (a / 2 == b / 2) continue;
      for (const auto& p : lines[a].points)
        for (const auto& q : lines[b].points) best = std::min(best, glm::length(p - q));
    }
  return best;
}
}  // namespace

TEST_CASE("evenly spaced streamlines keep their separation and cover the domain") {
  v::StreamlineOptions o;
  o.step = 0.25f;
  o.maxSteps = 4000;
  v::EvenSpacing e;
  e.separation = 6.0f;
  // A uniform flow along x: horizontal lines d apart, each across the whole domain.
  const auto uniform = sampled(60, 40, [](float, float) { return glm::vec2(1.0f, 0.0f); });
  const auto rows = v::evenlySpacedStreamlines(uniform, o, e);
  std::vector<double> ys;
  for (size_t i = 0; i < rows.size(); i += 2) {
    CHECK(rows[i].seed.y == doctest::Approx(rows[i].points.back().y));
    ys.push_back(rows[i].seed.y);
  }
  std::sort(ys.begin(), ys.end());
  REQUIRE(ys.size() >= 6);
  for (size_t i = 1; i < ys.size(); ++i) CHECK(ys[i] - ys[i - 1] == doctest::Approx(6.0).epsilon(1e-4));
  CHECK(ys.front() <= 6.0);
  CHECK(ys.back() >= 39.0 - 6.0);
  // A rotation: circles about the centre; no two lines closer than d_test (less a step), and every cell within
  // d of some line.
  const auto rot = sampled(64, 64, [](float x, float y) { return glm::vec2(-(y - 31.5f), x - 31.5f); });
  const auto rings = v::evenlySpacedStreamlines(rot, o, e);
  MESSAGE((rings.size() / 2) << " lines in the rotation");
  CHECK(closestOtherLine(rings) >= 0.5 * 6.0 - 0.25 - 1e-6);
  int far = 0;
  for (int y = 0; y < 64; y += 3)
    for (int x = 0; x < 64; x += 3) {
      double best = 1e30;
      for (const auto& l : rings)
        for (const auto& p : l.points) best = std::min(best, glm::length(p - glm::dvec2(x, y)));
      far += best > 6.0;
    }
  CHECK(far == 0);
}

#include "vislab/vector/glyphs.h"

TEST_CASE("glyphs: placements, the four length modes and the outlines, against hand values") {
  v::GlyphOptions o;
  o.columns = 4;
  o.rows = 2;
  // A 16 x 8 field: glyph cells of 4 x 4, centres at (4 i + 2 - 0.5, 4 j + 2 - 0.5).
  const auto grid = v::glyphPositions(16, 8, o);
  REQUIRE(grid.size() == 8);
  CHECK(grid[0] == glm::vec2(1.5f, 1.5f));
  CHECK(grid[5] == glm::vec2(5.5f, 5.5f));
  o.placement = v::GlyphPlacement::Jittered;
  const auto jittered = v::glyphPositions(16, 8, o);
  REQUIRE(jittered.size() == 8);
  for (size_t i = 0; i < 8; ++i) {
    CHECK(std::abs(jittered[i].x - grid[i].x) <= 0.4f * 4.0f + 1e-5f);
    CHECK(std::abs(jittered[i].y - grid[i].y) <= 0.4f * 4.0f + 1e-5f);
  }
  CHECK(jittered != grid);
  // Poisson disc over 64 x 64 asking for 16 x 16: about 256 points, none closer than r.
  o.columns = o.rows = 16;
  o.placement = v::GlyphPlacement::PoissonDisc;
  const auto disc = v::glyphPositions(64, 64, o);
  const float r = std::sqrt(0.65f * 64.0f * 64.0f / 256.0f);
  CHECK(disc.size() > 180);
  CHECK(disc.size() < 340);
  float closest = 1e30f;
  for (size_t a = 0; a < disc.size(); ++a)
    for (size_t b = a + 1; b < disc.size(); ++b) closest = std::min(closest, glm::length(disc[a] - disc[b]));
  CHECK(closest >= r * (1.0f - 1e-5f));
  // Lengths: unit 2, the largest speed 4.
  CHECK(v::glyphLength(v::GlyphLength::Linear, 1.0f, 4.0f, 2.0f, 0.5f) == doctest::Approx(0.5f));
  CHECK(v::glyphLength(v::GlyphLength::Log, 1.0f, 4.0f, 2.0f, 0.5f) ==
        doctest::Approx(2.0 * std::log1p(25.0) / std::log1p(100.0)));
  CHECK(v::glyphLength(v::GlyphLength::Clamped, 1.0f, 4.0f, 2.0f, 0.5f) == doctest::Approx(1.0f));
  CHECK(v::glyphLength(v::GlyphLength::Clamped, 3.0f, 4.0f, 2.0f, 0.5f) == doctest::Approx(2.0f));
  CHECK(v::glyphLength(v::GlyphLength::Fixed, 0.1f, 4.0f, 2.0f, 0.5f) == doctest::Approx(2.0f));
  // A uniform flow (3, 4): every glyph points along (0.6, 0.8), the fastest (all) one glyph cell long.
  o.placement = v::GlyphPlacement::Grid;
  o.columns = o.rows = 4;
  const auto flow = sampled(16, 16, [](float, float) { return glm::vec2(3.0f, 4.0f); });
  const auto glyphs = v::makeGlyphs(flow, o, 5.0f);
  REQUIRE(glyphs.size() == 16);
  for (const auto& g : glyphs) {
    CHECK(g.speed == doctest::Approx(5.0f));
    CHECK(g.tip.x - g.base.x == doctest::Approx(0.6f * 4.0f));
    CHECK(g.tip.y - g.base.y == doctest::Approx(0.8f * 4.0f));
  }
  // Outlines: an arrow is its segment and a head from 70% of the way; a triangle's base is half the length wide.
  const v::Glyph g{{0.0f, 0.0f}, {10.0f, 0.0f}, 1.0f};
  const auto arrow = v::glyphOutline(g, v::GlyphKind::Arrows);
  CHECK(arrow.hasLine);
  CHECK(arrow.hasTriangle);
  CHECK(arrow.triangle[2] == glm::vec2(10.0f, 0.0f));
  CHECK(arrow.triangle[0] == glm::vec2(7.0f, 1.25f));
  const auto tri = v::glyphOutline(g, v::GlyphKind::Triangles);
  CHECK(!tri.hasLine);
  CHECK(glm::length(tri.triangle[0] - tri.triangle[1]) == doctest::Approx(5.0f));
  CHECK(!v::glyphOutline(g, v::GlyphKind::Lines).hasTriangle);
}

#include "vislab/vector/particles.h"

TEST_CASE("pathlines and streaklines: uniform flow, and the midpoint rule's exact growth on a rotation") {
  // Uniform (1, 0.5), h = 0.5: each step moves a particle by (0.5, 0.25).
  const auto flow = sampled(64, 64, [](float, float) { return glm::vec2(1.0f, 0.5f); });
  v::ParticleOptions o;
  o.trail = 5;
  v::ParticleTracer paths;
  paths.reset({{10.0f, 10.0f}}, o);
  for (int i = 0; i < 8; ++i) paths.advance(flow, 0.5);
  const auto& trail = paths.trails()[0].points;
  REQUIRE(trail.size() == 5);  // the last five positions, oldest first
  for (size_t k = 0; k < trail.size(); ++k) {
    CHECK(trail[k].x == doctest::Approx(10.0 + 0.5 * (4 + k)));
    CHECK(trail[k].y == doctest::Approx(10.0 + 0.25 * (4 + k)));
  }
  o.mode = v::ParticleMode::Streaklines;
  v::ParticleTracer streaks;
  streaks.reset({{10.0f, 10.0f}}, o);
  for (int i = 0; i < 8; ++i) streaks.advance(flow, 0.5);
  const auto& streak = streaks.trails()[0].points;
  REQUIRE(streak.size() == 5);  // released at steps 4..8, the newest at the seed
  CHECK(streak.back() == glm::dvec2(10.0, 10.0));
  for (size_t k = 0; k < streak.size(); ++k) CHECK(streak[k].x == doctest::Approx(10.0 + 0.5 * (4 - k)));
  // The rotation v = (-(y - 32), x - 32): one midpoint step multiplies the radius by sqrt(1 + h^4 / 4) exactly
  // ((I + h R + h^2 R^2 / 2) with R^2 = -I), so after N steps it is r (1 + h^4 / 4)^(N / 2); in a steady flow
  // the streak lies on the same circle.
  const auto rot = sampled(64, 64, [](float x, float y) { return glm::vec2(-(y - 32.0f), x - 32.0f); });
  const double h = 0.05, r = 12.0;
  o.trail = 1000;
  o.lifetime = 0;
  for (auto mode : {v::ParticleMode::Pathlines, v::ParticleMode::Streaklines}) {
    o.mode = mode;
    v::ParticleTracer t;
    t.reset({{32.0f + 12.0f, 32.0f}}, o);
    for (int i = 0; i < 100; ++i) t.advance(rot, h);
    const auto& pts = t.trails()[0].points;
    REQUIRE(pts.size() == 101);
    const double oldest = glm::length(pts.front() - glm::dvec2(32.0)) / r;  // 100 steps old in either mode
    const double newest = glm::length(pts.back() - glm::dvec2(32.0)) / r;
    const double grown = std::pow(1.0 + h * h * h * h / 4.0, 50.0);
    CHECK((mode == v::ParticleMode::Pathlines ? newest : oldest) == doctest::Approx(grown).epsilon(1e-9));
    CHECK((mode == v::ParticleMode::Pathlines ? oldest : newest) == doctest::Approx(1.0).epsilon(1e-9));
  }
  // A pathline starts again from its seed after its lifetime.
  o.mode = v::ParticleMode::Pathlines;
  o.lifetime = 3;
  v::ParticleTracer young;
  young.reset({{5.0f, 5.0f}}, o);
  for (int i = 0; i < 4; ++i) young.advance(flow, 1.0);
  CHECK(young.trails()[0].points.size() == 1);
  CHECK(young.trails()[0].points.back() == glm::dvec2(5.0, 5.0));
}

#include "vislab/util/simplify.h"

TEST_CASE("Douglas-Peucker keeps the corners and drops what lies within the tolerance") {
  // A straight run with a bump of 0.2 and a right-angle corner: at tolerance 0.5 only the ends and the corner
  // stay; at 0.1 the bump's tip stays too, and (1, 0), (3, 0) lie 0.2 / hypot(2, 0.2) = 0.0995 from its chords.
  const std::vector<glm::vec2> line = {{0, 0}, {1, 0}, {2, 0.2f}, {3, 0}, {4, 0}, {4, 1}, {4, 2}};
  const auto coarse = vislab::util::simplifyPolyline(line, 0.5f);
  CHECK(coarse == std::vector<glm::vec2>{{0, 0}, {4, 0}, {4, 2}});
  const auto fine = vislab::util::simplifyPolyline(line, 0.1f);
  CHECK(fine == std::vector<glm::vec2>{{0, 0}, {2, 0.2f}, {4, 0}, {4, 2}});
  CHECK(vislab::util::simplifyPolyline(line, 0.09f).size() == 6);
  CHECK(vislab::util::simplifyPolyline({{1, 1}, {2, 2}}, 1.0f).size() == 2);
}

TEST_CASE("streaklines refined: inserted particles where a particle released then would be") {
  // Uniform (4, 2), h = 0.5: neighbours drift sqrt(5) = 2.24 cells apart each step; with a largest gap of 0.5
  // each gap gets four particles at release times a fifth of a step apart, exactly on the line (a Hermite curve
  // through positions linear in the release time is that line): the particle released at r is at
  // seed + (steps - r) h v.
  const auto flow = sampled(64, 64, [](float, float) { return glm::vec2(4.0f, 2.0f); });
  v::ParticleOptions o;
  o.mode = v::ParticleMode::Streaklines;
  o.trail = 6;
  o.maxGap = 0.5f;
  o.periodic = false;
  v::ParticleTracer t;
  t.reset({{8.0f, 8.0f}}, o);
  for (int i = 0; i < 10; ++i) t.advance(flow, 0.5);
  const auto& s = t.trails()[0];
  REQUIRE(s.points.size() == s.released.size());
  CHECK(s.released.front() == doctest::Approx(5.0));  // released more than six steps ago: gone
  CHECK(s.released.back() == 10.0);
  CHECK(s.points.size() == 5 * 5 + 1);  // steps 5..10, four between each pair
  for (size_t k = 0; k < s.points.size(); ++k) {
    const double age = 10.0 - s.released[k];
    CHECK(s.points[k].x == doctest::Approx(8.0 + age * 2.0).epsilon(1e-12));
    CHECK(s.points[k].y == doctest::Approx(8.0 + age * 1.0).epsilon(1e-12));
    if (k > 0) {
      CHECK(s.released[k] > s.released[k - 1]);
      CHECK(glm::length(s.points[k] - s.points[k - 1]) <= 0.5 + 1e-9);
    }
  }
  // A rotation about (32, 32) at radius 10, h = 0.3: neighbours 3 cells apart along the circle. The inserted
  // particles lie on the released particles' spiral to within the Hermite curve's error over a 0.3 radian arc
  // (tangents exact for quadratics: an error of order r 0.3^4 / 384 = 2e-4 cells; checked at 1e-3), and every
  // gap is within the largest.
  const auto rot = sampled(64, 64, [](float x, float y) { return glm::vec2(-(y - 32.0f), x - 32.0f); });
  o.trail = 12;
  o.periodic = true;
  v::ParticleTracer r;
  r.reset({{42.0f, 32.0f}}, o);
  for (int i = 0; i < 12; ++i) r.advance(rot, 0.3);
  const auto& c = r.trails()[0];
  REQUIRE(c.points.size() > 60);
  double lo = 1e9, hi = 0.0;
  for (size_t k = 0; k < c.points.size(); ++k) {
    const double radius = glm::length(c.points[k] - glm::dvec2(32.0));
    if (c.released[k] == std::floor(c.released[k])) {  // released particles: the midpoint rule's spiral
      lo = std::min(lo, radius);
      hi = std::max(hi, radius);
    }
    if (k > 0) CHECK(glm::length(c.points[k] - c.points[k - 1]) <= 0.5 + 1e-9);
  }
  for (const auto& p : c.points) {
    const double radius = glm::length(p - glm::dvec2(32.0));
    CHECK(radius >= lo - 1e-3);
    CHECK(radius <= hi + 1e-3);
  }
  // The cap: at most maxInserted inserted particles per streak (the released ones all stay).
  o.maxInserted = 20;
  v::ParticleTracer capped;
  capped.reset({{42.0f, 32.0f}}, o);
  for (int i = 0; i < 12; ++i) capped.advance(rot, 0.3);
  const auto& rel = capped.trails()[0].released;
  CHECK(std::count_if(rel.begin(), rel.end(), [](double x) { return x != std::floor(x); }) == 20);
  CHECK(rel.size() == 12 + 20);
}

TEST_CASE("streamlines in float lanes (for drawing) follow the double lines, stop where they stop, survive NaN") {
  // A rotation, a saddle and a uniform flow toward the border, each integrator, both directions: the float lanes
  // (AVX2 where the processor has it; else the double lanes) within 1e-3 cells of the double lines, point for point
  // (the saddle's lines run for 50 cells, so its small float errors grow as they do along its hyperbolas). RK4's
  // 16000 samples here read the table of cell corners, Euler's and RK2's (fewer than 2 x 4096) gather from the field.
  const auto rot = sampled(64, 64, [](float x, float y) { return glm::vec2(-(y - 32.0f), x - 32.0f); });
  const auto saddle = sampled(64, 64, [](float x, float y) { return glm::vec2(x - 32.0f, -(y - 32.0f)); });
  const auto flow = sampled(64, 64, [](float, float) { return glm::vec2(1.0f, 0.25f); });
  // Off the saddle's axes: a line into its stagnation point stops where float and double round differently.
  const std::vector<glm::vec2> seeds = {{40.3f, 31.7f}, {20.2f, 25.1f}, {33.4f, 50.2f}, {5.3f, 5.6f}};
  for (const auto* field : {&rot, &saddle, &flow})
    for (auto m : {v::Integrator::Euler, v::Integrator::RK2, v::Integrator::RK4})
      for (bool periodic : {false, true}) {
        if (periodic && field != &flow) continue;  // wrapped, the rotation and the saddle jump at the border
        v::StreamlineOptions o;
        o.integrator = m;
        o.step = 0.1f;
        o.maxSteps = 500;
        o.direction = v::Direction::Both;
        o.periodic = periodic;
        const auto exact = v::traceStreamlines(*field, seeds, o);
        o.singlePrecision = true;
        const auto fast = v::traceStreamlines(*field, seeds, o);
        REQUIRE(fast.size() == exact.size());
        double worst = 0.0;
        for (size_t i = 0; i < fast.size(); ++i) {
          // A clamped line may take one step more or less where float and double disagree on leaving the domain.
          const size_t n = std::min(fast[i].points.size(), exact[i].points.size());
          CHECK(n + (periodic ? 0 : 1) >= std::max(fast[i].points.size(), exact[i].points.size()));
          CHECK(fast[i].backward == exact[i].backward);
          for (size_t k = 0; k < n; ++k) worst = std::max(worst, glm::length(fast[i].points[k] - exact[i].points[k]));
        }
        CHECK(worst < 1e-3);
      }
  // Time steps, a terminal speed and a length limit stop the lanes where they stop the double lines.
  v::StreamlineOptions o;
  o.unit = v::StepUnit::Time;
  o.step = 0.05f;
  o.maxLength = 7.0f;
  o.terminalSpeed = 2.0f;
  o.singlePrecision = true;
  const auto cut = v::traceStreamlines(rot, {{40.0f, 32.0f}, {33.0f, 32.0f}}, o);
  CHECK(cut[1].points.size() == 1);  // |v| = 1 < 2 at the seed: no step
  o.singlePrecision = false;
  CHECK(v::traceStreamlines(rot, {{40.0f, 32.0f}}, o)[0].points.size() == cut[0].points.size());
  // NaN and infinite vectors: lines stop, nothing reads outside the field.
  auto odd = flow;
  for (int x = 0; x < 64; ++x)
    odd.at(x, 10) = glm::vec2(std::nanf(""), 1.0f), odd.at(x, 12) = glm::vec2(INFINITY, 0.0f);
  o = v::StreamlineOptions{};
  o.singlePrecision = true;
  o.periodic = true;
  o.maxSteps = 2000;
  for (const auto& l : v::traceStreamlines(odd, v::gridSeeds(8, 8, 64, 64), o))
    for (const auto& p : l.points) REQUIRE((std::isfinite(p.x) && std::isfinite(p.y)));
}

TEST_CASE("wrapped segments: shifted into the domain by whole periods, the border crossing left out, buffer reused") {
  // w = 4: x's period is floor((x + 0.5) / 4), so 2 and 3 lie in period 0 and 3.6, 4.2 and 5 in period 1.
  v::Streamline line;
  line.points = {{2.0, 1.0}, {3.0, 1.0}, {3.6, 1.0}, {4.2, 1.0}, {5.0, 1.0}};
  const std::vector<glm::vec2> expected = {{2.0f, 1.0f}, {3.0f, 1.0f}, {-0.4f, 1.0f},
                                           {0.2f, 1.0f}, {0.2f, 1.0f}, {1.0f, 1.0f}};
  std::vector<glm::vec2> out(100, glm::vec2(7.0f));  // a kept buffer holding an earlier frame's points
  v::wrappedSegments({line}, 4, 4, 0.0f, out);
  REQUIRE(out.size() == expected.size());
  for (size_t i = 0; i < out.size(); ++i) {
    CHECK(out[i].x == doctest::Approx(expected[i].x).epsilon(1e-6));
    CHECK(out[i].y == doctest::Approx(expected[i].y));
  }
  CHECK(v::wrappedSegments({line}, 4, 4) == out);
  v::wrappedSegments({}, 4, 4, 0.0f, out);
  CHECK(out.empty());
}

TEST_CASE("streamlines end at exactly the maximum length, as vtkStreamTracer shortens the last step") {
  // A uniform flow along x: steps of 0.7 reach 4.9 after 7 steps; the 8th would end at 5.6 and is cut at 5.
  const auto flow = sampled(32, 8, [](float, float) { return glm::vec2(1.0f, 0.0f); });
  for (auto m : {v::Integrator::Euler, v::Integrator::RK2, v::Integrator::RK4, v::Integrator::RK45})
    for (bool single : {false, true}) {
      CAPTURE(static_cast<int>(m));
      CAPTURE(single);
      v::StreamlineOptions o;
      o.integrator = m;
      o.step = 0.7f;
      o.minStep = o.maxStep = 0.7f;  // RK45 held to the same steps
      o.maxLength = 5.0f;
      o.singlePrecision = single;
      const auto l = v::traceStreamlines(flow, {{2.0f, 3.0f}}, o)[0];
      REQUIRE(l.points.size() == 9);
      CHECK(l.points.back().x == doctest::Approx(7.0).epsilon(1e-6));
      CHECK(l.points[7].x == doctest::Approx(6.9).epsilon(1e-5));
      CHECK(v::traceStreamline(flow, {2.0, 3.0}, o, false).points.back().x == doctest::Approx(7.0).epsilon(1e-6));
    }
}
