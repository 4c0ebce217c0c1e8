#include "model/playhead.h"

#include <algorithm>

namespace vislab::app {

int advancePlayhead(TimelineSettings& t, Playhead& p, int frame, int count, double dt, bool shown) {
  if (!t.playing || count < 2) {
    p.owed = 0.0;
    return frame;
  }
  const double period = 1.0 / std::max(0.1, static_cast<double>(t.framesPerSecond));
  p.owed += std::max(0.0, dt);
  if (!shown) {
    p.owed = std::min(p.owed, period);  // a frame still being read owes one step, not a backlog
    return frame;
  }
  if (p.owed < period) return frame;
  p.owed = std::min(p.owed - period, period);  // the remainder carries over (the rate holds on average)
  const int last = count - 1;
  int next = std::clamp(frame, 0, last) + p.direction;
  if (next > last || next < 0) {
    switch (t.mode) {
      case PlayMode::Once:
        t.playing = false;
        p.direction = 1;
        return std::clamp(next, 0, last);
      case PlayMode::Loop:
        next = p.direction > 0 ? 0 : last;
        break;
      case PlayMode::Bounce:
        p.direction = -p.direction;
        next = std::clamp(frame, 0, last) + p.direction;
        break;
    }
  }
  return next;
}

}  // namespace vislab::app
