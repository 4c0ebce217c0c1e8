#pragma once
// Polyline simplification (Douglas and Peucker 1973): the fewest of a polyline's points such that no dropped
// point lies farther than tolerance from the chord that replaces it. Drawing thousands of streamlines under
// software OpenGL costs per segment; at a tolerance under a pixel the picture does not change.
#include <vector>

#include <glm/glm.hpp>

namespace vislab::util {

// The kept points of `points`, in order (the ends always); tolerance in the points' units.
std::vector<glm::vec2> simplifyPolyline(const std::vector<glm::vec2>& points, float tolerance);

}  // namespace vislab::util
