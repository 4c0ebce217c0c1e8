#pragma once
// Helpers to run the built vislab binary from tests.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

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

// The peak resident set (KiB) of `vislab ARGS` (its output discarded), from the kernel's account of the child; -1 when
// it could not run.
inline long peakResidentKib(const std::string& args) {
  const std::string cmd = "exec " + std::string(VISLAB_BINARY) + " " + args + " > /dev/null 2>&1";
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return -1;
  return usage.ru_maxrss;
}

inline std::string tmp(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "vislab_bin_tests";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace vislab::test
