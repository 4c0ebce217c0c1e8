#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "cli/commands.h"

namespace vislab::cli {

void timedRepeat(const char* name, int repeat, const std::function<void()>& work) {
  work();
  if (repeat <= 0) return;
  std::vector<double> ms;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  const double median = ms.size() % 2 ? ms[ms.size() / 2] : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]);
  std::printf("%s: median %.3f ms over %d runs\n", name, median, repeat);
}

}  // namespace vislab::cli
