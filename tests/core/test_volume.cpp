#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "vislab/util/error.h"
#include "vislab/volume/bound_grid.h"
#include "vislab/volume/builtin.h"
#include "vislab/volume/dilated_max.h"
#include "vislab/volume/gradient.h"
#include "vislab/volume/half_resolution.h"
#include "vislab/volume/histogram.h"
#include "vislab/volume/sampling.h"

namespace vol = vislab::volume;

namespace {
vol::Volume linear(glm::ivec3 d) {
  return vol::makeVolume(d, [](int x, int y, int z) { return 2.0f * x - 3.0f * y + 0.5f * z + 7.0f; });
}
}  // namespace

TEST_CASE("trilinear reproduces any linear function exactly and voxel values at integer points") {
  const auto v = linear({5, 6, 7});
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> ux(0, 4), uy(0, 5), uz(0, 6);
  for (int i = 0; i < 200; ++i) {
    const glm::vec3 p(ux(rng), uy(rng), uz(rng));
    CHECK(vol::sampleTrilinear(v, p) == doctest::Approx(2 * p.x - 3 * p.y + 0.5 * p.z + 7).epsilon(1e-5));
  }
  CHECK(vol::sampleTrilinear(v, {4, 5, 6}) == doctest::Approx(v.at(4, 5, 6)));  // the far corner
  CHECK(vol::sampleNearest(v, {1.4f, 2.6f, 3.5f}) == v.at(1, 3, 4));
  // Outside the box [0, dims - 1] a sample is 0.
  CHECK(vol::sampleTrilinear(v, {-0.01f, 1, 1}) == 0.0f);
  CHECK(vol::sampleTrilinear(v, {4.01f, 1, 1}) == 0.0f);
  CHECK(vol::sampleTricubic(v, {1, 1, 7}) == 0.0f);
}

TEST_CASE("tricubic Catmull-Rom interpolates voxel values, reproduces linear functions inside, is smooth") {
  vol::Volume v = vol::makeVolume({6, 6, 6}, [](int x, int y, int z) { return std::sin(1.0f * x) + y * z; });
  for (int z = 0; z < 6; ++z)
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 6; ++x) CHECK(vol::sampleTricubic(v, glm::vec3(x, y, z)) == doctest::Approx(v.at(x, y, z)));
  const auto l = linear({8, 8, 8});
  CHECK(vol::sampleTricubic(l, {3.3f, 2.7f, 4.1f}) == doctest::Approx(2 * 3.3 - 3 * 2.7 + 0.5 * 4.1 + 7).epsilon(1e-5));
  // C1: the finite-difference slope just left and right of a voxel agree.
  const float e = 1e-3f, at = 3.0f;
  const float left = (vol::sampleTricubic(v, {at, 2, 2}) - vol::sampleTricubic(v, {at - e, 2, 2})) / e;
  const float right = (vol::sampleTricubic(v, {at + e, 2, 2}) - vol::sampleTricubic(v, {at, 2, 2})) / e;
  CHECK(left == doctest::Approx(right).epsilon(0.01));
}

TEST_CASE("gradients of linear and quadratic fields") {
  const auto v = linear({6, 6, 6});
  for (auto scheme : {vol::GradientScheme::Central, vol::GradientScheme::Intermediate}) {
    const auto g = vol::computeGradients(v, scheme);
    const glm::vec3 c = g.at(2, 3, 2);
    CHECK(c.x == doctest::Approx(2.0));
    CHECK(c.y == doctest::Approx(-3.0));
    CHECK(c.z == doctest::Approx(0.5));
    CHECK(g.maxMagnitude == doctest::Approx(std::sqrt(4 + 9 + 0.25)));
    const glm::vec3 s = vol::sampleGradient(g, {2.5f, 3.25f, 1.75f});
    CHECK(s.x == doctest::Approx(2.0));
  }
  // f = x^2: central difference (f(x+1) - f(x-1)) / 2 = 2x exactly; intermediate f(x+1) - f(x) = 2x + 1.
  const auto q = vol::makeVolume({8, 3, 3}, [](int x, int, int) { return static_cast<float>(x * x); });
  CHECK(vol::computeGradients(q, vol::GradientScheme::Central).at(3, 1, 1).x == doctest::Approx(6.0));
  CHECK(vol::computeGradients(q, vol::GradientScheme::Intermediate).at(3, 1, 1).x == doctest::Approx(7.0));
}

