#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "cli/commands.h"

namespace vislab::cli {

bool parseSize(const std::string& text, int& w, int& h, int minSide, int maxSide) {
  const auto x = text.find('x');
  if (x == std::string::npos) return false;
  try {
    size_t a = 0, b = 0;
    w = std::stoi(text.substr(0, x), &a);
    h = std::stoi(text.substr(x + 1), &b);
    if (a != x || b != text.size() - x - 1) return false;
  } catch (const std::exception&) {
    return false;
  }
  return w >= minSide && h >= minSide && w <= maxSide && h <= maxSide;
}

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
