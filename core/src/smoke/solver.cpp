#include "vislab/smoke/solver.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace vislab::smoke {

namespace {
// FFTW's planner is not thread-safe; guard plan creation and destruction.
std::mutex& plannerMutex() {
  static std::mutex m;
  return m;
}

// Bilinear, periodic sample of g at grid position (x0, y0) in cell units.
inline float samplePeriodic(const field::ScalarGrid& g, float x0, float y0) {
  const int n = g.width;
  const float fx = std::floor(x0), fy = std::floor(y0);
  const float s = x0 - fx, t = y0 - fy;
  const int i0 = field::wrapIndex(static_cast<int>(fx), n), j0 = field::wrapIndex(static_cast<int>(fy), n);
  const int i1 = i0 + 1 == n ? 0 : i0 + 1, j1 = j0 + 1 == n ? 0 : j0 + 1;
  return (1 - s) * ((1 - t) * g.at(i0, j0) + t * g.at(i0, j1)) + s * ((1 - t) * g.at(i1, j0) + t * g.at(i1, j1));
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
  for (auto* g : {&vx_, &vy_, &vx0_, &vy0_, &fx_, &fy_, &rho_, &rho0_}) *g = field::ScalarGrid(n, n);
  fft_ = std::make_unique<Fft>(n);
  steps_ = 0;
}

void SmokeSolver::reset() {
  for (auto* g : {&vx_, &vy_, &vx0_, &vy0_, &fx_, &fy_, &rho_, &rho0_}) std::fill(g->data.begin(), g->data.end(), 0.0f);
  steps_ = 0;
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
  // The framework's set_forces(): damp density and forces; the forces become the velocity sources.
  for (size_t i = 0; i < rho_.size(); ++i) {
    rho0_.data[i] = params_.densityDamping * rho_.data[i];
    fx_.data[i] *= params_.forceDamping;
    fy_.data[i] *= params_.forceDamping;
    vx0_.data[i] = fx_.data[i];
    vy0_.data[i] = fy_.data[i];
  }
  solve();
  advectDensity();
  ++steps_;
}

void SmokeSolver::solve() {
  const int n = params_.dim;
  const float dt = params_.timeStep;
  // Add sources: u += dt u0, and keep the result for advection.
  for (size_t i = 0; i < vx_.size(); ++i) {
    vx_.data[i] += dt * vx0_.data[i];
    vx0_.data[i] = vx_.data[i];
    vy_.data[i] += dt * vy0_.data[i];
    vy0_.data[i] = vy_.data[i];
  }
  // Semi-Lagrangian advection: trace each cell centre back by dt u and sample bilinearly.
  const float nf = static_cast<float>(n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const float x = (i + 0.5f) / nf, y = (j + 0.5f) / nf;
      const float x0 = nf * (x - dt * vx0_.at(i, j)) - 0.5f, y0 = nf * (y - dt * vy0_.at(i, j)) - 0.5f;
      fft_->realU[static_cast<size_t>(j) * n + i] = samplePeriodic(vx0_, x0, y0);
      fft_->realV[static_cast<size_t>(j) * n + i] = samplePeriodic(vy0_, x0, y0);
    }
  }
  fftwf_execute(fft_->fwdU);
  fftwf_execute(fft_->fwdV);
  // Fourier space: viscous decay exp(-k^2 dt visc) and projection onto divergence-free fields,
  // u_hat -= k (k . u_hat) / |k|^2. Wave numbers: kx = 0..n/2 (r2c half), ky = j or j - n.
  const int nc = n / 2 + 1;
  for (int j = 0; j < n; ++j) {
    const float ky = static_cast<float>(j <= n / 2 ? j : j - n);
    for (int i = 0; i < nc; ++i) {
      const float kx = static_cast<float>(i);
      const float r = kx * kx + ky * ky;
      if (r == 0.0f) continue;
      const float f = std::exp(-r * dt * params_.viscosity);
      fftwf_complex& u = fft_->specU[static_cast<size_t>(j) * nc + i];
      fftwf_complex& v = fft_->specV[static_cast<size_t>(j) * nc + i];
      for (int c = 0; c < 2; ++c) {
        const float U = u[c], V = v[c];
        u[c] = f * ((1 - kx * kx / r) * U - kx * ky / r * V);
        v[c] = f * (-ky * kx / r * U + (1 - ky * ky / r) * V);
      }
    }
  }
  fftwf_execute(fft_->invU);
  fftwf_execute(fft_->invV);
  const float norm = 1.0f / (nf * nf);  // FFTW's transforms are unnormalised
  for (size_t i = 0; i < vx_.size(); ++i) {
    vx_.data[i] = norm * fft_->realU[i];
    vy_.data[i] = norm * fft_->realV[i];
  }
}

void SmokeSolver::advectDensity() {
  // The framework's diffuse_matter(): semi-Lagrangian advection of the damped density.
  const int n = params_.dim;
  const float nf = static_cast<float>(n), dt = params_.timeStep;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const float x = (i + 0.5f) / nf, y = (j + 0.5f) / nf;
      const float x0 = nf * (x - dt * vx_.at(i, j)) - 0.5f, y0 = nf * (y - dt * vy_.at(i, j)) - 0.5f;
      rho_.at(i, j) = samplePeriodic(rho0_, x0, y0);
    }
  }
}

field::ScalarGrid SmokeSolver::scalarField(SmokeField which) const {
  const int n = params_.dim;
  field::ScalarGrid out(n, n);
  switch (which) {
    case SmokeField::Density: return rho_;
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
          out.at(i, j) = 0.5f * static_cast<float>(n) * ((vx_.atWrap(i + 1, j) - vx_.atWrap(i - 1, j)) +
                                             (vy_.atWrap(i, j + 1) - vy_.atWrap(i, j - 1)));
      break;
  }
  return out;
}

double SmokeSolver::totalDensity() const {
  double s = 0.0;
  for (float v : rho_.data) s += v;
  return s;
}

void SmokeSolver::benchmarkFftsOnly() {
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
