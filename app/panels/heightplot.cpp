#include <imgui.h>

#include "panels/panels.h"

namespace vislab::app {

namespace {
const char* kSources = "shown field (after preprocessing)\0density\0velocity magnitude\0force magnitude\0";
}

void drawHeightplotPanel(HeightplotSettings& h) {
  ImGui::SliderFloat("height scale", &h.heightScale, 0.0f, 2.0f);
  helpMarker("Height of the colormap's clamp range, as a fraction of the plot's width. Default 0.3.");
  int hs = static_cast<int>(h.heightSource), cs = static_cast<int>(h.colorSource);
  if (ImGui::Combo("height from", &hs, kSources)) h.heightSource = static_cast<IsolineSource>(hs);
  if (ImGui::Combo("colour from", &cs, kSources)) h.colorSource = static_cast<IsolineSource>(cs);
  ImGui::Combo("colouring", &h.colorMode, "colormap (clamped)\0gradient |dx| |dy|\0bivariate\0");
  helpMarker(
      "Gradient: |dh/dx| in red, |dh/dy| in green. Bivariate: the gradient magnitude, clamped to [0, 1], "
      "mixes grey (0.3, 0.3, 0.3) at 0 to the colormap colour at 1.");
  if (h.colorMode != 0)
    ImGui::SliderFloat("gradient scale", &h.gradientScale, 0.01f, 100.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
  ImGui::Checkbox("Gouraud shading", &h.shading);
  ImGui::BeginDisabled(!h.shading);
  ImGui::SliderFloat("k_a", &h.material[0], 0.0f, 1.0f);
  ImGui::SliderFloat("k_d", &h.material[1], 0.0f, 1.0f);
  ImGui::SliderFloat("k_s", &h.material[2], 0.0f, 1.0f);
  ImGui::SliderFloat("alpha", &h.material[3], 1.0f, 200.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
  helpMarker(
      "Phong reflection per vertex: k_a + k_d max(N.L, 0) times the colour, plus k_s max(R.V, 0)^alpha. "
      "Defaults (0.5, 0.5, 1.0, 5.0) as in the original framework.");
  ImGui::DragFloat3("light position", h.light, 5.0f);
  helpMarker("In the original framework's units (the plot is 500 wide). Default (300, 300, 200).");
  ImGui::EndDisabled();
  ImGui::Checkbox("wireframe", &h.wireframe);
  ImGui::SameLine();
  if (ImGui::Button("reset rotation")) h.camera = HeightplotSettings{}.camera;
  ImGui::TextDisabled("Left drag rotates, right drag pans, wheel zooms.");
  howItWorks(helpText("Height plot"));
}

}  // namespace vislab::app
