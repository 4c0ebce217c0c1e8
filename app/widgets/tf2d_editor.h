#pragma once
#include <vector>

#include "vislab/tf/transfer_function_2d.h"

namespace vislab::app {

// Edits 2D TF widgets over the value x gradient-magnitude histogram (a texture, log counts): x = value
// in [lo, hi], y = gradient magnitude in [0, maxGradient] (0 at the bottom). Triangles: drag the apex to
// move the intensity, a top corner to change the radius; rectangles: drag the centre or a side.
// `selected` is the widget the colour picker edits. Returns true when widgets changed.
bool tf2dEditor(std::vector<tf::Widget2D>& widgets, int& selected, float lo, float hi, float maxGradient,
                void* histogramTexture);

}  // namespace vislab::app
