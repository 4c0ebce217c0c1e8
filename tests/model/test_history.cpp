// The lab's undo history over its sessions.
#include <doctest/doctest.h>

#include <string>

#include "settings/session.h"
#include "settings/state.h"
#include "vislab/util/history.h"

TEST_CASE("history of the lab's settings: undo returns every settings struct to its earlier value") {
  using vislab::app::AppState;
  vislab::History<std::string> h;  // the lab records sessions (JSON of every panel's settings)
  AppState s;
  h.record(vislab::app::sessionToJson(s));
  const AppState before = s;
  s.a().colormap.numColors = 9;
  s.simulation.params.viscosity = 0.05f;
  s.a().isolines.count = 12;
  s.a().heightplot.material[2] = 0.25f;
  s.a().raycaster.render.step = 0.5f;
  s.a().shadertoy.uniforms["technique"] = {2};
  h.record(vislab::app::sessionToJson(s));
  AppState restored;
  std::vector<std::string> warnings;
  vislab::app::sessionFromJson(h.undo(), "undo", restored, warnings);
  CHECK(vislab::app::sessionToJson(restored) == vislab::app::sessionToJson(before));
  CHECK(restored.a().colormap.numColors == 256);
  CHECK(restored.a().raycaster.render.step == 1.0f);
  vislab::app::sessionFromJson(h.redo(), "redo", restored, warnings);
  CHECK(restored.a().isolines.count == 12);
  CHECK(restored.a().shadertoy.uniforms["technique"][0] == 2.0f);
}