TEST_CASE("gradients differentiated where sampled: world gradients by hand, and the stored ones' floats") {
  // f = 2i + 3j - k in index units, voxels of 0.5 x 1 x 2, the index axes turned 90 degrees about z (i along world
  // +y, j along world -x). The world position is W = (-j, 0.5 i, 2 k), so f = 4 W.y - 3 W.x - W.z / 2.
  auto v = vol::makeVolume({6, 5, 4}, [](int x, int y, int z) { return 2.0f * x + 3.0f * y - 1.0f * z; });
  const glm::dmat3 turn(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
  v.geometry = vol::geometryFrom({0.5, 1.0, 2.0}, turn, {0, 0, 0}, false, "test");
  const vol::VoxelGradients g(v, vol::GradientScheme::Central);
  const auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 1e-5f; };
  CHECK(near(g.sample({2.3f, 1.6f, 1.5f}), {-3.0f, 4.0f, -0.5f}));
  // At the border the missing neighbour is the edge voxel: 0.5 (f(1) - f(0)) along i, half the slope.
  CHECK(near(g.at(0, 2, 2), {-3.0f, 2.0f, -0.5f}));
  CHECK(near(g.sample({-0.01f, 2.0f, 2.0f}), glm::vec3(0.0f)));  // outside the box
  // Intermediate differences: f(x + 1) - f(x), the full slope inside, 0 at the far border.
  const vol::VoxelGradients forward(v, vol::GradientScheme::Intermediate);
  CHECK(near(forward.at(2, 2, 1), {-3.0f, 4.0f, -0.5f}));
  CHECK(near(forward.at(5, 2, 1), {-3.0f, 0.0f, -0.5f}));
  // Noise: the same floats as the stored gradients sampled, at random points and on the box's faces.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0, 1);
  auto noise = vol::makeVolume({9, 7, 5}, [&](int, int, int) { return u(rng); });
  noise.geometry = v.geometry;
  for (auto scheme : {vol::GradientScheme::Central, vol::GradientScheme::Intermediate}) {
    const auto stored = vol::computeGradients(noise, scheme);
    const vol::VoxelGradients voxels(noise, scheme);
    int differ = 0;
    for (int i = 0; i < 500; ++i) {
      glm::vec3 p(8 * u(rng), 6 * u(rng), 4 * u(rng));
      if (i % 5 == 0) p[i % 3] = i % 2 ? 0.0f : glm::vec3(8, 6, 4)[i % 3];
      differ += vol::sampleGradient(stored, p) != voxels.sample(p);
    }
    CHECK(differ == 0);
  }
}

TEST_CASE("histograms: counts, 2D by gradient magnitude, log normalisation") {
  vol::Volume v = vol::makeVolume({4, 1, 1}, [](int x, int, int) { return x < 3 ? 0.0f : 1.0f; });
  const auto h = vol::histogram1D(v, 2);
  CHECK(h.counts[0] == 3);
  CHECK(h.counts[1] == 1);
  const auto g = vol::computeGradients(v);
  const auto h2 = vol::histogram2D(v, g, 2, 2);
  double total = 0;
  for (double c : h2.counts) total += c;
  CHECK(total == 4);
  // Central differences with the edge repeated: gradients 0, 0, 0.5, 0.5 (max 0.5). Bins (value, gradient):
  // (0, 0) holds x = 0, 1; (0, 1) holds x = 2; (1, 1) holds x = 3.
  CHECK(h2.counts[0] == 2);
  CHECK(h2.counts[2] == 1);
  CHECK(h2.counts[3] == 1);
  const auto ln = vol::logNormalized({0, 1, 3});
  CHECK(ln[2] == doctest::Approx(1.0));
  CHECK(ln[1] == doctest::Approx(std::log(2.0) / std::log(4.0)));
}

