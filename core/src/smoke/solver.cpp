#include "vislab/smoke/solver.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

namespace vislab::smoke {

namespace {
// FFTW's planner is not thread-safe; guard plan creation and destruction.
std::mutex& plannerMutex() {
  static std::mutex m;
  return m;
}

// Semi-Lagrangian advection of one row j (Stam 2001): each cell centre is traced back by n dt (u, v)
// cells and the sources sampled bilinearly, periodic. The wrap takes a modulo only when the traced
// position left the grid (rare), and the floor is a truncation with correction (std::floor is a library
// call without SSE4.1). src1/dst1 may be null.
void advectRow(int n, int j, float back, const float* u, const float* v, const float* src0, const float* src1,
               float* dst0, float* dst1) {
  auto floorInt = [](float x) {
    const int t = static_cast<int>(x);
    return t - (x < static_cast<float>(t));
  };
  auto wrap = [n](int i) { return (i >= 0 && i < n) ? i : field::wrapIndex(i, n); };
  for (int i = 0; i < n; ++i) {
    float x = static_cast<float>(i) - back * u[i], y = static_cast<float>(j) - back * v[i];
    // Runaway (huge or NaN) velocities must not overflow the int conversion.
    if (!(x > -1e6f && x < 1e6f)) x = std::isfinite(x) ? std::fmod(x, static_cast<float>(n)) : 0.0f;
    if (!(y > -1e6f && y < 1e6f)) y = std::isfinite(y) ? std::fmod(y, static_cast<float>(n)) : 0.0f;
    const int fi = floorInt(x), fj = floorInt(y);
    const float s = x - static_cast<float>(fi), t = y - static_cast<float>(fj);
    const int i0 = wrap(fi), j0 = wrap(fj);
    const int i1 = i0 + 1 == n ? 0 : i0 + 1, j1 = j0 + 1 == n ? 0 : j0 + 1;
    const size_t a = static_cast<size_t>(j0) * n + i0, b = static_cast<size_t>(j0) * n + i1,
                 c = static_cast<size_t>(j1) * n + i0, d = static_cast<size_t>(j1) * n + i1;
    dst0[i] = (1 - s) * ((1 - t) * src0[a] + t * src0[c]) + s * ((1 - t) * src0[b] + t * src0[d]);
    if (src1) dst1[i] = (1 - s) * ((1 - t) * src1[a] + t * src1[c]) + s * ((1 - t) * src1[b] + t * src1[d]);
  }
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
  for (auto* g : {&vx_, &vy_, &fx_, &fy_, &rho_, &rho0_}) *g = field::ScalarGrid(n, n);
  fft_ = std::make_unique<Fft>(n);
  steps_ = 0;
}

void SmokeSolver::reset() {
  for (auto* g : {&vx_, &vy_, &fx_, &fy_, &rho_, &rho0_}) std::fill(g->data.begin(), g->data.end(), 0.0f);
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
  // The framework's set_forces(): damp density and forces; the damped forces are the velocity sources,
  // added at once as Stam's solve() does first (u += dt f), fused into one pass over the grids.
  const float dt = params_.timeStep, rd = params_.densityDamping, fd = params_.forceDamping;
  const int n = params_.dim;
  forRows(n, [&](int j) {
    const size_t end = static_cast<size_t>(j + 1) * n;
    for (size_t i = static_cast<size_t>(j) * n; i < end; ++i) {
      rho0_.data[i] = rd * rho_.data[i];
      fx_.data[i] *= fd;
      fy_.data[i] *= fd;
      vx_.data[i] += dt * fx_.data[i];
      vy_.data[i] += dt * fy_.data[i];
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
  fftwf_execute(fft_->fwdU);
  fftwf_execute(fft_->fwdV);
  // Fourier space: viscous decay exp(-k^2 dt visc) and projection onto divergence-free fields,
  // u_hat -= k (k . u_hat) / |k|^2. Wave numbers: kx = 0..n/2 (r2c half), ky = j or j - n.
  // exp(-(kx^2 + ky^2) c) = exp(-kx^2 c) exp(-ky^2 c): two short tables instead of one exp per mode.
  const int nc = n / 2 + 1;
  const float c = dt * params_.viscosity;
  std::vector<float> decayX(nc), decayY(n);
  for (int i = 0; i < nc; ++i) decayX[i] = std::exp(-static_cast<float>(i) * i * c);
  for (int j = 0; j < n; ++j) {
    const float ky = static_cast<float>(j <= n / 2 ? j : j - n);
    decayY[j] = std::exp(-ky * ky * c);
  }
  forRows(n, [&](int j) {
    const float ky = static_cast<float>(j <= n / 2 ? j : j - n);
    for (int i = 0; i < nc; ++i) {
      const float kx = static_cast<float>(i);
      const float r = kx * kx + ky * ky;
      if (r == 0.0f) continue;
      const float f = decayX[i] * decayY[j], inv = 1.0f / r;
      const float axx = 1 - kx * kx * inv, axy = -kx * ky * inv, ayy = 1 - ky * ky * inv;
      fftwf_complex& u = fft_->specU[static_cast<size_t>(j) * nc + i];
      fftwf_complex& v = fft_->specV[static_cast<size_t>(j) * nc + i];
      for (int q = 0; q < 2; ++q) {
        const float U = u[q], V = v[q];
        u[q] = f * (axx * U + axy * V);
        v[q] = f * (axy * U + ayy * V);
      }
    }
  });
  both(n, [&] { fftwf_execute(fft_->invU); }, [&] { fftwf_execute(fft_->invV); });
}

void SmokeSolver::advectDensity() {
  // The framework's diffuse_matter(): semi-Lagrangian advection of the damped density. Fused with the
  // normalisation of the inverse FFT (FFTW's transforms are unnormalised: divide by n^2): the trace-back
  // of a cell needs only the cell's own new velocity.
  const int n = params_.dim;
  const float back = static_cast<float>(n) * params_.timeStep;
  const float norm = 1.0f / (static_cast<float>(n) * static_cast<float>(n));
  forRows(n, [&](int j) {
    const size_t row = static_cast<size_t>(j) * n;
    for (int i = 0; i < n; ++i) {
      vx_.data[row + i] = norm * fft_->realU[row + i];
      vy_.data[row + i] = norm * fft_->realV[row + i];
    }
    advectRow(n, j, back, &vx_.data[row], &vy_.data[row], rho0_.data.data(), nullptr, &rho_.data[row], nullptr);
  });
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
