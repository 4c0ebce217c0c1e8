#include <doctest/doctest.h>

#include <string>

#include "vislab/util/history.h"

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
