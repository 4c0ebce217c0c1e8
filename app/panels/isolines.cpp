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
  IsolineSettings shown = s;
  if (s.useColormapRange) shown.rangeMin = status.colormapRange.min, shown.rangeMax = status.colormapRange.max;
  ImGui::BeginDisabled(s.useColormapRange);
  for (const char* name : {"rangeMin", "rangeMax"}) fieldWidget(isolineFields(), name, s.useColormapRange ? shown : s);
  ImGui::EndDisabled();
  if (s.rangeMax < s.rangeMin) s.rangeMax = s.rangeMin;  // min > max cannot be entered
  for (const char* name : {"placement", "decider", "source", "colorByValue"}) row(name);
  if (!s.colorByValue) row("color");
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
