#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "vislab/smoke/advect.h"
#include "vislab/smoke/solver.h"
#include "vislab/util/error.h"

namespace s = vislab::smoke;

namespace {
bool allFinite(const vislab::field::ScalarGrid& g) {
  for (float v : g.data)
    if (!std::isfinite(v)) return false;
  return true;
}
}  // namespace

TEST_CASE("smoke: without velocity and damping, density is conserved exactly") {
  s::SmokeParams p;
  p.dim = 32;
  p.densityDamping = 1.0f;
  s::SmokeSolver solver(p);
  solver.addDensity(5, 7, 3.0f);
  solver.addDensity(20, 30, 2.0f);
  for (int i = 0; i < 50; ++i) solver.step();
  CHECK(solver.totalDensity() == doctest::Approx(5.0).epsilon(1e-6));
  CHECK(solver.density().at(5, 7) == doctest::Approx(3.0));
}

TEST_CASE("smoke: a uniform velocity translates the density and conserves it") {
  // A uniform force has only the k = 0 mode, which the projection keeps: every cell moves alike.
  s::SmokeParams p;
  p.dim = 32;
  p.densityDamping = 1.0f;
  p.forceDamping = 1.0f;
  s::SmokeSolver solver(p);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) solver.addForce(x, y, 0.1f, 0.0f);
  solver.addDensity(10, 10, 4.0f);
  solver.step();  // u = dt f = 0.04 everywhere; then the force is taken away again
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) solver.addForce(x, y, -0.1f, 0.0f);
  for (int i = 0; i < 19; ++i) solver.step();
  CHECK(solver.totalDensity() == doctest::Approx(4.0).epsilon(1e-4));
  // The velocity field stays uniform (dt * f = 0.04 in domain units per time).
  CHECK(solver.velocityX().at(3, 4) == doctest::Approx(0.04).epsilon(1e-4));  // dt * f = 0.4 * 0.1
  CHECK(solver.velocityX().at(20, 25) == doctest::Approx(0.04).epsilon(1e-4));
  // 20 steps at 0.04 * 0.4 * 32 = 0.512 cells per step move the blob about 10 cells to the right.
  CHECK(solver.density().at(20, 10) > solver.density().at(10, 10));
  CHECK(std::fabs(solver.velocityY().at(3, 4)) < 1e-6);
}

TEST_CASE("smoke: projection makes the velocity divergence-free") {
  s::SmokeParams p;
  p.dim = 64;
  s::SmokeSolver solver(p);
  // A point force has a large divergent part. It is kept small: a cell whose own velocity carries it more
  // than one cell per step advects itself away (Stam's scheme), leaving nothing to test.
  solver.addForce(32, 32, 0.05f, 0.0f);
  solver.step();
  const auto div = solver.scalarField(s::SmokeField::Divergence);
  const auto vel = solver.scalarField(s::SmokeField::VelocityMagnitude);
  float maxDiv = 0, maxVel = 0;
  for (size_t i = 0; i < div.size(); ++i) {
    maxDiv = std::max(maxDiv, std::fabs(div.data[i]));
    maxVel = std::max(maxVel, vel.data[i]);
  }
  CHECK(maxVel > 0.0f);
  // Central differences of a spectrally projected field are small but not exactly zero.
  CHECK(maxDiv < 0.2f * maxVel * 64);
}

TEST_CASE("smoke: stays finite after 10,000 steps of strong stirring, at GUI extremes") {
  for (int dim : {16, 64}) {
    for (float dt : {0.01f, 2.0f}) {
      s::SmokeParams p;
      p.dim = dim;
      p.timeStep = dt;
      p.viscosity = dt > 1 ? 0.0f : 0.1f;
      p.injectedDensity = 100.0f;
      s::SmokeSolver solver(p);
      for (long i = 0; i < 10000; ++i) {
        solver.stir(static_cast<int>(i * 7 % dim), static_cast<int>(i * 3 % dim), 1.0f, -1.0f);
        s::scriptedStir(solver, i);
        solver.step();
      }
      CHECK(allFinite(solver.density()));
      CHECK(allFinite(solver.velocityX()));
      CHECK(allFinite(solver.velocityY()));
    }
  }
}

