#pragma once
// The playhead of a series (the Timeline panel's play): frames stepped by the lab's clock at the timeline's rate,
// once, looping or back and forth. A frame is shown before the next is stepped to: a series that reads slower than
// the rate plays slower, frame by frame, instead of skipping frames.
#include "settings/state.h"

namespace vislab::app {

struct Playhead {
  double owed = 0.0;  // seconds of the clock not yet turned into a step (at most one step's)
  int direction = 1;  // +1 forward, -1 backward (while bouncing back)
};

// The frame to show after dt seconds from `frame` (of `count`): one step at most, taken when a step's time
// (1 / framesPerSecond) is owed and `shown` says the current frame is on screen. Once stops playing at the last
// frame; Loop goes on at the first; Bounce turns at either end. Not playing, or fewer than two frames: `frame`.
int advancePlayhead(TimelineSettings& t, Playhead& p, int frame, int count, double dt, bool shown);

}  // namespace vislab::app
