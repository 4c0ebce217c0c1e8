// ParaView presets: parsing and the colour-space lookup against hand-worked values (Moreland 2009 for the
// diverging space; CIELAB's published values for the Lab conversion). The comparison with ParaView's own lookup
// of every preset it ships is tests/paraview/presets_vs_paraview.py (make test-paraview).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "vislab/color/paraview_preset.h"
#include "vislab/tf/preset_tf.h"
#include "vislab/util/error.h"

namespace c = vislab::color;

namespace {
c::Preset onePreset(const std::string& json) {
  const auto all = c::parsePresets(json, "test.json");
  REQUIRE(all.size() == 1);
  return all[0];
}
void checkRgb(c::Rgb got, double r, double g, double b, double tol = 1e-4) {
  CHECK(std::fabs(got.r - r) <= tol);
  CHECK(std::fabs(got.g - g) <= tol);
  CHECK(std::fabs(got.b - b) <= tol);
}
}  // namespace

TEST_CASE("presets: Moreland's cool-to-warm map has the grey 221 of his table in the middle") {
  // Moreland (2009), table of the cool-to-warm map: (59, 76, 192) at 0, (221, 221, 221) at 0.5, (180, 4, 38) at 1.
  // The ends are distinct saturated colours, so the middle is a white of M = max(M1, M2, 88) = 88: L* = 88, whose
  // sRGB is 1.055 ((104 / 116)^3)^(1 / 2.4) - 0.055 = 0.8654 = 220.7 / 255.
  const auto p = onePreset(R"({"Name": "cw", "ColorSpace": "Diverging",
      "RGBPoints": [0, 0.231372549, 0.298039216, 0.752941176, 1, 0.705882353, 0.015686275, 0.149019608]})");
  const c::Rgb mid = c::presetColorAt(p, 0.5);
  checkRgb(mid, 0.86539, 0.86539, 0.86539, 2e-4);
  CHECK(std::lround(mid.r * 255) == 221);
  checkRgb(c::presetColorAt(p, 0.0), 59 / 255.0, 76 / 255.0, 192 / 255.0, 1e-6);  // the first node as it is
  checkRgb(c::presetColorAt(p, 1.0), 180 / 255.0, 4 / 255.0, 38 / 255.0, 5e-4);   // through Msh and back
  // Halfway between the cool end and the white, the lightness is halfway in M: L* lies between the two.
  double lab[3];
  const c::Rgb q = c::presetColorAt(p, 0.25);
  const double rgb[3] = {q.r, q.g, q.b};
  c::rgbToLab(rgb, lab);
  CHECK(lab[0] > 55.0);
  CHECK(lab[0] < 88.0);
}

TEST_CASE("presets: the Lab conversion gives CIELAB's published values for white and sRGB red (D65)") {
  double lab[3], back[3];
  const double white[3] = {1, 1, 1}, red[3] = {1, 0, 0};
  c::rgbToLab(white, lab);
  CHECK(lab[0] == doctest::Approx(100.0).epsilon(1e-3));
  CHECK(std::fabs(lab[1]) < 0.1);
  CHECK(std::fabs(lab[2]) < 0.1);
  c::rgbToLab(red, lab);  // (53.24, 80.09, 67.20)
  CHECK(lab[0] == doctest::Approx(53.24).epsilon(2e-3));
  CHECK(lab[1] == doctest::Approx(80.09).epsilon(2e-3));
  CHECK(lab[2] == doctest::Approx(67.20).epsilon(2e-3));
  c::labToRgb(lab, back);
  CHECK(back[0] == doctest::Approx(1.0).epsilon(1e-3));
  CHECK(std::fabs(back[1]) < 2e-3);
  CHECK(std::fabs(back[2]) < 2e-3);
}

TEST_CASE("presets: HSV interpolates hue without wrapping, as ParaView's lookup tables do") {
  // Red (h = 0) to magenta (h = 5/6): unwrapped, the hue at the middle is 5/12 (between green and cyan):
  // (0, 1, 0.5). Wrapped (the short way) it would be (1, 0, 0.5).
  const auto p = onePreset(R"({"Name": "h", "ColorSpace": "HSV", "RGBPoints": [0, 1, 0, 0, 1, 1, 0, 1]})");
  checkRgb(c::presetColorAt(p, 0.5), 0.0, 1.0, 0.5);
  checkRgb(c::presetColorAt(p, 0.25), 0.75, 1.0, 0.0);  // h = 5/24: 1.25 sextants, r = 2 - 1.25
  double hsv[3];
  const double cyan[3] = {0, 1, 1};
  c::rgbToHsv(cyan, hsv);
  CHECK(hsv[0] == doctest::Approx(0.5));
  CHECK(hsv[1] == doctest::Approx(1.0));
}

