#pragma once
#include "vislab/surface/cube_cell.h"

namespace vislab::app {

// The marching cubes case inspector at the cursor: the cell drawn in an oblique view (corners at or above the value
// filled, the case's triangles at their crossings), its corner values, its case and the triangles' edges.
void cubeCaseView(const surface::CubeCell& c, float iso);

}  // namespace vislab::app
