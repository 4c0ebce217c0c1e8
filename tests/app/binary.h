#pragma once
// Helpers to run the built vislab binary from tests.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace vislab::test {

struct RunResult {
  int code = -1;       // exit status; -1 when the process died of a signal
  std::string output;  // stdout and stderr together
};

// Runs `vislab ARGS` through the shell with a 120 s time limit.
inline RunResult runVislab(const std::string& args) {
  // GUI runs (--frames), the GPU back end and shadertoy-check (a hidden GL context) load Mesa and X libraries whose few
  // bytes left at exit LeakSanitizer reports from frames it cannot name; leak checking stays on for the other
  // subcommands.
  const bool gui = args.find("--frames") != std::string::npos || args.find("--backend gpu") != std::string::npos ||
                   args.find("shadertoy-check") != std::string::npos;
  const std::string env = gui ? "env ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 " : "";
  const std::string cmd = env + "timeout 120 " + std::string(VISLAB_BINARY) + " " + args + " 2>&1";
  RunResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string tmp(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "vislab_bin_tests";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace vislab::test
