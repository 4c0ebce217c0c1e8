// Streamlines panel: streamlines, pathlines and streaklines of the smoke's velocity.
#include <imgui.h>

#include "model/field_frame.h"
#include "panels/panels.h"
#include "settings/view_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

void drawStreamlinesPanel(VectorSettings& s, const FieldFrame& frame) {
  auto row = [&](const char* name) { return fieldWidget(vectorFields(), name, s); };
  row("streamlines");
  if (s.streamlines) {
    row("seeding");
    if (s.seeding == SeedMode::Even) {
      row("separation");
    } else if (s.seeding == SeedMode::Rake) {
      for (const char* r : {"rakeX0", "rakeY0", "rakeX1", "rakeY1", "rakeSeeds", "bothDirections"}) row(r);
      ImGui::TextDisabled("Shift+drag on the 2D view draws the rake");
    } else if (s.seeding == SeedMode::Points) {
      ImGui::TextDisabled("Shift+click on the 2D view adds a seed (%zu)", s.seedPoints.size());
      if (ImGui::Button("clear seeds")) s.seedPoints.clear();
      row("bothDirections");
    } else {
      row("seedsX");
      row("seedsY");
      row("bothDirections");
    }
    row("integrator");
    row("step");
    row("maxSteps");
    row("lineWidth");
    row("speedColor");
    if (s.lineWidth > 1.0f) row("speedWidth");
    size_t points = 0;
    for (const auto& l : frame.streamlines) points += l.points.size();
    ImGui::TextDisabled("%zu lines, %zu points this frame", frame.streamlines.size(), points);
  }
  row("particles");
  if (s.particles != vector::ParticleMode::Off) {
    if (!s.streamlines) {  // the seed grid is the streamlines'
      row("seedsX");
      row("seedsY");
    }
    row("trail");
    if (s.particles == vector::ParticleMode::Pathlines) row("lifetime");
    if (s.particles == vector::ParticleMode::Streaklines) row("streakGap");
    ImGui::TextDisabled("%zu particles' trails, %ld steps", frame.particles.trails().size(), frame.particles.steps());
  }
  if (s.streamlines) ImGui::TextDisabled("largest speed %.4g cells per time unit", frame.maxSpeed);
}

}  // namespace vislab::app
