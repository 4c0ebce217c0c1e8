#pragma once
// Particles through a changing 2D field: pathlines (each particle's own path over the last steps) and
// streaklines (the particles released one after another from a fixed seed, joined in order of release). In a
// steady flow both are streamlines; in the live smoke they differ, which is what they are for. Each step moves
// every particle by the midpoint rule (RK2) over the field of that step: p += h v(p + h/2 v(p)), h = the
// displacement per unit velocity of one simulation step (the smoke's n dt, in cells).
#include <deque>
#include <vector>

#include "vislab/util/fields.h"
#include "vislab/vector/vector_field.h"

namespace vislab::vector {

enum class ParticleMode { Off, Pathlines, Streaklines };
const fields::EnumNames& particleModeNames();  // "off", "pathlines", "streaklines"

struct ParticleOptions {
  ParticleMode mode = ParticleMode::Pathlines;
  int trail = 40;        // points kept per pathline, particles per streakline
  int lifetime = 200;    // pathlines: steps before a particle starts again from its seed (0: never)
  bool periodic = true;  // the smoke's domain; otherwise a particle that leaves it starts again from its seed
  // Streaklines: where two neighbouring particles have drifted more than this many cells apart, particles are
  // inserted between them (0: never), so a streak stays a curve where the flow stretches it. Each is placed where
  // a particle released at its moment would be: a cubic Hermite curve through its neighbours over their release
  // times (each tangent the derivative of the parabola through three neighbours), exact while the streak's
  // particles move quadratically in their release time.
  float maxGap = 0.0f;
  int maxInserted = 0;  // streaklines: at most this many inserted particles per streak (0: 16 x trail)

  bool operator==(const ParticleOptions&) const = default;
};

// One drawn curve: points oldest first (a pathline's oldest position, a streakline's oldest particle); the
// newest is the particle itself (pathlines) or the seed's latest release (streaklines). Periodic positions are
// unwrapped along the curve, as the streamlines'.
struct ParticleTrail {
  glm::vec2 seed{0.0f};
  std::deque<glm::dvec2> points;
  std::deque<double> released;  // streaklines: each particle's release step (fractional for inserted ones)
};

class ParticleTracer {
 public:
  // Starts again: one trail per seed, each at its seed. The options are kept as given (options() returns them).
  void reset(const std::vector<glm::vec2>& seeds, const ParticleOptions& o);
  // One simulation step of the field v: h cells per unit velocity.
  void advance(const VectorGrid& v, double h);
  const std::vector<ParticleTrail>& trails() const { return trails_; }
  const ParticleOptions& options() const { return o_; }
  long steps() const { return steps_; }

 private:
  glm::dvec2 move(const VectorGrid& v, glm::dvec2 p, double h, bool& inside) const;
  void advanceStreak(const VectorGrid& v, double h, ParticleTrail& t) const;
  void refine(ParticleTrail& t) const;
  ParticleOptions o_;
  std::vector<ParticleTrail> trails_;
  std::vector<int> age_;  // pathlines: steps since each particle (re)started
  long steps_ = 0;
};

}  // namespace vislab::vector
