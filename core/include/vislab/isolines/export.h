#pragma once
#include <string>
#include <vector>

#include "vislab/isolines/marching_squares.h"

namespace vislab::isolines {

// The segments of one isovalue.
struct Level {
  float value;                    // rho
  std::vector<Segment> segments;  // x = column, y = row
};

// {"isolines": [{"value": v, "segments": [[x0, y0, x1, y1], ...]}]} (docs/conventions.md#isolines-files).
std::string toJson(const std::vector<Level>& levels);
// An SVG of the stitched lines over a width x height grid (y up in the data, so y is flipped), one
// <path> per level coloured by `colors` (one "#rrggbb" per level; grey when empty).
std::string toSvg(const std::vector<Level>& levels, int width, int height, const std::vector<std::string>& colors = {});

}  // namespace vislab::isolines