TEST_CASE("smoke: deterministic, and the grid size is sanitised") {
  s::SmokeParams p;
  p.dim = 48;
  s::SmokeSolver a(p), b(p);
  for (long i = 0; i < 30; ++i) {
    s::scriptedStir(a, i);
    s::scriptedStir(b, i);
    a.step();
    b.step();
  }
  CHECK(a.density().data == b.density().data);
  CHECK(s::sanitizeDim(7) == 16);
  CHECK(s::sanitizeDim(101) == 100);
  CHECK(s::sanitizeDim(9999) == 512);
}

TEST_CASE("smoke: the mouse stir of the original framework") {
  s::SmokeSolver solver;
  solver.stir(-1, 64, 3.0f, 4.0f);  // wraps to (63, 0)
  CHECK(solver.density().at(63, 0) == doctest::Approx(10.0));
  solver.step();  // force (0.06, 0.08) damped x0.85 becomes velocity source
  CHECK(solver.totalDensity() > 0.0);
}

TEST_CASE("smoke advection: whole-cell shifts move the row exactly, half cells average, the edges wrap") {
  const int n = 16;
  std::vector<float> src(n * n), u(n), v(n), dst(n), dst2(n);
  for (int k = 0; k < n * n; ++k) src[k] = static_cast<float>(k);  // f(i, j) = j n + i
  const int j = 5;
  // back u = 3 cells to the right: cell i samples i - 3 (wrapping to the row's end for i < 3).
  for (int i = 0; i < n; ++i) u[i] = 3.0f, v[i] = 0.0f;
  s::advectRow(n, j, 1.0f, u.data(), v.data(), src.data(), nullptr, dst.data(), nullptr);
  for (int i = 0; i < n; ++i) CHECK(dst[i] == static_cast<float>(j * n + (i - 3 + n) % n));
  // A quarter cell down and half a cell left: the bilinear mean of the four neighbours, by hand.
  for (int i = 0; i < n; ++i) u[i] = -0.5f, v[i] = 0.25f;
  s::advectRow(n, j, 1.0f, u.data(), v.data(), src.data(), src.data(), dst.data(), dst2.data(), 2.0f);
  for (int i = 0; i < n; ++i) {
    // position (i + 0.5, j - 0.25): rows j - 1 (weight 0.25) and j (0.75); columns i and i + 1 (0.5 each).
    const int i1 = (i + 1) % n;
    const float rowLo = 0.5f * ((j - 1) * n + i) + 0.5f * ((j - 1) * n + i1);
    const float rowHi = 0.5f * (j * n + i) + 0.5f * (j * n + i1);
    CHECK(dst[i] == doctest::Approx(2.0f * (0.25f * rowLo + 0.75f * rowHi)));
    CHECK(dst2[i] == dst[i]);
  }
  // Row 0 traced half a cell down reaches row n - 1.
  for (int i = 0; i < n; ++i) u[i] = 0.0f, v[i] = 0.5f;
  s::advectRow(n, 0, 1.0f, u.data(), v.data(), src.data(), nullptr, dst.data(), nullptr);
  for (int i = 0; i < n; ++i) CHECK(dst[i] == doctest::Approx(0.5f * i + 0.5f * ((n - 1) * n + i)));
}

