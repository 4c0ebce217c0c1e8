#pragma once
#include <map>
#include <string>
#include <vector>

#include "gl/program.h"
#include "gl/shader_log.h"

namespace vislab::gl {

// Polls the file times of every watched program's files on the main thread (glslViewer's way) and
// rebuilds a program when one of its files changed and its assembled text really differs. A failed
// rebuild keeps the previous program; the error goes to the log and to stderr.
class ShaderWatcher {
 public:
  explicit ShaderWatcher(double intervalSeconds = 0.1) : interval_(intervalSeconds) {}
  // Watches p (not owned; it must outlive the watcher or be removed). Builds it once now.
  void watch(Program* p, double now);
  void unwatch(Program* p);
  // Checks file times when the interval has passed; returns the number of programs rebuilt.
  int poll(double now);
  // Forces a rebuild of every program (Shader log panel's "Rebuild all").
  void rebuildAll(double now);
  const std::vector<ShaderLogEntry>& log() const { return log_; }
  // Programs whose last build failed (their previous version, if any, still runs).
  std::vector<const Program*> failing() const;
  void report(const Program& p, bool ok, double now);
  // A line for the log that is no build (an imported shader's unbound input), shown as a warning and on stderr.
  void note(const std::string& source, const std::string& message, double now);

 private:
  struct Watched {
    Program* program;
    std::map<std::string, long long> stamps;  // file -> mtime + size signature
    size_t hash;
    bool lastOk;
  };
  long long stampOf(const Program& p, const std::string& file) const;
  void restamp(Watched& w);
  double interval_;
  double last_ = -1e9;
  std::vector<Watched> watched_;
  std::vector<ShaderLogEntry> log_;
};

}  // namespace vislab::gl