TEST_CASE("presets: Step takes the colour of the node at or after the value; RGB is linear; values clamp") {
  const auto s =
      onePreset(R"([{"Name": "s", "ColorSpace": "Step", "RGBPoints": [0, 1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1]}])");
  checkRgb(c::presetColorAt(s, 0.0), 1, 0, 0);
  checkRgb(c::presetColorAt(s, 0.5), 0, 1, 0);
  checkRgb(c::presetColorAt(s, 1.0), 0, 1, 0);
  checkRgb(c::presetColorAt(s, 1.01), 0, 0, 1);
  const auto r = onePreset(R"({"Name": "r", "RGBPoints": [2, 0, 0, 0, 0, 1, 1, 1]})");  // unsorted: sorted by x
  checkRgb(c::presetColorAt(r, 1.0), 0.5, 0.5, 0.5);
  checkRgb(c::presetColorAt(r, -5.0), 1, 1, 1);
  checkRgb(c::presetColorAt(r, 9.0), 0, 0, 0);
  const auto t = c::presetTable(r, 5);
  REQUIRE(t.size() == 5);
  checkRgb(t[1], 0.75, 0.75, 0.75);  // evenly spaced from the first RGBPoint (0) to the last (2)
}

TEST_CASE("presets: opacity points with midpoint and sharpness, as vtkPiecewiseFunction") {
  const auto p = onePreset(R"({"Name": "o", "RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1],
      "Points": [0, 0, 0.25, 0, 1, 1, 0.5, 1, 2, 0, 0.5, 0]})");
  CHECK(c::presetOpacityAt(p, 0.25) == doctest::Approx(0.5));    // the midpoint 0.25 takes half the rise
  CHECK(c::presetOpacityAt(p, 0.625) == doctest::Approx(0.75));  // 0.5 + 0.5 (0.625 - 0.25) / 0.75
  CHECK(c::presetOpacityAt(p, 1.4) == doctest::Approx(1.0));     // sharpness 1: constant below the midpoint
  CHECK(c::presetOpacityAt(p, 1.6) == doctest::Approx(0.0));     // ... and the next value after it
  CHECK(c::presetOpacityAt(p, -1.0) == doctest::Approx(0.0));
  const auto none = onePreset(R"({"Name": "n", "RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1]})");
  CHECK(c::presetOpacityAt(none, 0.3) == 1.0);
}

TEST_CASE("presets: categorical maps give each annotated value its colour, the NaN colour otherwise") {
  const auto p = onePreset(R"({"Name": "cat", "Annotations": ["3", "bone", "7", "air"],
      "IndexedColors": [1, 1, 1, 0, 0, 1], "NanColor": [0.5, 0, 0]})");
  CHECK(p.categorical());
  checkRgb(c::presetColorAt(p, 3.0), 1, 1, 1);
  checkRgb(c::presetColorAt(p, 7.0), 0, 0, 1);
  checkRgb(c::presetColorAt(p, 5.0), 0.5, 0, 0);
  CHECK(c::presetTable(p, 64).size() == 2);
  const auto q = onePreset(R"({"Name": "q", "IndexedColors": [1, 0, 0, 0, 1, 0]})");
  checkRgb(c::presetColorAt(q, 1.0), 0, 1, 0);  // no annotations: value k takes colour k
}

