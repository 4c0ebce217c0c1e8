#include <imgui.h>

#include "panels/panels.h"
#include "settings/view_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

SimulationRequests drawSimulationPanel(SimulationSettings& s, const SimulationStatus& status) {
  SimulationRequests r;
  if (ImGui::Button(s.running ? "Pause" : "Play")) s.running = !s.running;
  ImGui::SameLine();
  ImGui::BeginDisabled(s.running);
  if (ImGui::Button("Step")) r.singleStep = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Reset")) r.reset = true;
  auto param = [&](const char* name) { return fieldWidget(smokeParamsFields(), name, s.params); };
  if (param("dim")) s.params.dim = smoke::sanitizeDim(s.params.dim);
  for (const char* name : {"timeStep", "viscosity", "injectedDensity"}) param(name);
  for (const char* name : {"autoStir", "stepsPerSecond", "field"}) fieldWidget(simulationFields(), name, s);
  ImGui::Text("%ld steps, %.0f steps/s, %.0f frames/s", status.steps, status.stepsPerSecond, status.framesPerSecond);
  ImGui::TextDisabled("Drag the mouse over the field to stir it.");
  return r;
}

}  // namespace vislab::app
