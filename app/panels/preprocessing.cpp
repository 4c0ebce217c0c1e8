#include <imgui.h>

#include "panels/panels.h"

namespace vislab::app {

void drawPreprocessingPanel(filters::PreprocessOptions& p) {
  ImGui::Checkbox("quantization", &p.quantize);
  helpMarker(
      "Map the field to integers 0..255, keep the top n bits: q = floor(u / 2^(8-n)). The colormap range becomes [0, "
      "2^n - 1].");
  ImGui::BeginDisabled(!p.quantize);
  const int choices[] = {1, 2, 4, 8};
  const char* labels[] = {"1 bit", "2 bits", "4 bits", "8 bits"};
  int idx = p.bits == 1 ? 0 : p.bits == 2 ? 1 : p.bits == 4 ? 2 : 3;
  if (ImGui::Combo("bits", &idx, labels, 4)) p.bits = choices[idx];
  ImGui::EndDisabled();
  ImGui::Checkbox("Gaussian blur (3x3)", &p.blur);
  helpMarker("Kernel [1 2 1; 2 4 2; 1 2 1] / 16, wrapping at the borders. Try it after 1-bit quantization.");
  ImGui::Checkbox("Sobel gradients", &p.gradients);
  ImGui::BeginDisabled(!p.gradients);
  const char* parts[] = {"x (gx)", "y (gy)", "magnitude", "direction (radians)"};
  int part = static_cast<int>(p.gradientPart);
  if (ImGui::Combo("show", &part, parts, 4)) p.gradientPart = static_cast<filters::GradientPart>(part);
  ImGui::EndDisabled();
}

}  // namespace vislab::app
