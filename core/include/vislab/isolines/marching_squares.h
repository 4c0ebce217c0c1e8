#pragma once
#include <vector>
#include "vislab/util/fields.h"

#include "vislab/field/grid2d.h"

namespace vislab::isolines {

// Where a segment end point sits on a cell edge.
enum class Placement { Midpoint, Linear };  // edge midpoint ("none" on the CLI) or linear interpolation
// How the saddle cases 5 and 10 are resolved.
enum class Decider { Midpoint, Asymptotic };  // average of the corners, or the bilinear saddle value
// The names ("none", "linear") of Placement and ("midpoint", "asymptotic") of Decider.
const fields::EnumNames& placementNames();
const fields::EnumNames& deciderNames();

// Options of one extraction.
struct Options {
  Placement placement = Placement::Linear;  // end points on the edges
  Decider decider = Decider::Asymptotic;    // saddle resolution
  bool periodic = false;                    // also the cells that wrap around (the smoke grid)
};

// One line segment; x = column, y = row, cell side 1. edgeA/edgeB identify the grid edges the end points
// lie on (shared by the two cells of the edge), which makes stitching exact.
struct Segment {
  float x0, y0, x1, y1;  // end points
  int edgeA, edgeB;      // edge ids of the two end points
};

// Marching-squares case of a cell: b0 | b1 << 1 | b2 << 2 | b3 << 3 with b_k = v_k > rho; corners
// v0 bottom-left (i, j), v1 bottom-right, v2 top-right, v3 top-left (docs/conventions.md#marching-squares).
int caseIndex(float v0, float v1, float v2, float v3, float rho);

// The value at the centre of a cell used to resolve a saddle: the corners' average (midpoint decider)
// or the value at the saddle point of the bilinear interpolant, (v0 v2 - v1 v3) / (v0 + v2 - v1 - v3)
// (asymptotic decider; the average where the denominator is 0).
float saddleValue(float v0, float v1, float v2, float v3, Decider decider);

// All isoline segments at value rho. Cells with a NaN corner give none; a constant field gives none.
std::vector<Segment> marchingSquares(const field::ScalarGrid& g, float rho, const Options& options = {});

// n isovalues over [min, max]: rho_k = min + k (max - min) / (n - 1); n = 1 gives {min}; n <= 0 or
// min > max (or a NaN bound) gives none.
std::vector<float> isolineLevels(int n, float min, float max);

}  // namespace vislab::isolines
