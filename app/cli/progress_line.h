#pragma once
// A progress line on the terminal for long command-line work: "<label>: reading 45%  3.2 s", redrawn in place.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "vislab/io/volume_io.h"

namespace vislab::cli {

// Shows `progress` (its step and fraction) on stderr from half a second on, five times a second, while it
// lives; clears the line when done. Only where stderr is a terminal, or VISLAB_PROGRESS=1 asks for it (then one
// line per update from the start, for logs and tests). A fraction below 0 shows no percentage (a step of unknown
// length).
class ProgressLine {
 public:
  ProgressLine(std::string label, io::LoadProgress& progress);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  // A new step of unknown length ("gradients", "rendering").
  void step(const char* name);

 private:
  void run();
  void draw();

  std::string label_;
  io::LoadProgress& progress_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  bool terminal_ = false, lines_ = false, drawn_ = false;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace vislab::cli
