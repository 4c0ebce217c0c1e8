#pragma once
// The session saved while the lab runs: a short while after it changed (atomically, through a temporary file), so a
// crash or a kill -9 loses at most the last seconds of a sitting, not all of it.
#include <functional>
#include <string>

namespace vislab::app {

class SessionAutosave {
 public:
  // path: where the session goes ("" saves nothing); period: the most seconds a change waits to be written.
  SessionAutosave(std::string path, double periodSeconds) : path_(std::move(path)), period_(periodSeconds) {}
  // Once a frame, with the time in seconds (any clock that only moves on) and the session's text: writes it where
  // `period` has passed since the last look and the text differs from what was last written. True when it wrote;
  // a failed write is reported through `error` and tried again at the next look.
  bool update(double now, const std::function<std::string()>& text, std::string& error);
  // The text last written (what a restore would read).
  const std::string& saved() const { return saved_; }

 private:
  std::string path_, saved_;
  double period_, lastLook_ = -1e300;
};

}  // namespace vislab::app
