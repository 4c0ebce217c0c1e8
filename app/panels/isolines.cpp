#include <imgui.h>
#include <imgui_stdlib.h>

#include "panels/panels.h"

namespace vislab::app {

IsolineRequests drawIsolinesPanel(IsolineSettings& s, const IsolineStatus& status) {
  IsolineRequests r;
  ImGui::Checkbox("show isolines", &s.enabled);
  ImGui::SliderInt("number of lines", &s.count, 1, 50);
  helpMarker("n isovalues rho_k = min + k (max - min) / (n - 1); one line gives rho = min.");
  ImGui::Checkbox("use colormap range", &s.useColormapRange);
  // Following the colormap, the range shown is this frame's (frame state); the settings keep the user's own.
  float shown[2] = {status.colormapRange.min, status.colormapRange.max};
  float* range[2] = {s.useColormapRange ? &shown[0] : &s.rangeMin, s.useColormapRange ? &shown[1] : &s.rangeMax};
  ImGui::BeginDisabled(s.useColormapRange);
  ImGui::DragFloatRange2("range", range[0], range[1], 0.01f, -1e6f, 1e6f, "min %.3g", "max %.3g");
  ImGui::EndDisabled();
  if (s.rangeMax < s.rangeMin) s.rangeMax = s.rangeMin;  // min > max cannot be entered
  helpMarker("Cells with a NaN corner give no segment; a constant field gives no line.");
  int interp = s.placement == isolines::Placement::Linear ? 1 : 0;
  if (ImGui::Combo("interpolation", &interp, "none (edge midpoints)\0linear\0"))
    s.placement = interp ? isolines::Placement::Linear : isolines::Placement::Midpoint;
  int dec = s.decider == isolines::Decider::Asymptotic ? 1 : 0;
  if (ImGui::Combo("saddle decider", &dec, "midpoint\0asymptotic\0"))
    s.decider = dec ? isolines::Decider::Asymptotic : isolines::Decider::Midpoint;
  helpMarker(
      "Cases 5 and 10 (opposite corners above rho) are ambiguous. Midpoint: compare the average of the "
      "four corners with rho. Asymptotic: compare the bilinear interpolant's saddle value "
      "(v0 v2 - v1 v3) / (v0 + v2 - v1 - v3).");
  int src = static_cast<int>(s.source);
  if (ImGui::Combo("field", &src, "shown field (after preprocessing)\0density\0velocity magnitude\0force magnitude\0"))
    s.source = static_cast<IsolineSource>(src);
  ImGui::Checkbox("colour by value", &s.colorByValue);
  if (!s.colorByValue) {
    ImGui::SameLine();
    ImGui::ColorEdit3("colour", &s.color.r, ImGuiColorEditFlags_NoInputs);
  }
  ImGui::SliderFloat("line width", &s.lineWidth, 0.5f, 6.0f, "%.1f px");
  ImGui::Checkbox("value labels", &s.labels);
  ImGui::InputText("export to", &s.exportPath);
  helpMarker("A path ending in .svg (stitched lines) or .json (the segments, as `vislab isolines` writes them).");
  ImGui::SameLine();
  if (ImGui::Button("Export")) r.exportFile = true;
  ImGui::Text("%zu segments, %.2f ms", status.segments, status.extractMs);
  howItWorks(helpText("Isolines"));
  return r;
}

}  // namespace vislab::app
