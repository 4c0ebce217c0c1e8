#include "vislab/smoke/solver.h"

#include "vislab/smoke/advect.h"
#include "vislab/util/error.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

namespace vislab::smoke {

const fields::EnumNames& smokeFieldNames() {
  static constexpr const char* kNames[] = {"density", "velocity", "force", "divergence"};
  static_assert(std::size(kNames) == static_cast<size_t>(SmokeField::Divergence) + 1, "a name per value, in order");
  static const fields::EnumNames names{kNames, {}};
  return names;
}

namespace {
// FFTW's planner is not thread-safe; guard plan creation and destruction.
std::mutex& plannerMutex() {
  static std::mutex m;
  return m;
}

// Runs a and b side by side for large grids (their FFTs), one after the other for small ones.
template <typename A, typename B>
void both(int n, A a, B b) {
  if (n < 128) {
    a();
    b();
  } else {
    tbb::parallel_invoke(a, b);
  }
}

// Runs body(j) for every row j in parallel (TBB); rows are independent in every loop that uses it.
template <typename Body>
void forRows(int n, Body body) {
  if (n < 128) {  // small grids: threading costs more than it saves
    for (int j = 0; j < n; ++j) body(j);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 16), [&](const tbb::blocked_range<int>& r) {
    for (int j = r.begin(); j != r.end(); ++j) body(j);
  });
}
}  // namespace

int sanitizeDim(int dim) {
  dim = std::clamp(dim, 16, 512);
  return dim - (dim % 2);
}

// Real n x n arrays and their n x (n/2 + 1) spectra, with the four plans made once per size.
struct SmokeSolver::Fft {
  int n;
  float* realU;
  float* realV;
  fftwf_complex* specU;
  fftwf_complex* specV;
  fftwf_plan fwdU, fwdV, invU, invV;

  explicit Fft(int size) : n(size) {
    std::lock_guard lock(plannerMutex());
    const size_t nr = static_cast<size_t>(n) * n, nc = static_cast<size_t>(n) * (n / 2 + 1);
    realU = fftwf_alloc_real(nr);
    realV = fftwf_alloc_real(nr);
    specU = fftwf_alloc_complex(nc);
    specV = fftwf_alloc_complex(nc);
    // FFTW_ESTIMATE: the plan (and so the rounding) is the same on every run, so results are reproducible.
    fwdU = fftwf_plan_dft_r2c_2d(n, n, realU, specU, FFTW_ESTIMATE);
    fwdV = fftwf_plan_dft_r2c_2d(n, n, realV, specV, FFTW_ESTIMATE);
    invU = fftwf_plan_dft_c2r_2d(n, n, specU, realU, FFTW_ESTIMATE);
    invV = fftwf_plan_dft_c2r_2d(n, n, specV, realV, FFTW_ESTIMATE);
  }
  ~Fft() {
    std::lock_guard lock(plannerMutex());
    fftwf_destroy_plan(fwdU);
    fftwf_destroy_plan(fwdV);
    fftwf_destroy_plan(invU);
    fftwf_destroy_plan(invV);
    fftwf_free(realU);
    fftwf_free(realV);
    fftwf_free(specU);
    fftwf_free(specV);
  }
};

SmokeSolver::SmokeSolver(const SmokeParams& params) : params_(params) {
  params_.dim = sanitizeDim(params_.dim);
  allocate();
}

SmokeSolver::~SmokeSolver() = default;

void SmokeSolver::setParams(const SmokeParams& params) {
  const int oldDim = params_.dim;
  params_ = params;
  params_.dim = sanitizeDim(params.dim);
  if (!std::isfinite(params_.timeStep)) params_.timeStep = 0.4f;
  params_.timeStep = std::clamp(params_.timeStep, 0.0f, 10.0f);
  if (!std::isfinite(params_.viscosity)) params_.viscosity = 0.001f;
  params_.viscosity = std::clamp(params_.viscosity, 0.0f, 10.0f);
  if (params_.dim != oldDim) allocate();
}

void SmokeSolver::allocate() {
  const int n = params_.dim;
  for (auto* g : {&vx_, &vy_, &fx_, &fy_, &rho_, &rhoNext_}) *g = field::ScalarGrid(n, n);
  fft_ = std::make_unique<Fft>(n);
  steps_ = 0;
}

void SmokeSolver::reset() {
  for (auto* g : {&vx_, &vy_, &fx_, &fy_, &rho_, &rhoNext_}) std::fill(g->data.begin(), g->data.end(), 0.0f);
  steps_ = 0;
}

