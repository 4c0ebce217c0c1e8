#include <imgui.h>

#include <algorithm>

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

SimulationRequests drawReplayPanel(SimulationSettings& s, TimelineSettings& t, const SimulationStatus& status,
                                   const TimelineStatus& timeline) {
  ImGui::TextWrapped("Replaying %s: frame %d of %d (step %ld)", s.replay.c_str(), s.replayFrame + 1,
                     status.replayFrames, status.steps);
  if (ImGui::Button("Live")) s.replay.clear();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Back to the live simulation, which goes on from this frame.");
  drawTimelineStrip(t, s.replayFrame, timeline);  // the Timeline's own strip: one playhead, one rate
  drawRows(timelineFields(), t, {"framesPerSecond", "mode"});
  fieldWidget(simulationFields(), "field", s);
  ImGui::TextDisabled("The 2D views, isolines, vectors and particles read the recorded fields.");
  return {};
}

}  // namespace vislab::app
