#include "vislab/vector/particles.h"

#include <algorithm>
#include <cmath>

namespace vislab::vector {

const fields::EnumNames& particleModeNames() {
  static constexpr const char* kNames[] = {"off", "pathlines", "streaklines"};
  static const fields::EnumNames names{kNames, {}};
  return names;
}

void ParticleTracer::reset(const std::vector<glm::vec2>& seeds, const ParticleOptions& o) {
  o_ = o;
  trails_.clear();
  for (const glm::vec2 s : seeds) trails_.push_back({s, {glm::dvec2(s)}});
  age_.assign(trails_.size(), 0);
  steps_ = 0;
}

glm::dvec2 ParticleTracer::move(const VectorGrid& v, glm::dvec2 p, double h, bool& inside) const {
  const glm::dvec2 mid = p + 0.5 * h * sampleBilinear(v, p, o_.periodic);
  const glm::dvec2 next = p + h * sampleBilinear(v, mid, o_.periodic);
  inside = std::isfinite(next.x) && std::isfinite(next.y) && insideDomain(v, next, o_.periodic);
  return next;
}

void ParticleTracer::advance(const VectorGrid& v, double h) {
  if (v.empty()) return;
  ++steps_;
  const size_t keep = static_cast<size_t>(std::clamp(o_.trail, 2, 100000));
  for (size_t i = 0; i < trails_.size(); ++i) {
    ParticleTrail& t = trails_[i];
    bool inside = true;
    if (o_.mode == ParticleMode::Streaklines) {
      // Every particle of the streak moves; a new one is released at the seed; the oldest leave the streak.
      for (auto& p : t.points) {
        bool in = true;
        p = move(v, p, h, in);
      }
      std::erase_if(t.points, [&](const glm::dvec2& p) { return !insideDomain(v, p, o_.periodic); });
      t.points.push_back(glm::dvec2(t.seed));
      while (t.points.size() > keep) t.points.pop_front();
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
