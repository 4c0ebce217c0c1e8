#pragma once
// Fixed-step streamlines (Euler, RK2, RK4) traced eight at a time in float with AVX2: for drawing, where a line
// within 1e-3 cells of the double one (traceStreamline) is the same line on screen and the lab retraces a thousand
// of them every frame. Internal to the vector module (streamlines.cpp chooses it).
#include <cstddef>
#include <vector>

#include "vislab/vector/streamlines.h"

namespace vislab::vector::detail {

// Whether this processor runs the lanes (AVX2).
bool floatLanesAvailable();
// Each cell's four corners (i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1) as eight floats (vx, vy each), the
// neighbours wrapped or clamped: a bilinear sample reads one row instead of gathering four cells.
std::vector<float> cellCorners(const VectorGrid& v, bool periodic);
// Traces out[first, last) (each entry's seed and direction set) as traceStreamline would, in float; corners:
// cellCorners(v, o.periodic), or empty to gather from v.
void traceFloatLanes(const VectorGrid& v, const std::vector<float>& corners, const StreamlineOptions& o,
                     std::vector<Streamline>& out, size_t first, size_t last);

}  // namespace vislab::vector::detail
