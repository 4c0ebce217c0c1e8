#pragma once
#include "vislab/field/grid2d.h"
#include "vislab/util/fields.h"

namespace vislab::filters {

// What of the Sobel gradient a filter returns.
enum class GradientPart { X, Y, Magnitude, Direction };
// The names ("x", "y", "magnitude", "direction") of GradientPart.
const fields::EnumNames& gradientPartNames();

// Sobel gradients with the course kernels Kx = [1 0 -1; 2 0 -2; 1 0 -1], Ky = [1 2 1; 0 0 0; -1 -2 -1]
// applied as convolutions, periodic borders. Signs: gx > 0 where the field grows with x (column),
// gy > 0 where it grows with y (row). Magnitude sqrt(gx^2 + gy^2), direction atan2(gy, gx) radians.
struct SobelResult {
  field::ScalarGrid gx;  // derivative along x (columns), unnormalised (8x the unit slope)
  field::ScalarGrid gy;  // derivative along y (rows)
};
SobelResult sobel(const field::ScalarGrid& in);

// One part of the Sobel gradient; Magnitude is computed in one fused pass.
field::ScalarGrid sobelPart(const field::ScalarGrid& in, GradientPart part);

}  // namespace vislab::filters
