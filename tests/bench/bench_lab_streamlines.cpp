// The 2D view's streamline load each frame with 1000 streamlines on (32 x 32 grid seeds, 100 RK4 steps of half a
// cell each way, float lanes, on a stirred 64 x 64 smoke): tracing, cutting at the periodic border, and counting
// the one-pixel lines at a 700 x 700 view. The lab's frame spends these on top of its base frame.
#include <benchmark/benchmark.h>

#include "vislab/smoke/solver.h"
#include "vislab/util/line_raster.h"
#include "vislab/vector/streamlines.h"

namespace {
namespace vv = vislab::vector;

const vv::VectorGrid& velocity() {
  static const vv::VectorGrid v = [] {
    vislab::smoke::SmokeParams p;
    p.dim = 64;
    vislab::smoke::SmokeSolver s(p);
    for (long i = 0; i < 200; ++i) {
      vislab::smoke::scriptedStir(s, i);
      s.step();
    }
    vv::VectorGrid g(64, 64);
    for (size_t i = 0; i < g.data.size(); ++i) g.data[i] = {s.velocityX().data[i], s.velocityY().data[i]};
    return g;
  }();
  return v;
}

vv::StreamlineOptions labOptions() {
  vv::StreamlineOptions o;
  o.integrator = vv::Integrator::RK4;
  o.step = 0.5f;
  o.maxSteps = 100;
  o.periodic = true;
  o.direction = vv::Direction::Both;
  o.singlePrecision = true;
  return o;
}

const std::vector<vv::Streamline>& lines() {
  static const auto l = vv::traceStreamlines(velocity(), vv::gridSeeds(32, 32, 64, 64), labOptions());
  return l;
}

std::vector<glm::vec2> pixels() {
  std::vector<glm::vec2> p = vv::wrappedSegments(lines(), 64, 64);
  for (auto& q : p) q = (q + 0.5f) * (700.0f / 64.0f);
  return p;
}

// Fresh lines every call against the lab's lines kept between frames (their point buffers allocated once).
void BM_Trace(benchmark::State& st) {
  const auto seeds = vv::gridSeeds(32, 32, 64, 64);
  for (auto _ : st) benchmark::DoNotOptimize(vv::traceStreamlines(velocity(), seeds, labOptions()).data());
}
void BM_TraceKept(benchmark::State& st) {
  const auto seeds = vv::gridSeeds(32, 32, 64, 64);
  std::vector<vv::Streamline> out;
  for (auto _ : st) {
    vv::traceStreamlines(velocity(), seeds, labOptions(), out);
    benchmark::DoNotOptimize(out.data());
  }
}
// A fresh buffer every call (pages the kernel must fault in) against the lab's buffer kept between frames.
void BM_Wrap(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(vv::wrappedSegments(lines(), 64, 64).data());
}
void BM_WrapKept(benchmark::State& st) {
  std::vector<glm::vec2> out;
  for (auto _ : st) {
    vv::wrappedSegments(lines(), 64, 64, 0.0f, out);
    benchmark::DoNotOptimize(out.data());
  }
}
void BM_Count(benchmark::State& st) {
  const auto p = pixels();
  vislab::util::LineCounts c;
  for (auto _ : st) {
    vislab::util::countLines(p, 700, 700, c);
    benchmark::DoNotOptimize(c.counts.data());
  }
  st.counters["segments"] = static_cast<double>(p.size() / 2);
}
}  // namespace

BENCHMARK(BM_Trace)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TraceKept)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Wrap)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WrapKept)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Count)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
