// One simulation step at 512 x 512 against the four FFTs the step needs (same plans, same run).
// Report: time(step) / time(FFTs). step() runs the u and v transforms side by side, so both references are
// measured: the four FFTs one after the other, and in concurrent pairs as the step runs them.
#include <benchmark/benchmark.h>

#include "vislab/smoke/solver.h"

namespace {
vislab::smoke::SmokeSolver& stirred(int n) {
  static vislab::smoke::SmokeParams p;
  p.dim = n;
  static vislab::smoke::SmokeSolver s(p);
  if (s.steps() == 0)
    for (long i = 0; i < 50; ++i) {
      vislab::smoke::scriptedStir(s, i);
      s.step();
    }
  return s;
}
void BM_SmokeStep512(benchmark::State& st) {
  auto& s = stirred(512);
  for (auto _ : st) s.step();
}
void BM_SmokeFftsOnly512(benchmark::State& st) {
  auto& s = stirred(512);
  for (auto _ : st) s.benchmarkFftsOnly();
}

void BM_SmokeFftsConcurrentPairs512(benchmark::State& st) {
  auto& s = stirred(512);
  for (auto _ : st) s.benchmarkFftsOnly(true);
}
void BM_SmokeStep64(benchmark::State& st) {
  static vislab::smoke::SmokeSolver s;  // the lab's default grid
  for (auto _ : st) {
    vislab::smoke::scriptedStir(s, s.steps());
    s.step();
  }
}
}  // namespace

BENCHMARK(BM_SmokeStep512)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmokeFftsOnly512)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmokeFftsConcurrentPairs512)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmokeStep64)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