TEST_CASE("range and histogram of native voxels: int16, uint8 and float32 against a plain count") {
  // 300 000 voxels (several parallel chunks): int16 from -1000 to 2999 in a shuffled order, one voxel at each end.
  const glm::ivec3 dims{100, 60, 50};
  const size_t n = size_t(dims.x) * dims.y * dims.z;
  std::vector<int16_t> values(n);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(-999, 2998);
  for (auto& x : values) x = static_cast<int16_t>(pick(rng));
  values[12345] = -1000, values[n - 1] = 2999;
  vol::Volume v;
  v.dims = dims;
  auto& native = v.native.emplace<vol::VoxelVector<int16_t>>(n + vol::kNativePadding, int16_t{0});
  std::copy(values.begin(), values.end(), native.begin());
  vol::updateRange(v);
  CHECK(v.minValue == -1000.0f);
  CHECK(v.maxValue == 2999.0f);
  // bin = floor((x - lo) / (hi - lo) 256), the last value in the last bin.
  auto count = [](const auto& xs, double lo, double hi, int bins) {
    std::vector<double> c(size_t(bins), 0.0);
    for (const auto x : xs)
      c[size_t(std::min(bins - 1, static_cast<int>(std::floor((double(x) - lo) / (hi - lo) * bins))))] += 1.0;
    return c;
  };
  CHECK(vol::histogram1D(v, 256).counts == count(values, -1000, 2999, 256));
  CHECK(vol::histogram1D(v, 7).counts == count(values, -1000, 2999, 7));
  // uint8 over 3 .. 200; float32 with a NaN, which no range or bin counts.
  std::vector<uint8_t> bytes(n);
  for (size_t i = 0; i < n; ++i) bytes[i] = static_cast<uint8_t>(3 + (i * 7919) % 198);
  vol::Volume b;
  b.dims = dims;
  auto& nb = b.native.emplace<vol::VoxelVector<uint8_t>>(n + vol::kNativePadding, uint8_t{0});
  std::copy(bytes.begin(), bytes.end(), nb.begin());
  vol::updateRange(b);
  CHECK(b.minValue == 3.0f);
  CHECK(b.maxValue == 200.0f);
  CHECK(vol::histogram1D(b, 256).counts == count(bytes, 3, 200, 256));
  vol::Volume f = vol::makeVolume(dims, [&](int x, int y, int z) { return 0.25f * values[v.index(x, y, z)]; });
  f.data[777] = std::nanf("");
  vol::updateRange(f);
  CHECK(f.minValue == -250.0f);
  CHECK(f.maxValue == 749.75f);
  std::vector<float> finite;
  for (const float x : f.data)
    if (!std::isnan(x)) finite.push_back(x);
  CHECK(vol::histogram1D(f, 256).counts == count(finite, -250.0, 749.75, 256));
}

TEST_CASE("built-in volumes") {
  const auto ml = vol::makeBuiltin("builtin:marschner-lobb", 41);
  CHECK(ml.dims == glm::ivec3(41));
  CHECK(ml.minValue >= 0.0f);
  CHECK(ml.maxValue <= 1.0f);
  const auto scene = vol::makeBuiltin("lighting-scene", 40);
  // The two cubes overlap (15 + 20); the sphere only touches the larger cube at z = 2.5, between samples.
  CHECK(scene.maxValue == doctest::Approx(35.0));
  CHECK(scene.dims.z == 40);
  const auto sl = vol::makeBuiltin("shepp-logan", 32);
  CHECK(sl.at(16, 16, 16) == doctest::Approx(0.2));  // inside the skull and the brain: 1 - 0.8
  const auto ct = vol::makeBuiltin("ct-phantom", 32);
  CHECK(ct.maxValue == doctest::Approx(3000.0));
  CHECK_THROWS_AS(vol::makeBuiltin("teapot"), vislab::Error);
  CHECK_THROWS_AS(vol::makeBuiltin("shepp-logan", 4), vislab::Error);
}

