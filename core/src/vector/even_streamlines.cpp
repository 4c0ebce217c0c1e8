#include "vislab/vector/even_streamlines.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>

namespace vislab::vector {

namespace {
// The accepted lines' points in buckets of side d, so "is any point closer than r" looks at 3 x 3 buckets. On a
// periodic domain positions are wrapped and distances are the shortest across the border.
class PointGrid {
 public:
  PointGrid(const VectorGrid& v, double d, bool periodic)
      : w_(v.width),
        h_(v.height),
        d_(d),
        periodic_(periodic),
        nx_(std::max(1, static_cast<int>(std::ceil(w_ / d)))),
        ny_(std::max(1, static_cast<int>(std::ceil(h_ / d)))),
        buckets_(static_cast<size_t>(nx_) * ny_) {}

  void add(glm::dvec2 p) {
    p = wrap(p);
    buckets_[bucketOf(p)].push_back(p);
  }

  // Whether some point lies closer than r (r <= d) to p.
  bool near(glm::dvec2 p, double r) const {
    p = wrap(p);
    const int bx = bucketX(p.x), by = bucketY(p.y);
    for (int j = -1; j <= 1; ++j)
      for (int i = -1; i <= 1; ++i) {
        int x = bx + i, y = by + j;
        if (periodic_) {
          x = (x + nx_) % nx_;
          y = (y + ny_) % ny_;
        } else if (x < 0 || y < 0 || x >= nx_ || y >= ny_) {
          continue;
        }
        for (const glm::dvec2 q : buckets_[static_cast<size_t>(y) * nx_ + x])
          if (distance(p, q) < r) return true;
      }
    return false;
  }

 private:
  glm::dvec2 wrap(glm::dvec2 p) const {
    if (!periodic_) return p;
    return {p.x - w_ * std::floor(p.x / w_), p.y - h_ * std::floor(p.y / h_)};
  }
  double distance(glm::dvec2 a, glm::dvec2 b) const {
    glm::dvec2 t = glm::abs(a - b);
    if (periodic_) t = glm::min(t, glm::dvec2(w_, h_) - t);
    return glm::length(t);
  }
  int bucketX(double x) const { return std::clamp(static_cast<int>(x / d_), 0, nx_ - 1); }
  int bucketY(double y) const { return std::clamp(static_cast<int>(y / d_), 0, ny_ - 1); }
  size_t bucketOf(glm::dvec2 p) const { return static_cast<size_t>(bucketY(p.y)) * nx_ + bucketX(p.x); }

  double w_, h_, d_;
  bool periodic_;
  int nx_, ny_;
  std::vector<std::vector<glm::dvec2>> buckets_;
};

class EvenSeeder {
 public:
  EvenSeeder(const VectorGrid& v, const StreamlineOptions& o, const EvenSpacing& e)
      : v_(v),
        o_(o),
        d_(std::max(0.5, static_cast<double>(e.separation))),
        dTest_(d_ * std::clamp(static_cast<double>(e.testRatio), 0.05, 1.0)),
        maxLines_(e.maxLines),
        grid_(v, d_, o.periodic) {}

  std::vector<Streamline> run() {
    // From the domain's centre first, then from a grid of spacing d for the regions not reached.
    tryLine({0.5 * (v_.width - 1), 0.5 * (v_.height - 1)});
    drain();
    for (double y = 0.5 * d_; y < v_.height - 1 && full() == false; y += d_)
      for (double x = 0.5 * d_; x < v_.width - 1 && !full(); x += d_)
        if (tryLine({x, y})) drain();
    return std::move(lines_);
  }

 private:
  bool full() const { return static_cast<int>(lines_.size()) >= 2 * maxLines_; }

  // Traces a line from seed when it is far enough from the others; true when one was added.
  bool tryLine(glm::dvec2 seed) {
    if (full() || !insideDomain(v_, seed, o_.periodic) || grid_.near(seed, d_)) return false;
    Streamline forward = traceStreamline(v_, seed, o_, false, acceptFrom(seed));
    Streamline backward = traceStreamline(v_, seed, o_, true, acceptFrom(seed));
    if (forward.points.size() + backward.points.size() < 4) return false;  // the flow stands still here
    for (const auto* l : {&forward, &backward})
      for (const glm::dvec2 p : l->points) grid_.add(p);
    queue_.push_back(lines_.size());
    lines_.push_back(std::move(forward));
    lines_.push_back(std::move(backward));
    return true;
  }

  // The stopping test of a line from seed: near another line, or back at its own seed after going round (a
  // closed orbit is drawn once).
  std::function<bool(glm::dvec2)> acceptFrom(glm::dvec2 seed) const {
    return [this, seed, away = false](glm::dvec2 p) mutable {
      const double fromSeed = glm::length(p - seed);
      if (fromSeed > d_) away = true;
      return !(away && fromSeed < dTest_) && !grid_.near(p, dTest_);
    };
  }

  // Seeds at d on either side of the queued lines' points, breadth first.
  void drain() {
    while (!queue_.empty() && !full()) {
      const size_t first = queue_.front();
      queue_.pop_front();
      for (size_t part = first; part < first + 2; ++part) {
        const std::vector<glm::dvec2> points = lines_[part].points;  // a copy: lines_ grows meanwhile
        for (size_t i = 0; i + 1 < points.size(); ++i) {
          const glm::dvec2 t = points[i + 1] - points[i];
          const double len = glm::length(t);
          if (len <= 0.0) continue;
          const glm::dvec2 n(-t.y / len, t.x / len);
          tryLine(points[i] + d_ * n);
          tryLine(points[i] - d_ * n);
        }
      }
    }
  }

  const VectorGrid& v_;
  const StreamlineOptions& o_;
  double d_, dTest_;
  int maxLines_;
  PointGrid grid_;
  std::vector<Streamline> lines_;
  std::deque<size_t> queue_;  // the first entry of each line whose neighbours are still to be seeded
};
}  // namespace

std::vector<Streamline> evenlySpacedStreamlines(const VectorGrid& v, const StreamlineOptions& o, const EvenSpacing& e) {
  if (v.empty()) return {};
  return EvenSeeder(v, o, e).run();
}

}  // namespace vislab::vector
