#include <imgui.h>

#include "panels/panels.h"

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
  int dim = s.params.dim;
  if (ImGui::SliderInt("grid size", &dim, 16, 512)) s.params.dim = smoke::sanitizeDim(dim);
  helpMarker("n x n cells (even, 16..512); changing it restarts the simulation. Default 64.");
  ImGui::SliderFloat("time step", &s.params.timeStep, 0.01f, 2.0f, "%.3f");
  helpMarker("dt of one step. Default 0.4 (the original Smoke framework).");
  ImGui::SliderFloat("viscosity", &s.params.viscosity, 0.0f, 0.1f, "%.5f", ImGuiSliderFlags_Logarithmic);
  helpMarker("Kinematic viscosity: velocity decays by exp(-k^2 dt visc) per step. Default 0.001.");
  ImGui::SliderFloat("injected density", &s.params.injectedDensity, 0.1f, 100.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
  helpMarker("Density set at the cell under the mouse while dragging. Default 10.");
  ImGui::Checkbox("demo stirring", &s.autoStir);
  helpMarker("A source circling the centre stirs the fluid until you drag the mouse over the field.");
  ImGui::SliderFloat("steps per second", &s.stepsPerSecond, 1.0f, 240.0f, "%.0f");
  const char* fields[] = {"density", "velocity magnitude", "force magnitude", "divergence"};
  int f = static_cast<int>(s.field);
  if (ImGui::Combo("field shown", &f, fields, 4)) s.field = static_cast<smoke::SmokeField>(f);
  ImGui::Text("%ld steps, %.0f steps/s, %.0f frames/s", status.steps, status.stepsPerSecond, status.framesPerSecond);
  ImGui::TextDisabled("Drag the mouse over the field to stir it.");
  howItWorks(helpText("Simulation"));
  return r;
}

}  // namespace vislab::app
