#pragma once
// Evenly spaced streamlines (Jobard and Lefer, "Creating Evenly-Spaced Streamlines of Arbitrary Density", 1997):
// every line keeps a separation distance d from the others. A line is traced both ways from a seed that lies
// at least d from every accepted point and stops where it comes closer than d_test = ratio d to another line;
// new seeds are taken at distance d on either side of each accepted line's points, then (for what the flow
// does not reach from there) from a grid of spacing d, until no seed is left.
#include <vector>

#include "vislab/vector/streamlines.h"

namespace vislab::vector {

struct EvenSpacing {
  float separation = 8.0f;  // d, cells
  float testRatio = 0.5f;   // d_test / d: how close a growing line may come to another
  int maxLines = 5000;      // a bound on the work (each line is two entries: forward and backward)
};

// The lines over v with o's integrator, step and stopping rules (o.direction is ignored: always both ways),
// each as two entries, forward then backward, as traceStreamlines returns them.
std::vector<Streamline> evenlySpacedStreamlines(const VectorGrid& v, const StreamlineOptions& o, const EvenSpacing& e);

}  // namespace vislab::vector
