#pragma once
#include <vector>

#include "vislab/color/color_mapping.h"

namespace vislab::app {

// A horizontal colour bar legend with nice tick values under it, width x height pixels, at the cursor.
void colormapBar(const std::vector<color::Rgb>& table, const color::ColorMapping& m, float width, float height);

}  // namespace vislab::app
