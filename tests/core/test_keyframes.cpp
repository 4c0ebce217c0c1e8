// Keyframe interpolation (anim/keyframes.h) against values worked out by hand.
#include <doctest/doctest.h>

#include <vector>

#include "vislab/anim/keyframes.h"

using namespace vislab::anim;

TEST_CASE("eases reshape the segment's parameter as their formulas say") {
  CHECK(ease(Ease::None, 0.3) == doctest::Approx(0.3));
  CHECK(ease(Ease::In, 0.5) == doctest::Approx(0.25));
  CHECK(ease(Ease::Out, 0.5) == doctest::Approx(0.75));
  CHECK(ease(Ease::InOut, 0.25) == doctest::Approx(0.15625));  // 3/16 - 2/64
  for (Ease e : {Ease::None, Ease::In, Ease::Out, Ease::InOut}) {
    CHECK(ease(e, 0.0) == 0.0);
    CHECK(ease(e, 1.0) == 1.0);
  }
  CHECK(easeNames().find("in-out") == static_cast<int>(Ease::InOut));
  CHECK(interpNames().find("smooth") == static_cast<int>(Interp::Smooth));
}

TEST_CASE("a time falls in its segment; before the first key and after the last the end keys hold") {
  const std::vector<double> t = {0.0, 2.0, 6.0};
  CHECK(segmentAt(t, -1.0).index == 0);
  CHECK(segmentAt(t, -1.0).u == 0.0);
  CHECK(segmentAt(t, 1.0).index == 0);
  CHECK(segmentAt(t, 1.0).u == doctest::Approx(0.5));
  CHECK(segmentAt(t, 3.0).index == 1);
  CHECK(segmentAt(t, 3.0).u == doctest::Approx(0.25));
  CHECK(segmentAt(t, 6.0).index == 2);
  CHECK(segmentAt(t, 9.0).index == 2);
  CHECK(segmentAt(t, 9.0).u == 0.0);
}

TEST_CASE("step, linear and smooth tracks between hand-made keys") {
  const std::vector<double> t = {0.0, 2.0, 6.0};
  const std::vector<std::vector<double>> v = {{0, 10}, {4, 10}, {0, 2}};
  CHECK(interpolate(t, v, Interp::Linear, Ease::None, 1.0) == std::vector<double>{2, 10});
  CHECK(interpolate(t, v, Interp::Linear, Ease::None, 3.0) == std::vector<double>{3, 8});
  CHECK(interpolate(t, v, Interp::Step, Ease::None, 5.9) == std::vector<double>{4, 10});
  CHECK(interpolate(t, v, Interp::Linear, Ease::None, 7.0) == std::vector<double>{0, 2});
  // Linear with ease in at the middle of the first segment: u = 0.25 of the way, 1 of 4.
  CHECK(interpolate(t, v, Interp::Linear, Ease::In, 1.0)[0] == doctest::Approx(1.0));

  // Smooth through (0, 0), (1, 1), (2, 4): tangents 1 (one-sided), 2, 3 (one-sided); Hermite at u = 1/2 is
  // (p0 + p1) / 2 + h (m0 - m1) / 8.
  const std::vector<double> ts = {0.0, 1.0, 2.0};
  const std::vector<std::vector<double>> p = {{0}, {1}, {4}};
  CHECK(interpolate(ts, p, Interp::Smooth, Ease::None, 0.5)[0] == doctest::Approx(0.375));
  CHECK(interpolate(ts, p, Interp::Smooth, Ease::None, 1.5)[0] == doctest::Approx(2.375));
  CHECK(interpolate(ts, p, Interp::Smooth, Ease::None, 1.0)[0] == 1.0);  // through its keys
  // Keys on a line with uneven times: every tangent is the line's slope, so smooth equals linear.
  const std::vector<double> tl = {0.0, 1.0, 3.0};
  const std::vector<std::vector<double>> line = {{0}, {2}, {6}};
  CHECK(interpolate(tl, line, Interp::Smooth, Ease::None, 2.0)[0] == doctest::Approx(4.0));
  CHECK(interpolate(tl, line, Interp::Smooth, Ease::None, 0.25)[0] == doctest::Approx(0.5));
  // A single key holds everywhere.
  CHECK(interpolate(std::vector<double>{3.0}, std::vector<std::vector<double>>{{7}}, Interp::Smooth, Ease::None,
                    -5.0)[0] == 7.0);
}
