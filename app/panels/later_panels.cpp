#include <imgui.h>

#include "panels/panels.h"

namespace vislab::app {

// Frames for the panels whose tasks have their own issues; each grows in place when its issue lands.

void drawRaycasterPanel(RaycasterSettings& s) {
  ImGui::TextWrapped("volume: %s", s.volume.c_str());
  ImGui::TextDisabled("The CPU ray caster arrives with its issue (#7).");
}

void drawTransferFunctionPanel(RaycasterSettings&) { ImGui::TextDisabled("The 1D transfer function editor arrives with #7."); }

void drawTf2dPanel(RaycasterSettings&) { ImGui::TextDisabled("The 2D (Kniss triangle) editor arrives with #7."); }

}  // namespace vislab::app