TEST_CASE("dilatedMax: each voxel is the maximum of its clipped cube, against brute force") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> any(-5.0f, 5.0f);
  const glm::ivec3 d(9, 6, 13);  // lengths below, equal to and above the window sizes used
  auto v = vislab::volume::makeVolume(d, [&](int, int, int) { return any(rng); });
  for (int r : {1, 2, 3, 6}) {
    const auto m = vislab::volume::dilatedMax(v, r);
    int wrong = 0;
    for (int z = 0; z < d.z; ++z)
      for (int y = 0; y < d.y; ++y)
        for (int x = 0; x < d.x; ++x) {
          float best = -1e30f;
          for (int c = std::max(0, z - r); c <= std::min(d.z - 1, z + r); ++c)
            for (int b = std::max(0, y - r); b <= std::min(d.y - 1, y + r); ++b)
              for (int a = std::max(0, x - r); a <= std::min(d.x - 1, x + r); ++a) best = std::max(best, v.at(a, b, c));
          wrong += m.at(x, y, z) != best;
        }
    CHECK(wrong == 0);
  }
  // A single bright voxel grows into a cube of side 2r + 1, clipped at the border.
  auto one =
      vislab::volume::makeVolume(d, [](int x, int y, int z) { return x == 1 && y == 4 && z == 6 ? 2.0f : 0.0f; });
  const auto m = vislab::volume::dilatedMax(one, 2);
  CHECK(m.at(0, 2, 4) == 2.0f);
  CHECK(m.at(3, 5, 8) == 2.0f);
  CHECK(m.at(4, 4, 6) == 0.0f);
  CHECK(m.at(1, 1, 6) == 0.0f);
  CHECK(m.maxValue == 2.0f);
  CHECK(vislab::volume::dilatedMax(one, 0).at(1, 4, 6) == 2.0f);
}

