// The lab's isoline load: 50 levels over a 256 x 256 field (extraction and stitching, what the lab does
// every simulation step), and 10 levels over 1024 x 1024 (the contourpy comparison in
// isolines_vs_contourpy.py uses the same size).
#include <benchmark/benchmark.h>

#include <cmath>

#include "vislab/isolines/marching_squares.h"
#include "vislab/isolines/polyline.h"

namespace {
vislab::field::ScalarGrid wavy(int n) {
  vislab::field::ScalarGrid g(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      g.at(i, j) = std::sin(12.0f * i / n) * std::cos(9.0f * j / n) + 0.5f * std::sin(31.0f * (i + j) / n);
  return g;
}
void run(benchmark::State& st, int n, int count, bool stitch) {
  const auto g = wavy(n);
  const auto levels = vislab::isolines::isolineLevels(count, -1.4f, 1.4f);
  vislab::isolines::Options o;
  o.periodic = true;
  for (auto _ : st)
    for (float v : levels) {
      auto segs = vislab::isolines::marchingSquares(g, v, o);
      if (stitch) benchmark::DoNotOptimize(vislab::isolines::stitch(segs).size());
      benchmark::DoNotOptimize(segs.data());
    }
}
void BM_Lab50Levels256(benchmark::State& st) {
  run(st, 256, 50, true);
}
void BM_Segments10Levels1024(benchmark::State& st) {
  run(st, 1024, 10, false);
}
}  // namespace

BENCHMARK(BM_Lab50Levels256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Segments10Levels1024)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
