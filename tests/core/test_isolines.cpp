#include <doctest/doctest.h>

#include <cmath>

#include "vislab/isolines/marching_squares.h"
#include "vislab/isolines/polyline.h"

namespace iso = vislab::isolines;
using vislab::field::ScalarGrid;

namespace {
// A single cell with corners v0 (0,0), v1 (1,0), v2 (1,1), v3 (0,1).
ScalarGrid cell(float v0, float v1, float v2, float v3) {
  ScalarGrid g(2, 2);
  g.at(0, 0) = v0;
  g.at(1, 0) = v1;
  g.at(1, 1) = v2;
  g.at(0, 1) = v3;
  return g;
}
// True when the segment joins points a and b (either direction), within 1e-6.
bool joins(const iso::Segment& s, float ax, float ay, float bx, float by) {
  auto near = [](float p, float q) { return std::fabs(p - q) < 1e-6f; };
  return (near(s.x0, ax) && near(s.y0, ay) && near(s.x1, bx) && near(s.y1, by)) ||
         (near(s.x0, bx) && near(s.y0, by) && near(s.x1, ax) && near(s.y1, ay));
}
}  // namespace

TEST_CASE("marching squares: every one of the 16 cases on one cell, midpoint placement") {
  // Corner k is above rho = 0.5 (value 1) when bit k of the case is set, else below (value 0).
  // Edge midpoints: bottom (0.5, 0), right (1, 0.5), top (0.5, 1), left (0, 0.5).
  struct Mid {
    float x, y;
  };
  const Mid B{0.5f, 0}, R{1, 0.5f}, T{0.5f, 1}, L{0, 0.5f};
  // Expected edge pairs per case, worked out from the corner labels (saddles with the centre below rho:
  // the midpoint decider on 0/1 corners gives centre 0.5, not above 0.5).
  const std::vector<std::vector<std::pair<Mid, Mid>>> expected = {
      {},       {{L, B}}, {{B, R}},         {{L, R}}, {{R, T}}, {{L, B}, {R, T}}, {{B, T}}, {{L, T}},
      {{T, L}}, {{B, T}}, {{B, R}, {T, L}}, {{R, T}}, {{R, L}}, {{B, R}},         {{L, B}}, {}};
  iso::Options o;
  o.placement = iso::Placement::Midpoint;
  o.decider = iso::Decider::Midpoint;
  for (int c = 0; c < 16; ++c) {
    const auto g = cell(c & 1 ? 1.f : 0.f, c & 2 ? 1.f : 0.f, c & 4 ? 1.f : 0.f, c & 8 ? 1.f : 0.f);
    CHECK(iso::caseIndex(g.at(0, 0), g.at(1, 0), g.at(1, 1), g.at(0, 1), 0.5f) == c);
    const auto segs = iso::marchingSquares(g, 0.5f, o);
    INFO("case " << c);
    REQUIRE(segs.size() == expected[c].size());
    for (size_t k = 0; k < segs.size(); ++k)
      CHECK(joins(segs[k], expected[c][k].first.x, expected[c][k].first.y, expected[c][k].second.x,
                  expected[c][k].second.y));
  }
}

TEST_CASE("marching squares: every case with linear interpolation lands on rho") {
  // Corners 0 or 4, rho = 1: crossings at t = 1/4 from the below corner.
  for (int c = 1; c < 15; ++c) {
    const auto g = cell(c & 1 ? 4.f : 0.f, c & 2 ? 4.f : 0.f, c & 4 ? 4.f : 0.f, c & 8 ? 4.f : 0.f);
    const auto segs = iso::marchingSquares(g, 1.0f);
    REQUIRE(!segs.empty());
    for (const auto& s : segs) {
      for (auto [x, y] : {std::pair{s.x0, s.y0}, std::pair{s.x1, s.y1}}) {
        // Bilinear value at the end point (which lies on an edge) equals rho.
        const float v =
            (1 - x) * (1 - y) * g.at(0, 0) + x * (1 - y) * g.at(1, 0) + x * y * g.at(1, 1) + (1 - x) * y * g.at(0, 1);
        CHECK(v == doctest::Approx(1.0));
        const float frac = std::fmod(x + y, 1.0f);  // the coordinate along the edge
        CHECK((std::fabs(frac - 0.25f) < 1e-6f || std::fabs(frac - 0.75f) < 1e-6f));
      }
    }
  }
  // A hand case: v0 = 0, v1 = 2, rho = 0.5 -> bottom crossing at x = 0.25.
  const auto s = iso::marchingSquares(cell(0, 2, 2, 0), 0.5f);
  REQUIRE(s.size() == 1);
  CHECK(joins(s[0], 0.25f, 0.0f, 0.25f, 1.0f));
}