void SmokeSolver::load(const field::ScalarGrid& density, const field::ScalarGrid& vx, const field::ScalarGrid& vy,
                       long step) {
  const int n = density.width;
  const auto same = [n](const field::ScalarGrid& g) { return g.width == n && g.height == n; };
  if (!same(density) || !same(vx) || !same(vy) || sanitizeDim(n) != n)
    throw Error("smoke frame", "density and velocity must be n x n grids of one even n in 16..512, got " +
                                   std::to_string(density.width) + " x " + std::to_string(density.height));
  if (n != params_.dim) {
    params_.dim = n;
    allocate();
  }
  rho_ = density, vx_ = vx, vy_ = vy;
  for (auto* g : {&fx_, &fy_}) std::fill(g->data.begin(), g->data.end(), 0.0f);
  steps_ = step;
}

void SmokeSolver::stir(int cellX, int cellY, float dx, float dy) {
  const float len = std::sqrt(dx * dx + dy * dy);
  if (len > 0.0f) {
    dx *= 0.1f / len;
    dy *= 0.1f / len;
  }
  const int n = params_.dim, x = field::wrapIndex(cellX, n), y = field::wrapIndex(cellY, n);
  fx_.at(x, y) += dx;
  fy_.at(x, y) += dy;
  rho_.at(x, y) = params_.injectedDensity;
}

void SmokeSolver::addForce(int cellX, int cellY, float fx, float fy) {
  const int n = params_.dim, x = field::wrapIndex(cellX, n), y = field::wrapIndex(cellY, n);
  fx_.at(x, y) += fx;
  fy_.at(x, y) += fy;
}

void SmokeSolver::addDensity(int cellX, int cellY, float amount) {
  const int n = params_.dim;
  rho_.at(field::wrapIndex(cellX, n), field::wrapIndex(cellY, n)) += amount;
}

void SmokeSolver::step() {
  // The framework's set_forces(): damp forces (and density: see advectDensity); the damped forces are the
  // velocity sources, added at once as Stam's solve() does first (u += dt f), fused into one pass.
  // Damped forces would sink into denormal floats after some 500 steps: below kTinyValue (nothing a velocity
  // of order 1e-3 could feel) they become 0.
  const float dt = params_.timeStep, fd = params_.forceDamping;
  const int n = params_.dim;
  auto damp = [fd](float f) { return flushTiny(fd * f); };
  forRows(n, [&, dt, damp](int j) {
    const size_t row = static_cast<size_t>(j) * n;
    // Distinct grids: restrict lets the loop vectorise.
    float* __restrict fx = fx_.data.data() + row;
    float* __restrict fy = fy_.data.data() + row;
    float* __restrict vx = vx_.data.data() + row;
    float* __restrict vy = vy_.data.data() + row;
    for (int i = 0; i < n; ++i) {
      fx[i] = damp(fx[i]);
      fy[i] = damp(fy[i]);
      vx[i] += dt * fx[i];
      vy[i] += dt * fy[i];
    }
  });
  solve();
  advectDensity();
  ++steps_;
}

void SmokeSolver::solve() {
  const int n = params_.dim;
  const float dt = params_.timeStep;
  // Semi-Lagrangian advection: trace each cell centre back by dt u and sample bilinearly. Cell centre
  // x = (i + 0.5) / n, so the traced-back position in cell units is i - n dt u (Stam 2001).
  const float back = static_cast<float>(n) * dt;
  forRows(n, [&](int j) {
    const size_t row = static_cast<size_t>(j) * n;
    advectRow(n, j, back, &vx_.data[row], &vy_.data[row], vx_.data.data(), vy_.data.data(), &fft_->realU[row],
              &fft_->realV[row]);
  });
  both(
      n, [&] { fftwf_execute(fft_->fwdU); }, [&] { fftwf_execute(fft_->fwdV); });
  // Fourier space: viscous decay exp(-k^2 dt visc) and projection onto divergence-free fields,
  // u_hat -= k (k . u_hat) / |k|^2. Wave numbers: kx = 0..n/2 (r2c half), ky = j or j - n.
  // exp(-(kx^2 + ky^2) c) = exp(-kx^2 c) exp(-ky^2 c): two short tables instead of one exp per mode. The
  // table along x also holds FFTW's normalisation 1 / n^2 (its transforms are unnormalised) and is laid out
  // per float of the interleaved spectrum, so the loop below has no branch and vectorises. |k|^2 >= 1 except
  // for the mean mode, where kx = ky = 0 give axx = ayy = 1, axy = 0 whatever 1 / max(|k|^2, 1) is: that mode
  // is only normalised.
  const int nc = n / 2 + 1;
  const float c = dt * params_.viscosity, norm = 1.0f / (static_cast<float>(n) * static_cast<float>(n));
  std::vector<float> decayX(2 * nc), kxs(2 * nc), decayY(n);
  for (int e = 0; e < 2 * nc; ++e) {
    kxs[e] = static_cast<float>(e / 2);
    decayX[e] = norm * std::exp(-kxs[e] * kxs[e] * c);
  }
  for (int j = 0; j < n; ++j) {
    const float ky = static_cast<float>(j <= n / 2 ? j : j - n);
    decayY[j] = std::exp(-ky * ky * c);
  }
  forRows(n, [&](int j) {
    const float ky = static_cast<float>(j <= n / 2 ? j : j - n), dy = decayY[j];
    float* u = fft_->specU[static_cast<size_t>(j) * nc];
    float* v = fft_->specV[static_cast<size_t>(j) * nc];
    for (int e = 0; e < 2 * nc; ++e) {
      const float kx = kxs[e], r = kx * kx + ky * ky;
      const float inv = 1.0f / std::max(r, 1.0f), f = decayX[e] * dy;
      const float axx = 1 - kx * kx * inv, axy = -kx * ky * inv, ayy = 1 - ky * ky * inv;
      const float U = u[e], V = v[e];
      u[e] = f * (axx * U + axy * V);
      v[e] = f * (axy * U + ayy * V);
    }
  });
  // The inverse transforms write the velocity grids directly when FFTW accepts their alignment.
  float* outU = fft_->realU;
  float* outV = fft_->realV;
  if (fftwf_alignment_of(vx_.data.data()) == fftwf_alignment_of(outU) &&
      fftwf_alignment_of(vy_.data.data()) == fftwf_alignment_of(outV)) {
    outU = vx_.data.data();
    outV = vy_.data.data();
  }
  both(
      n, [&] { fftwf_execute_dft_c2r(fft_->invU, fft_->specU, outU); },
      [&] { fftwf_execute_dft_c2r(fft_->invV, fft_->specV, outV); });
  if (outU == fft_->realU) {
    std::copy(outU, outU + vx_.size(), vx_.data.begin());
    std::copy(outV, outV + vy_.size(), vy_.data.begin());
  }
}

