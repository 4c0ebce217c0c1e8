#pragma once
#include <memory>
#include "vislab/util/fields.h"

#include "vislab/field/grid2d.h"

namespace vislab::smoke {

// Parameters of the stable-fluids solver; defaults are the original Smoke framework's.
struct SmokeParams {
  int dim = 64;                   // grid size n x n (even, 16..512 in the GUI)
  float timeStep = 0.4f;          // dt
  float viscosity = 0.001f;       // kinematic viscosity
  float injectedDensity = 10.0f;  // density set at the stirred cell
  float densityDamping = 0.995f;  // density multiplied by this each step
  float forceDamping = 0.85f;     // forces multiplied by this each step
};

// Which scalar field of the simulation to show.
enum class SmokeField { Density, VelocityMagnitude, ForceMagnitude, Divergence };
// The names ("density", "velocity", "force", "divergence") of SmokeField.
const fields::EnumNames& smokeFieldNames();

// Stable fluids after Stam, "A Simple Fluid Solver based on the FFT" (J. Graphics Tools, 2001):
// add forces, semi-Lagrangian advection, viscous diffusion and projection in Fourier space (FFTW
// real-to-complex, single precision, plans made once per grid size), then the density is advected.
// Periodic grid; cell (i, j) = column i (x), row j (y), origin bottom-left; velocities in domain units
// (the domain is [0, 1]^2). Deterministic: the same inputs give the same fields bit for bit.
class SmokeSolver {
 public:
  explicit SmokeSolver(const SmokeParams& params = {});
  ~SmokeSolver();
  SmokeSolver(const SmokeSolver&) = delete;
  SmokeSolver& operator=(const SmokeSolver&) = delete;

  // Changes parameters; a different (sanitised) dim rebuilds the grids and plans and clears the fields.
  void setParams(const SmokeParams& params);
  const SmokeParams& params() const { return params_; }
  int dim() const { return params_.dim; }
  // Clears density, velocity and forces.
  void reset();
  // One time step: damping, forces into velocity, Stam's solve, density advection.
  void step();
  // The original framework's mouse drag: force += 0.1 * (dx, dy) / |(dx, dy)| at the cell, density set
  // to injectedDensity. Cell indices wrap; (dx, dy) is the mouse motion in grid units, y up.
  void stir(int cellX, int cellY, float dx, float dy);
  // Adds a force and density at a cell directly (scripted stirring).
  void addForce(int cellX, int cellY, float fx, float fy);
  void addDensity(int cellX, int cellY, float amount);

  // A recorded frame's fields (a replay of `vislab smoke --every`): density and velocity, each n x n with n the
  // sanitised size of itself (the grids are rebuilt for another n, as setParams does); the forces cleared, the step
  // count set to `step`. vislab::Error when the three grids differ in size or n is not a valid grid size.
  void load(const field::ScalarGrid& density, const field::ScalarGrid& vx, const field::ScalarGrid& vy, long step);

  // A scalar field for display (a copy, n x n).
  field::ScalarGrid scalarField(SmokeField which) const;
  const field::ScalarGrid& density() const { return rho_; }
  const field::ScalarGrid& velocityX() const { return vx_; }
  const field::ScalarGrid& velocityY() const { return vy_; }
  // Total density sum over the grid (for conservation checks).
  double totalDensity() const;
  // Number of steps since the last reset.
  long steps() const { return steps_; }

  // The two forward and two inverse FFTs of one step, alone (benchmark reference): one after the other,
  // or u and v side by side as step() runs them.
  void benchmarkFftsOnly(bool pairsConcurrent = false);

 private:
  void allocate();
  void solve();
  void advectDensity();

  struct Fft;
  SmokeParams params_;
  field::ScalarGrid vx_, vy_, fx_, fy_, rho_, rhoNext_;  // rhoNext_: the density advection's output
  std::unique_ptr<Fft> fft_;
  long steps_ = 0;
};

// GUI range of the grid size: even numbers in [16, 512]; out-of-range values are clamped.
int sanitizeDim(int dim);

// Deterministic scripted stirring used by `vislab smoke` and tests: a rotating source near the centre.
void scriptedStir(SmokeSolver& solver, long stepIndex);

}  // namespace vislab::smoke
