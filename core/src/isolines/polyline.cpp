#include "vislab/isolines/polyline.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace vislab::isolines {

std::vector<Polyline> stitch(const std::vector<Segment>& segs) {
  // Every edge id is shared by at most two segment ends (one per adjacent cell): a flat table indexed by
  // edge id holds both (much faster than a hash map for the lab's per-step re-stitching).
  int maxEdge = -1;
  for (const auto& g : segs) maxEdge = std::max({maxEdge, g.edgeA, g.edgeB});
  std::vector<std::pair<int, int>> table(static_cast<size_t>(maxEdge + 1), {-1, -1});
  auto addEnd = [&](int edge, int ref) {
    auto& e = table[static_cast<size_t>(edge)];
    (e.first < 0 ? e.first : e.second) = ref;
  };
  for (int s = 0; s < static_cast<int>(segs.size()); ++s) {
    addEnd(segs[s].edgeA, 2 * s);
    addEnd(segs[s].edgeB, 2 * s + 1);
  }
  auto pointOf = [&](int ref) {
    const Segment& s = segs[ref / 2];
    return ref % 2 ? glm::vec2(s.x1, s.y1) : glm::vec2(s.x0, s.y0);
  };
  auto edgeOf = [&](int ref) { return ref % 2 ? segs[ref / 2].edgeB : segs[ref / 2].edgeA; };
  // The other segment end on the same edge, when it lies at the same point (not across a periodic seam).
  auto partner = [&](int ref) {
    const auto& e = table[static_cast<size_t>(edgeOf(ref))];
    const int other = e.first == ref ? e.second : e.first;
    if (other < 0 || pointOf(other) != pointOf(ref)) return -1;
    return other;
  };
  std::vector<char> used(segs.size(), 0);
  std::vector<Polyline> lines;
  // Walks from segment end `ref` outwards, appending points, until the line ends or comes back.
  auto walk = [&](int ref, std::vector<glm::vec2>& pts, int startSeg) {
    for (;;) {
      const int next = partner(ref);
      if (next < 0) return false;
      const int seg = next / 2;
      if (seg == startSeg) return true;  // closed
      if (used[seg]) return false;
      used[seg] = 1;
      const int far = next ^ 1;
      pts.push_back(pointOf(far));
      ref = far;
    }
  };
  for (int s = 0; s < static_cast<int>(segs.size()); ++s) {
    if (used[s]) continue;
    used[s] = 1;
    std::vector<glm::vec2> fwd = {pointOf(2 * s), pointOf(2 * s + 1)};
    Polyline p;
    if (walk(2 * s + 1, fwd, s)) {
      fwd.pop_back();  // the walk came back to the first point; a loop does not repeat it
      p.points = std::move(fwd);
      p.closed = true;
    } else {
      std::vector<glm::vec2> bwd;
      walk(2 * s, bwd, s);
      p.points.assign(bwd.rbegin(), bwd.rend());
      p.points.insert(p.points.end(), fwd.begin(), fwd.end());
    }
    lines.push_back(std::move(p));
  }
  return lines;
}

float length(const Polyline& p) {
  float len = 0.0f;
  for (size_t i = 1; i < p.points.size(); ++i) len += glm::length(p.points[i] - p.points[i - 1]);
  if (p.closed && p.points.size() > 2) len += glm::length(p.points.front() - p.points.back());
  return len;
}

std::vector<LabelPlacement> placeLabels(const std::vector<Polyline>& lines, float minLength, float width,
                                        float height) {
  std::vector<LabelPlacement> out;
  for (int k = 0; k < static_cast<int>(lines.size()); ++k) {
    const Polyline& p = lines[k];
    if (p.points.size() < 2) continue;
    const float total = length(p);
    if (total < minLength) continue;
    // Walk to half the length.
    float acc = 0.0f;
    for (size_t i = 1; i < p.points.size(); ++i) {
      const glm::vec2 d = p.points[i] - p.points[i - 1];
      const float l = glm::length(d);
      if (acc + l >= 0.5f * total && l > 0.0f) {
        const glm::vec2 c = p.points[i - 1] + d * ((0.5f * total - acc) / l);
        bool overlaps = false;
        for (const auto& o : out)
          if (std::fabs(o.center.x - c.x) < width && std::fabs(o.center.y - c.y) < height) overlaps = true;
        if (!overlaps) out.push_back({k, c, std::atan2(d.y, d.x)});
        break;
      }
      acc += l;
    }
  }
  return out;
}

}  // namespace vislab::isolines
