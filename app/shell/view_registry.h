#pragma once
// The views of the main area, one entry each (polyscope's structure registry): how a side renders it and
// which picture it shows. Names, menus and combos come from viewNames() (state.h); the settings a view
// reads, for the A/B difference list, from viewSections() (state.h).
#include <span>

#include "shell/lab_shell.h"

namespace vislab::app {

struct ViewEntry {
  ViewKind kind;
  // Renders side `side` at w x h; `in` is the mouse (A only: the camera is shared, B copies A's).
  void (*render)(Lab& lab, Side side, const ViewInput& in, int w, int h, float dt);
  // The side's last picture of this view.
  SidePicture (*picture)(const SideViews& v);
};

// Every view, in ViewKind's order.
std::span<const ViewEntry> viewRegistry();
const ViewEntry& viewEntry(ViewKind kind);

}  // namespace vislab::app