TEST_CASE("saddles: the deciders disagree and each gives its own topology") {
  // Case 5: v0 = v2 = 1 above, v1 = v3 below; rho = 0.5. Corners 1, 0.4, 1, -1: mean 0.35 (below), the
  // bilinear saddle (1*1 - 0.4*(-1)) / (1 + 1 - 0.4 + 1) = 1.4 / 2.6 = 0.538 (above).
  const auto g = cell(1.0f, 0.4f, 1.0f, -1.0f);
  CHECK(iso::saddleValue(1, 0.4f, 1, -1, iso::Decider::Midpoint) == doctest::Approx(0.35));
  CHECK(iso::saddleValue(1, 0.4f, 1, -1, iso::Decider::Asymptotic) == doctest::Approx(1.4 / 2.6));
  iso::Options mid, asy;
  mid.placement = asy.placement = iso::Placement::Midpoint;
  mid.decider = iso::Decider::Midpoint;
  asy.decider = iso::Decider::Asymptotic;
  const auto a = iso::marchingSquares(g, 0.5f, mid), b = iso::marchingSquares(g, 0.5f, asy);
  REQUIRE(a.size() == 2);
  REQUIRE(b.size() == 2);
  // Midpoint (centre below): the above corners v0 and v2 are cut off: left-bottom and right-top.
  CHECK(joins(a[0], 0, 0.5f, 0.5f, 0));
  CHECK(joins(a[1], 1, 0.5f, 0.5f, 1));
  // Asymptotic (centre above): v0 and v2 connect; the below corners v1 and v3 are cut off.
  CHECK(joins(b[0], 0.5f, 0, 1, 0.5f));
  CHECK(joins(b[1], 0.5f, 1, 0, 0.5f));
  // Case 10 mirrored: v1 = v3 = 1 above.
  const auto h = cell(0.4f, 1.0f, -1.0f, 1.0f);
  CHECK(iso::caseIndex(0.4f, 1, -1, 1, 0.5f) == 10);
  const auto c = iso::marchingSquares(h, 0.5f, mid), d = iso::marchingSquares(h, 0.5f, asy);
  CHECK(joins(c[0], 0.5f, 0, 1, 0.5f));  // centre below: cut off v1
  CHECK(joins(d[0], 0, 0.5f, 0.5f, 0));  // centre above: cut off v0
}

TEST_CASE("a circle's isoline: within 1e-3 of the true circle, length converges, stitched closed") {
  double prevErr = 1e9;
  for (int n : {32, 64, 128}) {
    // f = r^2 on [-1, 1]^2 sampled at n x n vertices; isoline f = 0.25 is the circle of radius 0.5.
    ScalarGrid g(n, n);
    const float h = 2.0f / (n - 1);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const float x = -1 + i * h, y = -1 + j * h;
        g.at(i, j) = std::sqrt(x * x + y * y);  // the radius itself: linear along edges except curvature
      }
    const auto segs = iso::marchingSquares(g, 0.5f);
    float maxDev = 0;
    for (const auto& s : segs)
      for (auto [x, y] : {std::pair{s.x0, s.y0}, std::pair{s.x1, s.y1}}) {
        const float px = -1 + x * h, py = -1 + y * h;
        maxDev = std::max(maxDev, std::fabs(std::sqrt(px * px + py * py) - 0.5f));
      }
    if (n == 128) CHECK(maxDev < 1e-3f);
    const auto lines = iso::stitch(segs);
    REQUIRE(lines.size() == 1);
    CHECK(lines[0].closed);
    CHECK(lines[0].points.size() == segs.size());
    const double err = std::fabs(iso::length(lines[0]) * h - 2 * 3.14159265358979 * 0.5);
    CHECK(err < prevErr);  // converges as the grid refines
    prevErr = err;
  }
  CHECK(prevErr < 2e-3);
}

TEST_CASE("levels for n = 1, 2, 10 and the degenerate inputs") {
  CHECK(iso::isolineLevels(1, 2, 5) == std::vector<float>{2});
  CHECK(iso::isolineLevels(2, 2, 5) == std::vector<float>{2, 5});
  const auto ten = iso::isolineLevels(10, 0, 9);
  REQUIRE(ten.size() == 10);
  CHECK(ten[3] == doctest::Approx(3.0));
  CHECK(iso::isolineLevels(0, 0, 1).empty());
  CHECK(iso::isolineLevels(3, 2, 1).empty());  // min > max
  CHECK(iso::isolineLevels(3, std::nanf(""), 1).empty());
}

TEST_CASE("NaN cells give no segment, a constant field gives none, periodic adds the wrap cells") {
  ScalarGrid g(3, 3, 0.0f);
  g.at(1, 1) = 1.0f;
  CHECK(iso::marchingSquares(g, 0.5f).size() == 4);  // a diamond around the centre
  g.at(0, 0) = std::nanf("");
  CHECK(iso::marchingSquares(g, 0.5f).size() == 3);  // the cell with the NaN corner is skipped
  CHECK(iso::marchingSquares(ScalarGrid(4, 4, 2.0f), 2.0f).empty());
  // A bump at the corner (0, 0) of a periodic grid: its loop is split over four corners of the domain.
  ScalarGrid p(4, 4, 0.0f);
  p.at(0, 0) = 1.0f;
  iso::Options o;
  o.periodic = true;
  CHECK(iso::marchingSquares(p, 0.5f).size() == 1);  // non-periodic: only cell (0, 0)
  const auto segs = iso::marchingSquares(p, 0.5f, o);
  CHECK(segs.size() == 4);
  CHECK(iso::stitch(segs).size() == 4);  // cut at the seams into open pieces
}

TEST_CASE("label placement avoids overlaps") {
  iso::Polyline a{{{0, 0}, {10, 0}}, false}, b{{{0, 0.5f}, {10, 0.5f}}, false}, c{{{0, 5}, {10, 5}}, false};
  const auto labels = iso::placeLabels({a, b, c}, 1.0f, 2.0f, 1.0f);
  REQUIRE(labels.size() == 2);  // b's label would overlap a's
  CHECK(labels[0].center.x == doctest::Approx(5.0));
  CHECK(labels[1].polyline == 2);
}
