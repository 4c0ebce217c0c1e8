#include <imgui.h>
#include <imgui_stdlib.h>

#include "panels/panels.h"
#include "settings/view_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

IsolineRequests drawIsolinesPanel(IsolineSettings& s, const IsolineStatus& status) {
  IsolineRequests r;
  auto row = [&](const char* name) { return fieldWidget(isolineFields(), name, s); };
  for (const char* name : {"enabled", "count", "useColormapRange"}) row(name);
  // Following the colormap, the range shown is this frame's (frame state); the settings keep the user's own.
  float shown[2] = {status.colormapRange.min, status.colormapRange.max};
  float* range[2] = {s.useColormapRange ? &shown[0] : &s.rangeMin, s.useColormapRange ? &shown[1] : &s.rangeMax};
  ImGui::BeginDisabled(s.useColormapRange);
  ImGui::DragFloatRange2("range", range[0], range[1], 0.01f, -1e6f, 1e6f, "min %.3g", "max %.3g");
  ImGui::EndDisabled();
  if (s.rangeMax < s.rangeMin) s.rangeMax = s.rangeMin;  // min > max cannot be entered
  helpMarker("Cells with a NaN corner give no segment; a constant field gives no line.");
  for (const char* name : {"placement", "decider", "source", "colorByValue"}) row(name);
  if (!s.colorByValue) {
    ImGui::SameLine();
    ImGui::ColorEdit3("colour", &s.color.r, ImGuiColorEditFlags_NoInputs);
  }
  for (const char* name : {"lineWidth", "labels"}) row(name);
  // The button on the field's line: the field is shortened by the button's width so both stay inside the panel.
  ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - ImGui::CalcTextSize("Export").x -
                          2.0f * ImGui::GetStyle().FramePadding.x - ImGui::GetStyle().ItemSpacing.x);
  if (ImGui::Button("Export")) r.exportFile = true;
  ImGui::SameLine();
  ImGui::InputText("export to", &s.exportPath);
  helpMarker("A path ending in .svg (stitched lines) or .json (the segments, as `vislab isolines` writes them).");
  ImGui::Text("%zu segments, %.2f ms", status.segments, status.extractMs);
  return r;
}

}  // namespace vislab::app
