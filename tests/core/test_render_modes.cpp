// The mode table (render_modes.h): one row per mode, and what derives from it; the pixel hash the modes jitter by.
#include <doctest/doctest.h>

#include <algorithm>
#include <set>
#include <string>

#include "vislab/render/render_modes.h"
#include "vislab/render/settings_fields.h"
#include "vislab/util/pixel_hash.h"

namespace r = vislab::render;

TEST_CASE("the mode table: a row per mode in its order, names both ways, settings that are rows") {
  const auto table = r::modeTable();
  REQUIRE(table.size() == static_cast<size_t>(r::modeNames().count()));
  std::set<std::string> names;
  for (size_t i = 0; i < table.size(); ++i) {
    const r::ModeRow& m = table[i];
    CAPTURE(std::string(m.name));
    CHECK(static_cast<size_t>(m.mode) == i);
    CHECK(names.insert(m.name).second);
    CHECK(r::modeFromName(m.name) == m.mode);
    CHECK(std::string(r::modeNames().labels[i]) == m.label);
    CHECK(&r::modeRow(m.mode) == &m);
    for (const char* s : m.settings) CHECK(r::renderField(s).name == std::string(s));  // throws for no such row
  }
  // The names sessions and --mode have always taken, and by hand what ParaView draws of each.
  CHECK(names == std::set<std::string>{"slicer", "mip", "average", "iso", "composite", "tf2d", "mida"});
  CHECK(r::modeRow(r::Mode::Iso).paraview == r::ParaViewMode::Contour);
  CHECK(r::modeRow(r::Mode::Slicer).paraview == r::ParaViewMode::Slice);
  CHECK(r::modeRow(r::Mode::Mida).paraview == r::ParaViewMode::Composite);
  CHECK(std::string(r::modeRow(r::Mode::Mida).paraviewLacks).find("MIDA") != std::string::npos);
  CHECK(*r::modeRow(r::Mode::Composite).paraviewLacks == '\0');
  CHECK(r::modeRow(r::Mode::Tf2d).illustrated);
  CHECK_FALSE(r::modeRow(r::Mode::Mip).illustrated);
}

TEST_CASE("pixel hash: the jitter and LIC noise, as an independent reimplementation (Python) computes it") {
  // Python: h = (x * 73856093) ^ (y * 19349663) ^ (s * 83492791) mod 2^32, then the Wang-style mixing; (h >> 8) / 2^24.
  CHECK(vislab::util::pixelHash(0, 0, 0) == 0.0f);
  CHECK(vislab::util::pixelHash(1, 0, 0) == 10312314.0f / 16777216.0f);
  CHECK(vislab::util::pixelHash(3, 7, 11) == 12606015.0f / 16777216.0f);
  float lo = 1.0f, hi = 0.0f;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const float v = vislab::util::pixelHash(x, y, 5);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  CHECK(lo >= 0.0f);
  CHECK(hi < 1.0f);
  CHECK(hi - lo > 0.99f);  // spread over the interval
}
