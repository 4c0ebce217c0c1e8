// Long work off the GIL (common.h).
#include "common.h"

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

namespace vislab::python {

namespace {
// A Python thread's own worker, kept from call to call: a new thread for every call (and TBB's per-thread set-up for
// it) cost about 1 ms a render. One job at a time; the caller waits for its end before it returns.
class Worker {
 public:
  Worker() : thread_([this] { loop(); }) {}
  ~Worker() {
    {
      std::lock_guard lock(m_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  void start(std::function<void()> job) {
    std::lock_guard lock(m_);
    job_ = std::move(job);
    done_ = false;
    wake_.notify_all();
  }
  // True once the job has returned, waiting at most `most`.
  bool wait(std::chrono::milliseconds most) {
    std::unique_lock lock(m_);
    return ended_.wait_for(lock, most, [&] { return done_; });
  }

 private:
  void loop() {
    for (;;) {
      std::function<void()> job;
      {
        std::unique_lock lock(m_);
        wake_.wait(lock, [&] { return stop_ || job_; });
        if (!job_) return;
        job = std::move(job_);
        job_ = nullptr;
      }
      job();
      std::lock_guard lock(m_);
      done_ = true;
      ended_.notify_all();
    }
  }

  std::mutex m_;
  std::condition_variable wake_, ended_;
  std::function<void()> job_;
  bool done_ = true, stop_ = false;
  std::thread thread_;  // last: it starts once the members above exist
};

// The calling thread's worker. In a process forked from one that had it (multiprocessing's default) its thread is not
// there: that object is left alone (its destructor would join a thread this process does not have) and a new one made.
Worker& workerOfThisThread() {
  thread_local std::unique_ptr<Worker> worker;
  thread_local pid_t owner = 0;
  if (!worker || owner != ::getpid()) {
    (void)worker.release();
    worker = std::make_unique<Worker>();
    owner = ::getpid();
  }
  return *worker;
}
}  // namespace

void runInterruptible(const std::function<void()>& work, std::atomic<bool>& cancel) {
  Worker& worker = workerOfThisThread();
  std::exception_ptr failure;
  worker.start([&] {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
  });
  bool interrupted = false;
  for (;;) {
    bool done = false;
    {
      py::gil_scoped_release release;
      done = worker.wait(std::chrono::milliseconds(50));
    }
    if (done) break;
    if (!interrupted && PyErr_CheckSignals() != 0) {  // Ctrl+C: stop the work, then raise
      interrupted = true;
      cancel = true;
    }
  }
  if (interrupted) throw py::error_already_set();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace vislab::python
