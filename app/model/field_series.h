#pragma once
// A recorded 2D smoke series replayed in the lab instead of the live simulation (SimulationSettings::replay): the
// frames `vislab smoke --every K --out DIR/` writes (DIR, or a pattern or glob of its files), or one (T, H, W)
// density or (T, H, W, 2) velocity .npy. Each frame is put into the solver (smoke::SmokeSolver::load), so the 2D
// views, isolines, glyphs, streamlines, LIC and the particles read it as they read the live fields; pathlines and
// streaklines move through the recorded velocities (up to 8 steps of a frame's velocity per frame, as live).
#include <string>
#include <vector>

#include "vislab/io/npy.h"
#include "vislab/smoke/solver.h"

namespace vislab::app {

struct FieldSeries {
  std::string source;
  std::vector<long> steps;                     // each frame's simulation step (its time)
  std::vector<std::string> density, velocity;  // each frame's files ("": none, that field is zero)
  io::NpyArray stack;                          // a (T, H, W[, 2]) .npy, held whole
  bool stacked = false;
  size_t size() const { return steps.size(); }
};

// The frames spec names. vislab::Error(spec, why) where it names none, or a .npy is not (T, H, W[, 2]).
FieldSeries openFieldSeries(const std::string& spec);
// Frame k into the solver (its step count the frame's step). vislab::Error naming the file where it is not a field
// of the series' kind.
void loadFieldFrame(const FieldSeries& s, size_t k, smoke::SmokeSolver& solver);

}  // namespace vislab::app
