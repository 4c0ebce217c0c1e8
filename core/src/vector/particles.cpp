#include "vislab/vector/particles.h"

#include <algorithm>
#include <cmath>

namespace vislab::vector {

const fields::EnumNames& particleModeNames() {
  static constexpr const char* kNames[] = {"off", "pathlines", "streaklines"};
  static_assert(std::size(kNames) == static_cast<size_t>(ParticleMode::Streaklines) + 1, "a name per value, in order");
  static const fields::EnumNames names{kNames, {}};
  return names;
}

void ParticleTracer::reset(const std::vector<glm::vec2>& seeds, const ParticleOptions& o) {
  o_ = o;
  trails_.clear();
  for (const glm::vec2 s : seeds) trails_.push_back({s, {glm::dvec2(s)}, {0.0}});
  age_.assign(trails_.size(), 0);
  steps_ = 0;
}

glm::dvec2 ParticleTracer::move(const VectorGrid& v, glm::dvec2 p, double h, bool& inside) const {
  const glm::dvec2 mid = p + 0.5 * h * sampleBilinear(v, p, o_.periodic);
  const glm::dvec2 next = p + h * sampleBilinear(v, mid, o_.periodic);
  inside = std::isfinite(next.x) && std::isfinite(next.y) && insideDomain(v, next, o_.periodic);
  return next;
}

// Every particle of the streak moves; those that left a bounded domain leave the streak, a new one is released
// at the seed, those released more than `trail` steps ago leave it, and wide gaps are refined.
void ParticleTracer::advanceStreak(const VectorGrid& v, double h, ParticleTrail& t) const {
  std::deque<glm::dvec2> points;
  std::deque<double> released;
  for (size_t k = 0; k < t.points.size(); ++k) {
    bool inside = true;
    const glm::dvec2 p = move(v, t.points[k], h, inside);
    if (!inside) continue;
    points.push_back(p);
    released.push_back(t.released[k]);
  }
  points.push_back(glm::dvec2(t.seed));
  released.push_back(static_cast<double>(steps_));
  const double keep = static_cast<double>(std::clamp(o_.trail, 2, 100000));
  while (!released.empty() && released.front() < static_cast<double>(steps_) - keep + 1.0) {
    points.pop_front();
    released.pop_front();
  }
  t.points = std::move(points);
  t.released = std::move(released);
  if (o_.maxGap > 0.0f) refine(t);
}

namespace {
// The tangent (per release step) at particle k: the derivative of the parabola through it and its neighbours
// over their release times (the three nearest at the ends), exact for motion quadratic in time, as a streak's
// arc of a rotation nearly is.
glm::dvec2 tangentAt(const ParticleTrail& t, size_t k) {
  const size_t n = t.points.size();
  const size_t a = std::min(k > 0 ? k - 1 : 0, n - 3);  // the first of the three points
  const double t0 = t.released[a], t1 = t.released[a + 1], t2 = t.released[a + 2], x = t.released[k];
  // d/dx of the Lagrange basis of (t0, t1, t2) at x.
  const double w0 = ((x - t1) + (x - t2)) / ((t0 - t1) * (t0 - t2));
  const double w1 = ((x - t0) + (x - t2)) / ((t1 - t0) * (t1 - t2));
  const double w2 = ((x - t0) + (x - t1)) / ((t2 - t0) * (t2 - t1));
  return w0 * t.points[a] + w1 * t.points[a + 1] + w2 * t.points[a + 2];
}

// The cubic Hermite curve from particle k to k + 1 at release time r (Catmull-Rom over non-uniform times).
glm::dvec2 hermite(const ParticleTrail& t, size_t k, double r) {
  const double t0 = t.released[k], dt = t.released[k + 1] - t0, s = (r - t0) / dt;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * t.points[k] + (s3 - 2 * s2 + s) * dt * tangentAt(t, k) +
         (-2 * s3 + 3 * s2) * t.points[k + 1] + (s3 - s2) * dt * tangentAt(t, k + 1);
}
}  // namespace

void ParticleTracer::refine(ParticleTrail& t) const {
  const size_t cap = static_cast<size_t>(o_.maxInserted > 0 ? o_.maxInserted : 16 * std::clamp(o_.trail, 2, 100000));
  size_t inserted = 0;
  for (const double r : t.released) inserted += r != std::floor(r);
  if (t.points.size() < 3 || inserted >= cap) return;  // three particles give the tangents
  std::deque<glm::dvec2> points{t.points.front()};
  std::deque<double> released{t.released.front()};
  size_t budget = cap - inserted;
  for (size_t k = 0; k + 1 < t.points.size(); ++k) {
    const double gap = glm::length(t.points[k + 1] - t.points[k]);
    const size_t pieces = std::min<size_t>(budget + 1, static_cast<size_t>(std::ceil(gap / o_.maxGap)));
    for (size_t i = 1; i < pieces; ++i) {  // pieces - 1 particles at evenly spaced release times
      const double r = t.released[k] + (t.released[k + 1] - t.released[k]) * static_cast<double>(i) / pieces;
      points.push_back(hermite(t, k, r));
      released.push_back(r);
    }
    budget -= pieces > 1 ? pieces - 1 : 0;
    points.push_back(t.points[k + 1]);
    released.push_back(t.released[k + 1]);
  }
  t.points = std::move(points);
  t.released = std::move(released);
}

void ParticleTracer::advance(const VectorGrid& v, double h) {
  if (v.empty()) return;
  ++steps_;
  const size_t keep = static_cast<size_t>(std::clamp(o_.trail, 2, 100000));
  for (size_t i = 0; i < trails_.size(); ++i) {
    ParticleTrail& t = trails_[i];
    bool inside = true;
    if (o_.mode == ParticleMode::Streaklines) {
      advanceStreak(v, h, t);
      continue;
    }
    const glm::dvec2 next = move(v, t.points.back(), h, inside);
    if (!inside || (o_.lifetime > 0 && ++age_[i] > o_.lifetime)) {  // start again from the seed
      t.points.assign(1, glm::dvec2(t.seed));
      age_[i] = 0;
      continue;
    }
    t.points.push_back(next);
    while (t.points.size() > keep) t.points.pop_front();
  }
}

}  // namespace vislab::vector
