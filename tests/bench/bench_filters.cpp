// Gaussian 3x3 and Sobel magnitude on a 1024 x 1024 float grid, against a plain copy of the grid (the
// memory bound) in the same run. Report: time(filter) / time(copy).
#include <benchmark/benchmark.h>

#include <cstring>
#include <random>

#include "vislab/filters/gaussian.h"
#include "vislab/filters/quantize.h"
#include "vislab/filters/sobel.h"

namespace {
vislab::field::ScalarGrid randomGrid(int n) {
  vislab::field::ScalarGrid g(n, n);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (float& v : g.data) v = u(rng);
  return g;
}

void BM_Copy(benchmark::State& st) {
  const auto g = randomGrid(1024);
  for (auto _ : st) {
    vislab::field::ScalarGrid out(g.width, g.height);  // same allocation as the filters make
    std::memcpy(out.data.data(), g.data.data(), g.size() * sizeof(float));
    benchmark::DoNotOptimize(out.data.data());
  }
}
void BM_Gaussian(benchmark::State& st) {
  const auto g = randomGrid(1024);
  for (auto _ : st) benchmark::DoNotOptimize(vislab::filters::gaussianBlur3x3(g).data.data());
}
void BM_SobelMagnitude(benchmark::State& st) {
  const auto g = randomGrid(1024);
  for (auto _ : st)
    benchmark::DoNotOptimize(vislab::filters::sobelPart(g, vislab::filters::GradientPart::Magnitude).data.data());
}
void BM_Quantize4(benchmark::State& st) {
  const auto g = randomGrid(1024);
  for (auto _ : st) benchmark::DoNotOptimize(vislab::filters::quantize(g, 4).data.data());
}
}  // namespace

BENCHMARK(BM_Copy)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Gaussian)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SobelMagnitude)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Quantize4)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
