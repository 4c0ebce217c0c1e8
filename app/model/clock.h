#pragma once
// The time source of what plans by measured time (a drag's render budget, render and derivation times): the
// steady clock in the lab, a test's own clock where "the render cannot keep up" must not depend on the machine.
#include <chrono>
#include <functional>

namespace vislab::app {

using TimePoint = std::chrono::steady_clock::time_point;
// Returns now; called from worker threads too, so it must be safe to call concurrently.
using Clock = std::function<TimePoint()>;

// The steady clock.
inline Clock steadyClock() {
  return [] { return std::chrono::steady_clock::now(); };
}

// Milliseconds from a to b.
inline float millisecondsBetween(TimePoint a, TimePoint b) {
  return std::chrono::duration<float, std::milli>(b - a).count();
}

}  // namespace vislab::app