TEST_CASE("smoke advection: the vector path equals the scalar path, runaway and NaN velocities included") {
  for (int n : {16, 18, 22, 64}) {  // 18 and 22 leave a tail after the eight-cell groups
    std::mt19937 rng(7u + static_cast<unsigned>(n));
    std::uniform_real_distribution<float> any(-3.0f, 3.0f);
    std::vector<float> src(n * n), u(n), v(n), a(n), b(n), a1(n), b1(n);
    for (float& x : src) x = any(rng);
    for (int j : {0, 1, n / 2, n - 1}) {
      for (int i = 0; i < n; ++i) u[i] = any(rng), v[i] = any(rng);
      u[1] = std::numeric_limits<float>::quiet_NaN();
      v[2] = 1e30f;
      u[3] = -1e9f;
      u[4] = static_cast<float>(n) * 1000.5f;  // far but within the clamp: wraps around
      s::advectRow(n, j, 2.5f, u.data(), v.data(), src.data(), src.data(), a.data(), a1.data(), 0.9f);
      s::advectRowScalar(n, j, 2.5f, u.data(), v.data(), src.data(), src.data(), b.data(), b1.data(), 0.9f);
      for (int i = 0; i < n; ++i) {
        CHECK(std::isfinite(a[i]));
        CHECK(a[i] == doctest::Approx(b[i]).epsilon(1e-6));
        CHECK(a1[i] == doctest::Approx(b1[i]).epsilon(1e-6));
      }
    }
  }
}

TEST_CASE("smoke: damped forces end at exactly zero instead of lingering as denormals") {
  s::SmokeParams p;
  p.dim = 16;
  s::SmokeSolver solver(p);
  solver.addForce(3, 4, 0.1f, -0.1f);
  // 0.1 x 0.85^k drops below 1e-30 after k = 411 steps (log(1e-29) / log(0.85) = 410.7).
  for (int i = 0; i < 410; ++i) solver.step();
  CHECK(solver.scalarField(s::SmokeField::ForceMagnitude).at(3, 4) > 0.0f);
  CHECK(solver.scalarField(s::SmokeField::ForceMagnitude).at(3, 4) < 1e-29f);
  solver.step();
  CHECK(solver.scalarField(s::SmokeField::ForceMagnitude).at(3, 4) == 0.0f);
}

TEST_CASE("smoke advection: results below 1e-30 become zero, larger ones are kept") {
  const int n = 16;
  std::vector<float> src(n * n, 0.0f), u(n, 0.0f), v(n, 0.0f), dst(n), ref(n);
  src[5 * n + 2] = 5e-31f;   // below the limit
  src[5 * n + 3] = -2e-30f;  // above it (in magnitude)
  src[5 * n + 4] = 1e-38f;   // denormal
  src[5 * n + 9] = 3.0f;
  for (auto* f : {&s::advectRow, &s::advectRowScalar}) {
    f(n, 5, 1.0f, u.data(), v.data(), src.data(), nullptr, dst.data(), nullptr, 1.0f);
    CHECK(dst[2] == 0.0f);
    CHECK(dst[3] == -2e-30f);
    CHECK(dst[4] == 0.0f);
    CHECK(dst[9] == 3.0f);
  }
}

TEST_CASE("smoke: a recorded frame loaded replaces the fields and clears the forces; bad sizes are refused") {
  // b stirs for 20 steps (forces are left, damped), then loads a still frame: uniform density 2, no velocity. With the
  // forces cleared nothing moves it: a step keeps the velocity exactly zero (left forces would have pushed it).
  vislab::smoke::SmokeParams p;
  p.dim = 64;
  vislab::smoke::SmokeSolver b(p);
  for (long i = 0; i < 20; ++i) vislab::smoke::scriptedStir(b, i), b.step();
  vislab::field::ScalarGrid rho(32, 32, 2.0f), zero(32, 32, 0.0f);
  b.load(rho, zero, zero, 120);
  CHECK(b.dim() == 32);  // the frame's grid
  CHECK(b.steps() == 120);
  CHECK(b.density().data == rho.data);
  b.step();
  CHECK(b.steps() == 121);
  float speed = 0;
  for (size_t i = 0; i < zero.data.size(); ++i)
    speed = std::max({speed, std::abs(b.velocityX().data[i]), std::abs(b.velocityY().data[i])});
  CHECK(speed == 0.0f);
  vislab::field::ScalarGrid odd(15, 15), sq(16, 16), wide(16, 8);
  CHECK_THROWS_AS(b.load(odd, odd, odd, 0), vislab::Error);
  CHECK_THROWS_AS(b.load(sq, wide, sq, 0), vislab::Error);
}
