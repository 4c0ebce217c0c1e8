#include <imgui.h>

#include <string_view>

#include "panels/panels.h"
#include "vislab/render/render_modes.h"
#include "vislab/render/settings_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

void drawCompositingPanel(render::RenderSettings& g, const VolumeInfo& info) {
  auto row = [&](const char* name) { return fieldWidget(render::renderField(name), g); };
  row("mode");
  row("step");
  row("jitter");
  // What the chosen mode reads beyond the common settings (its row of the mode table).
  for (const char* name : render::modeRow(g.mode).settings) {
    if (std::string_view(name) == "isoValue") {
      // The iso value's slider spans the loaded volume's range (the table's is unbounded).
      ImGui::SliderFloat(render::renderField(name).label, &g.isoValue, info.minValue, info.maxValue);
      helpMarker(render::renderField(name).help);
    } else if (std::string_view(name) != "bisectionSteps" || g.bisection) {
      row(name);
    }
  }
  row("opacityCorrection");
  row("earlyTermination");
  row("emptySpaceSkipping");
  row("background");
  const bool illustrated = g.boundaryK > 0.0f || g.silhouetteK > 0.0f || g.depthCueK > 0.0f;
  if (illustrated) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (render::modeRow(g.mode).illustrated && ImGui::TreeNode("Illustration (Rheingans and Ebert 2001)")) {
    for (const char* name : {"boundaryK", "boundaryExp", "silhouetteK", "silhouetteExp", "depthCueK", "depthCueExp"})
      row(name);
    ImGui::TreePop();
  }
}

}  // namespace vislab::app
