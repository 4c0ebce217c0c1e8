#pragma once
// The panels of the column (panel_table.cpp): its title, its "How it works" text, whether it starts open and what it
// draws, one row each in the column's order. A new panel is one row there and its draw function in app/panels/.
#include <span>

#include "shell/lab_shell.h"

namespace vislab::app {

// What a panel draws with: the lab, and the settings of the side being edited.
struct PanelContext {
  Lab& lab;
  Side side;
  ViewSettings& vs;
  FieldFrame& frame;
};

struct PanelRow {
  const char* title;
  const char* help;                      // "How it works", drawn at the panel's end
  bool (*openFirst)(const AppState& s);  // open when the lab starts in this state
  void (*draw)(PanelContext& c);
};

std::span<const PanelRow> panelTable();

// The series the shown view plays (the Timeline panel's and the strip under the view): its frames and times, the
// setting of the frame shown, and the volume view's settings (null for a 2D recording).
struct ViewTimeline {
  TimelineStatus status;
  int* frame;
  RaycasterSettings* raycaster;
};
ViewTimeline viewTimeline(Lab& lab, Side side);
// Throws vislab::Error when two rows share a title or a row's help says too little (checked when the lab starts).
void checkPanelTable();

}  // namespace vislab::app
