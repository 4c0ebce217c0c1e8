#include <doctest/doctest.h>

#include <string>

#include "vislab/util/history.h"

#ifdef VISLAB_HAVE_APP_STATE
#include "state.h"
#endif

TEST_CASE("history: undo returns earlier values, redo replays, a new edit drops the redo branch") {
  vislab::History<int> h;
  h.record(1);
  h.record(1);  // unchanged: not a step
  h.record(2);
  h.record(3);
  CHECK(h.size() == 3);
  CHECK(h.undo() == 2);
  CHECK(h.undo() == 1);
  CHECK_FALSE(h.canUndo());
  CHECK(h.undo() == 1);
  CHECK(h.redo() == 2);
  h.record(7);  // branch
  CHECK_FALSE(h.canRedo());
  CHECK(h.undo() == 2);
  CHECK(h.redo() == 7);
}

#ifdef VISLAB_HAVE_APP_STATE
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
#endif
