// Frame and simulation rates for the Simulation panel, and VISLAB_FRAME_STATS's medians.
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "shell/lab_shell.h"

namespace vislab::app {

namespace {
// The median of v (0 when empty).
template <typename T>
T medianOf(std::vector<T> v) {
  if (v.empty()) return T(0);
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The volume renders made while dragging, as medians (render time, time between new images).
void printDragStats(const std::vector<DragRender>& d) {
  if (d.empty()) return;
  std::vector<float> ms, interval, pixels;
  for (const auto& r : d) {
    ms.push_back(r.ms);
    pixels.push_back(static_cast<float>(r.size.x * r.size.y));
    if (r.intervalMs > 0.0f) interval.push_back(r.intervalMs);
  }
  const float gap = medianOf(interval);
  const auto preview = std::count_if(d.begin(), d.end(), [](const auto& r) { return r.preview; });
  std::printf(
      "volume while dragging: %zu renders (%td of the half-resolution preview), median %.2f ms at %.0f pixels; "
      "median %.2f ms between images (%.1f fps)\n",
      d.size(), preview, medianOf(ms), medianOf(pixels), gap, gap > 0.0f ? 1000.0f / gap : 0.0f);
}

// A series played: the new frames' images as medians of the time between them, the steps that were not to the
// next frame (skipped, or shown again), and the cache's peak against its room.
void printSeriesStats(const VolumePipeline& p) {
  const auto& f = p.frameImages();
  const SeriesStatus st = p.seriesStatus();
  if (f.size() < 2 || !st.series) return;
  const int last = static_cast<int>(st.series->size()) - 1;
  std::vector<float> interval;
  size_t outOfStep = 0;
  for (size_t i = 1; i < f.size(); ++i) {
    const int a = f[i - 1].frame, b = f[i].frame;
    if (std::abs(b - a) == 1 || (a == last && b == 0)) {
      interval.push_back(millisecondsBetween(f[i - 1].at, f[i].at));
    } else {
      ++outOfStep;
    }
  }
  const float gap = medianOf(interval);
  const auto [peak, room] = p.cachePeak();
  std::printf(
      "series playback: %zu frames shown, median %.2f ms between them (%.1f fps), %zu steps not to the next frame; "
      "cache peak %.1f MiB (room %.1f MiB)\n",
      f.size(), gap, gap > 0.0f ? 1000.0f / gap : 0.0f, outOfStep, peak / 1048576.0, room / 1048576.0);
}
}  // namespace

void updateFrameRates(Lab& lab, double now) {
  FrameRates& r = lab.rates;
  ++r.frames;
  if (now - r.windowStart < 0.5) return;
  const double span = now - r.windowStart;
  r.fps = static_cast<float>(r.frames / span);
  r.sps = static_cast<float>(lab.model.stepsTaken / span);
  r.frames = 0;
  lab.model.stepsTaken = 0;
  r.windowStart = now;
}

void printFrameStats(const Lab& lab, const std::vector<double>& frameTimes) {
  if (!frameTimes.empty()) {
    const double median = medianOf(frameTimes);
    std::printf("frames: %zu timed, median %.2f ms (%.1f fps)\n", frameTimes.size(), 1000.0 * median, 1.0 / median);
  }
  printDragStats(lab.sides[0].volume().pipeline().dragRenders());
  printSeriesStats(lab.sides[0].volume().pipeline());
}

}  // namespace vislab::app
