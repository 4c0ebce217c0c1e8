#pragma once
#include <vector>

#include "vislab/tf/transfer_function.h"

namespace vislab::app {

// Edits 1D TF control points over a value histogram: x = value in [lo, hi], y = opacity. Click on empty
// space adds a point (colour interpolated), drag moves one, right click deletes it; `selected` is the
// index of the point the colour picker edits. Returns true when the points changed this frame
// (`editEnded` becomes true when a drag or edit finished, for undo snapshots). `visibility` (optional): the
// visibility histogram's bins over [lo, hi], drawn as an orange line scaled to its largest bin.
bool tf1dEditor(std::vector<tf::ControlPoint>& points, int& selected, float lo, float hi,
                const std::vector<double>* histogram, bool logScale, bool& editEnded,
                const std::vector<double>* visibility = nullptr);

// A thin colour bar of a TF over [lo, hi] (opacity as a dark band below), width x height, at the cursor.
void tfThumbnail(const tf::TransferFunction1D& tf, float lo, float hi, float width, float height);

}  // namespace vislab::app