TEST_CASE("presets: export and import give the same preset; bad files name the preset and the problem") {
  const auto p = onePreset(R"({"Name": "x", "ColorSpace": "Lab", "RGBPoints": [0, 0, 0, 1, 1, 1, 0, 0],
      "Points": [0, 0, 0.5, 0, 1, 1, 0.5, 0], "NanColor": [0, 1, 0]})");
  const auto back = c::parsePresets(c::presetsToJson({p}), "back");
  REQUIRE(back.size() == 1);
  CHECK(back[0].name == "x");
  CHECK(back[0].space == c::PresetSpace::Lab);
  CHECK(back[0].rgbPoints == p.rgbPoints);
  CHECK(back[0].points == p.points);
  checkRgb(back[0].nanColor, 0, 1, 0);
  auto why = [](const std::string& text) {
    try {
      c::parsePresets(text, "bad.json");
    } catch (const vislab::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(why("{").find("bad.json: not JSON") == 0);
  CHECK(why(R"({"Name": "a"})").find("'a'") != std::string::npos);
  CHECK(why(R"({"Name": "b", "RGBPoints": [0, 1, 1]})").find("quadruples") != std::string::npos);
  CHECK(why(R"({"Name": "c", "ColorSpace": "XYZ", "RGBPoints": [0, 1, 1, 1]})").find("ColorSpace 'XYZ'") !=
        std::string::npos);
  CHECK(why("[]").find("expected a list of presets") != std::string::npos);
  const auto all = c::parsePresets(c::presetsToJson({p, p}), "two");
  CHECK_THROWS_WITH_AS(c::findPreset(all, "nope", "two"), doctest::Contains("has x, x"), vislab::Error);
}

TEST_CASE("presets as 1D TFs: rescaled to the data range, within 1/255 of the preset's own lookup") {
  const auto cw = onePreset(R"({"Name": "Cool to Warm", "ColorSpace": "Diverging", "RGBPoints": [0, 0.231372549,
      0.298039216, 0.752941176, 0.5, 0.865, 0.865, 0.865, 1, 0.705882353, 0.015686275, 0.149019608]})");
  const vislab::tf::TransferFunction1D ramp({{100.0f, {0, 0, 0, 0.0f}}, {300.0f, {0, 0, 0, 0.5f}}});
  const auto tf = vislab::tf::tfFromPreset(cw, 100.0f, 300.0f, &ramp);
  double worst = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const float value = 100.0f + static_cast<float>(k);
    const glm::vec4 got = tf.evaluate(value);
    const c::Rgb want = c::presetColorAt(cw, (value - 100.0) / 200.0);
    worst = std::max({worst, double(std::fabs(got.x - want.r)), double(std::fabs(got.y - want.g)),
                      double(std::fabs(got.z - want.b))});
    CHECK(got.w == doctest::Approx((value - 100.0f) / 400.0f).epsilon(1e-4));  // the opacity kept from `ramp`
  }
  CHECK(worst * 255.0 < 1.0);
  // Step presets stay steps; their Points give the opacity, rescaled from their own range.
  const auto st = onePreset(R"({"Name": "s", "ColorSpace": "Step", "RGBPoints": [0, 1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1],
      "Points": [-1, 0, 0.5, 0, 1, 1, 0.5, 0]})");
  const auto ts = vislab::tf::tfFromPreset(st, 0.0f, 20.0f);
  CHECK(ts.evaluate(5.0f) == glm::vec4(0, 1, 0, 0.25f));  // value 5: preset x 0.5 -> green; opacity x -0.5 -> 0.25
  CHECK(ts.evaluate(15.0f).z == doctest::Approx(1.0f));
  CHECK(ts.evaluate(15.0f).w == doctest::Approx(0.75f));
  const auto cat = onePreset(R"({"Name": "cat", "IndexedColors": [1, 0, 0]})");
  CHECK_THROWS_AS(vislab::tf::tfFromPreset(cat, 0, 1), vislab::Error);
  // A TF as a preset and back: the same colours and opacities (both interpolate linearly in RGB).
  const vislab::tf::TransferFunction1D mine(
      {{0.0f, {0, 0, 1, 0}}, {40.0f, {1, 0.5f, 0, 0.2f}}, {100.0f, {1, 1, 1, 1}}});
  const auto p = vislab::tf::presetFromTf(mine, "mine");
  for (float value : {0.0f, 13.0f, 40.0f, 77.0f, 100.0f}) {
    const c::Rgb col = c::presetColorAt(p, value);
    CHECK(col.g == doctest::Approx(mine.evaluate(value).y));
    CHECK(c::presetOpacityAt(p, value) == doctest::Approx(mine.evaluate(value).w));
  }
}
