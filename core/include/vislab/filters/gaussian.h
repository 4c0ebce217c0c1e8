#pragma once
#include "vislab/field/grid2d.h"

namespace vislab::filters {

// 3x3 Gaussian blur with kernel [1 2 1; 2 4 2; 1 2 1] / 16 and periodic (wrap) borders.
field::ScalarGrid gaussianBlur3x3(const field::ScalarGrid& in);

}  // namespace vislab::filters
