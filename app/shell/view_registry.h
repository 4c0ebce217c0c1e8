#pragma once
// The views of the main area, one entry each (polyscope's structure registry): how a side makes and renders it.
// Its picture and its programs for the shader watcher come from the view itself (views/view.h: LabView); its
// name (menus, combos, sessions, --view) and the settings it draws with from viewNames() and viewSections()
// (state.h).
#include <memory>
#include <span>

#include "shell/lab_shell.h"

namespace vislab::app {

struct ViewEntry {
  ViewKind kind;
  // A new view for one side (its GL resources made now, in the lab's context).
  std::unique_ptr<LabView> (*make)(Lab& lab);
  // Renders side `side` at w x h; `in` is the mouse (A only: the camera is shared, B copies A's).
  void (*render)(Lab& lab, Side side, const ViewInput& in, int w, int h, float dt);
};

// Every view, in ViewKind's order.
std::span<const ViewEntry> viewRegistry();
const ViewEntry& viewEntry(ViewKind kind);
// Throws vislab::Error when the registry and viewNames() disagree (a view without an entry, or out of order);
// checked at start.
void checkViewRegistry();

}  // namespace vislab::app
