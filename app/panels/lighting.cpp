#include <imgui.h>

#include "panels/panels.h"
#include "vislab/render/settings_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

void drawLightingPanel(render::RenderSettings& g, const VolumeInfo& info) {
  auto row = [&](const char* name) { return fieldWidget(render::renderField(name), g); };
  row("shading");
  row("gradientScheme");
  if (g.shading != render::Shading::None) {
    for (const char* name : {"ambient", "diffuse", "specular", "specularPower", "lightAtEye"}) row(name);
    if (!g.lightAtEye) row("lightDirection");
    if (g.shading == render::Shading::Gooch)  // Gooch's tones (Phong and Blinn-Phong use the terms above)
      for (const char* name : {"goochBlue", "goochYellow", "goochAlpha", "goochBeta", "goochEdge"}) row(name);
  }
  const bool aoModes = g.mode != render::Mode::Slicer && g.mode != render::Mode::Mip && g.mode != render::Mode::Average;
  if (aoModes && g.aoStrength > 0.0f) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (aoModes && ImGui::TreeNode("Ambient occlusion")) {
    for (const char* name : {"aoStrength", "aoRadius", "aoSamples"}) row(name);
    if (info.aoComputing) {
      ImGui::ProgressBar(info.aoProgress, ImVec2(-1, 0), "computing occlusion");
    } else if (info.aoDims.x > 0) {
      ImGui::TextDisabled("occlusion grid %d x %d x %d, %.0f ms", info.aoDims.x, info.aoDims.y, info.aoDims.z,
                          info.aoMs);
    }
    ImGui::TreePop();
  }
}

}  // namespace vislab::app
