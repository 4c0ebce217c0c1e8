#include <imgui.h>

#include "panels/panels.h"
#include "vislab/render/settings_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

void drawCompositingPanel(render::RenderSettings& g, const VolumeInfo& info) {
  auto row = [&](const char* name) { return fieldWidget(render::renderField(name), g); };
  row("mode");
  row("step");
  row("jitter");
  if (g.mode == render::Mode::Iso) {
    // The iso value's slider spans the loaded volume's range (the table's is unbounded).
    ImGui::SliderFloat(render::renderField("isoValue").label, &g.isoValue, info.minValue, info.maxValue);
    helpMarker(render::renderField("isoValue").help);
    row("isoColor");
    row("bisection");
    if (g.bisection) row("bisectionSteps");
  }
  if (g.mode == render::Mode::Mida) row("midaGamma");
  row("opacityCorrection");
  row("earlyTermination");
  row("emptySpaceSkipping");
  row("background");
  const bool illustrated = g.boundaryK > 0.0f || g.silhouetteK > 0.0f || g.depthCueK > 0.0f;
  if (illustrated) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if ((g.mode == render::Mode::Composite || g.mode == render::Mode::Tf2d) &&
      ImGui::TreeNode("Illustration (Rheingans and Ebert 2001)")) {
    for (const char* name : {"boundaryK", "boundaryExp", "silhouetteK", "silhouetteExp", "depthCueK", "depthCueExp"})
      row(name);
    ImGui::TreePop();
  }
  howItWorks(helpText("Compositing"));
}

}  // namespace vislab::app
