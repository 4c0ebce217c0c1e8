#pragma once
// A 2D vector field on the smoke's grid and what the views derive from it: (vx, vy) per cell, row-major
// [y][x] as Grid2D, cell centres at integer positions (x along columns, y along rows, as the isolines use).
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/field/grid2d.h"

namespace vislab::vector {

using VectorGrid = field::Grid2D<glm::vec2>;

// Bilinear sample at position p. periodic: the grid wraps (the simulation's domain); otherwise p is clamped
// to [0, width - 1] x [0, height - 1].
glm::vec2 sampleBilinear(const VectorGrid& v, glm::vec2 p, bool periodic);
glm::dvec2 sampleBilinear(const VectorGrid& v, glm::dvec2 p, bool periodic);  // in double (the integrators)
// The same for a derived scalar (magnitude, vorticity...), to colour what sits between cell centres.
float sampleBilinear(const field::ScalarGrid& g, glm::vec2 p, bool periodic);
// Whether p lies in the sampled domain [0, width - 1] x [0, height - 1] (always, when periodic).
bool insideDomain(const VectorGrid& v, glm::dvec2 p, bool periodic);

// Derived scalars, by central differences over one cell on the periodic grid.
field::ScalarGrid magnitude(const VectorGrid& v);
field::ScalarGrid vorticity(const VectorGrid& v);   // curl: dvy/dx - dvx/dy
field::ScalarGrid divergence(const VectorGrid& v);  // dvx/dx + dvy/dy
field::ScalarGrid angle(const VectorGrid& v);       // atan2(vy, vx), radians

// The field of a (H, W, 2) float array, (vx, vy) per cell; throws vislab::Error(name, ...) for other shapes.
VectorGrid fromArray(const std::vector<size_t>& shape, const std::vector<float>& data, const std::string& name);

}  // namespace vislab::vector
