#include <imgui.h>

#include "panels/panels.h"
#include "settings/view_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

void drawHeightplotPanel(HeightplotSettings& h) {
  auto row = [&](const char* name) { return fieldWidget(heightplotFields(), name, h); };
  for (const char* name : {"heightScale", "heightSource", "colorSource", "colorMode"}) row(name);
  if (h.colorMode != 0) row("gradientScale");
  row("shading");
  ImGui::BeginDisabled(!h.shading);
  for (const char* name : {"ambient", "diffuse", "specular", "specularPower"}) row(name);
  for (const char* name : {"lightX", "lightY", "lightZ"}) row(name);
  ImGui::EndDisabled();
  row("wireframe");
  ImGui::SameLine();
  if (ImGui::Button("reset rotation")) h.camera = HeightplotSettings{}.camera;
  ImGui::TextDisabled("Left drag rotates, right drag pans, wheel zooms.");
}

}  // namespace vislab::app
