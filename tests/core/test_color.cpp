#include <doctest/doctest.h>

#include <set>
#include <string>

#include <cmath>

#include "vislab/color/color_mapping.h"
#include "vislab/color/colormap.h"
#include "vislab/util/error.h"

namespace c = vislab::color;

TEST_CASE("turbo: N = 256 is the published table; first and last entries by hand") {
  const auto t = c::colormapTable(c::ColormapKind::Turbo, 256);
  const c::Rgb* ref = c::turboTable();
  for (int i = 0; i < 256; ++i) {
    CHECK(t[i].r == doctest::Approx(ref[i].r).epsilon(1e-6));
    CHECK(t[i].b == doctest::Approx(ref[i].b).epsilon(1e-6));
  }
  // Google's published values (turbo_colormap_data[0] and [255]).
  CHECK(ref[0].r == doctest::Approx(0.18995));
  CHECK(ref[0].g == doctest::Approx(0.07176));
  CHECK(ref[0].b == doctest::Approx(0.23217));
  CHECK(ref[255].r == doctest::Approx(0.47960));
  CHECK(ref[255].b == doctest::Approx(0.01055));
  CHECK(ref[128].r == doctest::Approx(0.64362));  // middle entry of the table
}

TEST_CASE("turbo: N = 2 and N = 7 match hand interpolation") {
  const c::Rgb* ref = c::turboTable();
  const auto t2 = c::colormapTable(c::ColormapKind::Turbo, 2);
  REQUIRE(t2.size() == 2);
  CHECK(t2[0].g == doctest::Approx(ref[0].g));
  CHECK(t2[1].g == doctest::Approx(ref[255].g));
  // N = 7: t_k = k / 6 * 255; k = 1 -> 42.5, halfway between entries 42 and 43.
  const auto t7 = c::colormapTable(c::ColormapKind::Turbo, 7);
  REQUIRE(t7.size() == 7);
  CHECK(t7[1].r == doctest::Approx(0.5 * (ref[42].r + ref[43].r)));
  CHECK(t7[1].g == doctest::Approx(0.5 * (ref[42].g + ref[43].g)));
  // k = 2 -> 85 exactly.
  CHECK(t7[2].b == doctest::Approx(ref[85].b));
  // k = 5 -> 212.5.
  CHECK(t7[5].g == doctest::Approx(0.5 * (ref[212].g + ref[213].g)));
}

TEST_CASE("other maps at their defining points") {
  const auto by = c::colormapTable(c::ColormapKind::BlueYellow, 3);
  CHECK(by[0].b == doctest::Approx(0.9));
  CHECK(by[1].r == doctest::Approx(0.6));
  CHECK(by[2].g == doctest::Approx(0.9));
  const auto heat = c::colormapTable(c::ColormapKind::Heat, 3);
  CHECK(heat[0].r == 0.0f);
  CHECK(heat[1].r == doctest::Approx(1.0));
  CHECK(heat[1].g == doctest::Approx(0.0));
  CHECK(heat[2].b == doctest::Approx(1.0));
  const auto gray = c::colormapTable(c::ColormapKind::Grayscale, 5);
  CHECK(gray[1].g == doctest::Approx(0.25));
  CHECK(c::colormapFromName("blue-yellow") == c::ColormapKind::BlueYellow);
  CHECK_THROWS_AS(c::colormapFromName("nope"), vislab::Error);
}

TEST_CASE("the colormap table: one row per kind, its name both ways, every map in [0, 1] from black-ish to its end") {
  const auto& kinds = c::allColormaps();
  REQUIRE(kinds.size() == static_cast<size_t>(c::colormapNames().count()));
  std::set<std::string> names;
  for (size_t i = 0; i < kinds.size(); ++i) {
    CHECK(static_cast<size_t>(kinds[i]) == i);  // the menu's order is the enum's
    const std::string n = c::colormapName(kinds[i]);
    CHECK(names.insert(n).second);
    CHECK(c::colormapFromName(n) == kinds[i]);
    for (float t : {0.0f, 0.5f, 1.0f}) {
      const c::Rgb x = c::colormapAt(kinds[i], t);
      CHECK((x.r >= 0 && x.r <= 1 && x.g >= 0 && x.g <= 1 && x.b >= 0 && x.b <= 1));
    }
  }
  // The names sessions and the command line have always used.
  CHECK(names == std::set<std::string>{"turbo", "grayscale", "rainbow", "heat", "blue-yellow", "custom", "viridis",
                                       "cividis", "diverging", "cyclic", "preset"});
}

TEST_CASE("mapping: clamping, bands, out-of-range and NaN colours, log and diverging positions") {
  c::ColorMapping m;
  m.clampMin = 0.0f;
  m.clampMax = 10.0f;
  const auto table = c::colormapTable(c::ColormapKind::Grayscale, 4);  // 0, 1/3, 2/3, 1
  CHECK(c::mapValue(m, table, -5.0f).r == 0.0f);                       // clamped low
  CHECK(c::mapValue(m, table, 50.0f).r == doctest::Approx(1.0));       // clamped high
  CHECK(c::mapValue(m, table, 2.4f).r == doctest::Approx(0.0));        // band floor(0.24 * 4) = 0
  CHECK(c::mapValue(m, table, 2.6f).r == doctest::Approx(1.0 / 3));    // band 1
  m.distinctOutOfRange = true;
  m.belowColor = {0.1f, 0.2f, 0.3f};
  CHECK(c::mapValue(m, table, -1.0f).g == doctest::Approx(0.2));
  CHECK(c::mapValue(m, table, std::nanf("")).r == doctest::Approx(m.nanColor.r));
  m.scaling = c::Scaling::Log;
  CHECK(c::normalizedPosition(m, 10.0f) == doctest::Approx(1.0));
  CHECK(c::normalizedPosition(m, 1.0f) == doctest::Approx(std::log(2.0) / std::log(11.0)));
  m.scaling = c::Scaling::Linear;
  m.diverging = true;
  m.centerValue = 2.0f;
  CHECK(c::normalizedPosition(m, 2.0f) == doctest::Approx(0.5));
  CHECK(c::normalizedPosition(m, 1.0f) == doctest::Approx(0.25));
  CHECK(c::normalizedPosition(m, 6.0f) == doctest::Approx(0.75));
}

TEST_CASE("nice ticks") {
  const auto t = c::niceTicks(0.0, 8.86, 5);
  REQUIRE(t.size() == 5);
  CHECK(t[0] == 0.0);
  CHECK(t[1] == doctest::Approx(2.0));
  CHECK(t[4] == doctest::Approx(8.0));
  const auto u = c::niceTicks(-1.0, 1.0, 5);
  CHECK(u.front() == doctest::Approx(-1.0));
  CHECK(u.back() == doctest::Approx(1.0));
  CHECK(c::niceTicks(3.0, 3.0).size() == 1);
}