TEST_CASE("boundGrid: each cell is the maximum from 4 voxels below its 4^3 voxels to 5 above, against brute force") {
  namespace vol = vislab::volume;
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> any(-5.0f, 5.0f);
  for (const glm::ivec3 d : {glm::ivec3(9, 6, 13), glm::ivec3(30, 17, 4), glm::ivec3(5, 3, 70), glm::ivec3(1, 1, 1)}) {
    const auto v = vol::makeVolume(d, [&](int, int, int) { return any(rng); });
    const vol::BoundGrid b = vol::boundGrid(v);
    REQUIRE(b.cells == (d + 3) / 4);
    REQUIRE(b.max.size() == static_cast<size_t>(b.cells.x) * b.cells.y * b.cells.z);
    int wrong = 0, loose = 0;
    for (int z = 0; z < d.z; ++z)
      for (int y = 0; y < d.y; ++y)
        for (int x = 0; x < d.x; ++x) {
          const glm::ivec3 c = glm::ivec3(x, y, z) / 4;  // the cell, and the voxels it covers: [4c - 4, 4c + 8]
          float best = -1e30f, reach = -1e30f;
          for (int k = std::max(0, 4 * c.z - 4); k <= std::min(d.z - 1, 4 * c.z + 8); ++k)
            for (int j = std::max(0, 4 * c.y - 4); j <= std::min(d.y - 1, 4 * c.y + 8); ++j)
              for (int i = std::max(0, 4 * c.x - 4); i <= std::min(d.x - 1, 4 * c.x + 8); ++i) {
                best = std::max(best, v.at(i, j, k));
                const bool read = i >= x - 4 && i <= x + 5 && j >= y - 4 && j <= y + 5 && k >= z - 4 && k <= z + 5;
                if (read) reach = std::max(reach, v.at(i, j, k));
              }
          wrong += b.at({x, y, z}) != best;
          loose += b.at({x, y, z}) < reach;  // never below what the samples of the next 4 voxels read
        }
    CHECK(wrong == 0);
    CHECK(loose == 0);
  }
  // Native int16 voxels (compared in their own type): the same cells as their float copy's.
  std::uniform_int_distribution<int> pick(-32768, 32767);
  const glm::ivec3 d{30, 17, 13};
  vol::Volume n;
  n.dims = d;
  auto& native = n.native.emplace<vol::VoxelVector<int16_t>>(n.voxelCount() + vol::kNativePadding, int16_t{0});
  for (size_t i = 0; i < n.voxelCount(); ++i) native[i] = static_cast<int16_t>(pick(rng));
  const auto asFloat = vol::makeVolume(d, [&](int x, int y, int z) { return n.at(x, y, z); });
  CHECK(vol::boundGrid(n).max == vol::boundGrid(asFloat).max);
  // A NaN voxel bounds its neighbourhood by +inf (never skipped); a bright voxel only the cells that reach it.
  auto one = vol::makeVolume({48, 4, 4}, [](int x, int, int) { return x == 2 ? 3.0f : 1.0f; });
  one.set(46, 0, 0) = std::nanf("");
  const vol::BoundGrid b = vol::boundGrid(one);
  CHECK(b.at({0, 0, 0}) == 3.0f);       // cell 0 covers x up to 8
  CHECK(b.at({4, 0, 0}) == 3.0f);       // cell 1 covers x from 0
  CHECK(b.at({8, 0, 0}) == 1.0f);       // cell 2 from 4
  CHECK(std::isinf(b.at({40, 0, 0})));  // cell 10 covers x from 36
  CHECK(b.at({36, 0, 0}) == 1.0f);      // cell 9 up to 44
}

TEST_CASE("halfResolution: block means by hand, and each preview voxel at its block's centre in the world") {
  // 5 x 4 x 3, value x + 10 y + 100 z: a block's mean is its centre's value, (2i + 0.5) + 10 (2j + 0.5) + ...;
  // the odd edges (x = 4, z = 2) repeat their last voxel: x mean 4, z mean 200 z-part.
  auto v = vol::makeVolume({5, 4, 3}, [](int x, int y, int z) { return static_cast<float>(x + 10 * y + 100 * z); });
  v.geometry = vol::geometryFrom({0.5, 0.7, 1.25},
                                 glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.4, glm::normalize(glm::dvec3(1, 2, 3)))),
                                 {10.0, -4.0, 2.5}, true, "test");
  const vol::Volume h = vol::halfResolution(v);
  REQUIRE(h.dims == glm::ivec3(3, 2, 2));
  CHECK(h.at(0, 0, 0) == doctest::Approx(0.5 + 5 + 50));
  CHECK(h.at(1, 1, 0) == doctest::Approx(2.5 + 25 + 50));
  CHECK(h.at(2, 1, 1) == doctest::Approx(4 + 25 + 200));  // x = 4 and z = 2 alone
  CHECK(h.minValue == doctest::Approx(55.5));
  for (glm::dvec3 j : {glm::dvec3(0, 0, 0), glm::dvec3(1, 1, 0), glm::dvec3(2, 0, 1)}) {
    const glm::dvec3 a = h.geometry.toWorld(j), b = v.geometry.toWorld(2.0 * j + 0.5);
    INFO("preview voxel " << j.x << "," << j.y << "," << j.z);
    CHECK(glm::length(a - b) < 1e-9);
  }
  CHECK(h.geometry.anatomical);
  CHECK(vol::halfResolution(vol::Volume{}).empty());
}
