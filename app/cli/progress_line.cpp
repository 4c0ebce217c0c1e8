#include "cli/progress_line.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace vislab::cli {

ProgressLine::ProgressLine(std::string label, io::LoadProgress& progress)
    : label_(std::move(label)), progress_(progress) {
  const char* env = std::getenv("VISLAB_PROGRESS");
  lines_ = env && std::strcmp(env, "1") == 0;
  terminal_ = !lines_ && ::isatty(STDERR_FILENO);
  if (terminal_ || lines_) thread_ = std::thread([this] { run(); });
}

ProgressLine::~ProgressLine() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  thread_.join();
  if (terminal_ && drawn_) std::fprintf(stderr, "\r\033[K");  // the line goes: the command's own output follows
}

void ProgressLine::step(const char* name) {
  progress_.fraction = -1.0f;
  progress_.step = name;
}

void ProgressLine::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  // Quick work shows no line on a terminal; VISLAB_PROGRESS=1 logs from the start.
  if (wake_.wait_for(lock, std::chrono::milliseconds(lines_ ? 0 : 500), [this] { return done_; })) return;
  while (!done_) {
    draw();
    wake_.wait_for(lock, std::chrono::milliseconds(200), [this] { return done_; });
  }
}

void ProgressLine::draw() {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const float f = progress_.fraction.load();
  char pct[16] = "";
  if (f >= 0.0f) std::snprintf(pct, sizeof pct, " %3.0f%%", 100.0f * std::min(f, 1.0f));
  std::fprintf(stderr, lines_ ? "progress: %s: %s%s %.1f s\n" : "\r\033[K%s: %s%s  %.1f s", label_.c_str(),
               progress_.step.load(), pct, s);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace vislab::cli
