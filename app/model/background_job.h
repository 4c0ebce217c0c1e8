#pragma once
// A result built on a thread of its own that reports to a LoadProgress and reads its cancel flag between steps (a
// volume's load, its gradients, its drag preview): started, collected once a frame (waited for where the view
// blocks, as offline frames do), cancelled.
#include <chrono>
#include <future>
#include <memory>
#include <utility>

#include "vislab/io/volume_io.h"

namespace vislab::app {

template <typename T>
class BackgroundJob {
 public:
  // Runs build(progress) -> T on a new thread with a fresh progress.
  template <typename Build>
  void start(Build&& build) {
    progress_ = std::make_shared<io::LoadProgress>();
    result_ = std::async(std::launch::async,
                         [build = std::forward<Build>(build), p = progress_]() mutable { return build(*p); });
  }
  bool running() const { return result_.valid(); }
  // A result (or the job's exception) is there to take: at once, or after waiting for it when blocking.
  bool done(bool blocking) const {
    if (!result_.valid()) return false;
    if (blocking) result_.wait();
    return result_.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  }
  // The result; the job's exception is rethrown. The job is over either way.
  T take() {
    progress_.reset();
    return result_.get();
  }
  // Asks the job to stop at its next step (take() then throws "cancelled").
  void cancel() {
    if (progress_) progress_->cancel = true;
  }
  // Cancels, waits, and forgets the job and its result.
  void drop() {
    cancel();
    if (result_.valid()) result_.wait();
    result_ = {};
    progress_.reset();
  }
  // The running job's progress, or null.
  const io::LoadProgress* progress() const { return progress_.get(); }
  io::LoadProgress* progress() { return progress_.get(); }

 private:
  std::future<T> result_;
  std::shared_ptr<io::LoadProgress> progress_;
};

}  // namespace vislab::app