void SmokeSolver::advectDensity() {
  // The framework's diffuse_matter(): semi-Lagrangian advection of the density with the new velocity, and the
  // damping of set_forces() (density x densityDamping) applied to the result (it commutes with the bilinear
  // sampling). Written into the second grid, which then becomes the density.
  const int n = params_.dim;
  const float back = static_cast<float>(n) * params_.timeStep;
  forRows(n, [&](int j) {
    const size_t row = static_cast<size_t>(j) * n;
    advectRow(n, j, back, &vx_.data[row], &vy_.data[row], rho_.data.data(), nullptr, &rhoNext_.data[row], nullptr,
              params_.densityDamping);
  });
  std::swap(rho_.data, rhoNext_.data);
}

field::ScalarGrid SmokeSolver::scalarField(SmokeField which) const {
  const int n = params_.dim;
  field::ScalarGrid out(n, n);
  switch (which) {
    case SmokeField::Density:
      return rho_;
    case SmokeField::VelocityMagnitude:
      for (size_t i = 0; i < out.size(); ++i) out.data[i] = std::hypot(vx_.data[i], vy_.data[i]);
      break;
    case SmokeField::ForceMagnitude:
      for (size_t i = 0; i < out.size(); ++i) out.data[i] = std::hypot(fx_.data[i], fy_.data[i]);
      break;
    case SmokeField::Divergence:
      // Central differences in domain units (cell side 1 / n), periodic.
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          out.at(i, j) =
              0.5f * static_cast<float>(n) *
              ((vx_.atWrap(i + 1, j) - vx_.atWrap(i - 1, j)) + (vy_.atWrap(i, j + 1) - vy_.atWrap(i, j - 1)));
      break;
  }
  return out;
}

double SmokeSolver::totalDensity() const {
  double s = 0.0;
  for (float v : rho_.data) s += v;
  return s;
}

void SmokeSolver::benchmarkFftsOnly(bool pairsConcurrent) {
  if (pairsConcurrent) {
    tbb::parallel_invoke([&] { fftwf_execute(fft_->fwdU); }, [&] { fftwf_execute(fft_->fwdV); });
    tbb::parallel_invoke([&] { fftwf_execute(fft_->invU); }, [&] { fftwf_execute(fft_->invV); });
    return;
  }
  fftwf_execute(fft_->fwdU);
  fftwf_execute(fft_->fwdV);
  fftwf_execute(fft_->invU);
  fftwf_execute(fft_->invV);
}

void scriptedStir(SmokeSolver& solver, long stepIndex) {
  // A source circling the centre at radius n/6, pushing tangentially; one revolution per 120 steps.
  const int n = solver.dim();
  const double a = 2.0 * 3.14159265358979 * static_cast<double>(stepIndex) / 120.0;
  const int x = static_cast<int>(n / 2 + n / 6.0 * std::cos(a)), y = static_cast<int>(n / 2 + n / 6.0 * std::sin(a));
  solver.stir(x, y, static_cast<float>(-std::sin(a)), static_cast<float>(std::cos(a)));
}

}  // namespace vislab::smoke
