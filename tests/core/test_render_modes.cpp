// The mode table (render_modes.h): one row per mode, and what derives from it.
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "vislab/render/render_modes.h"
#include "vislab/render/settings_fields.h"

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
