#pragma once
#include <vector>

#include <glm/vec2.hpp>

#include "vislab/isolines/marching_squares.h"

namespace vislab::isolines {

// A connected isoline: points in order; closed when the last point joins the first.
struct Polyline {
  std::vector<glm::vec2> points;  // x = column, y = row
  bool closed = false;            // a loop (the first point is not repeated)
};

// Joins segments that share an edge into polylines (exact: by edge id, not by coordinates). Across the
// seam of a periodic grid the coordinates jump, so a line is cut there into open pieces.
std::vector<Polyline> stitch(const std::vector<Segment>& segments);

// Total length of a polyline (including the closing piece of a loop).
float length(const Polyline& p);

// A label position: where on which polyline a value label goes.
struct LabelPlacement {
  int polyline;      // index into the polylines given
  glm::vec2 center;  // label centre, in the same units as the points
  float angle;       // direction of the line there, radians
};

// Greedy, non-overlapping label placement: one label near the middle of every polyline at least
// minLength long, skipped when its box (width x height, axis-aligned, same units) would overlap an
// earlier label.
std::vector<LabelPlacement> placeLabels(const std::vector<Polyline>& lines, float minLength, float width, float height);

}  // namespace vislab::isolines
