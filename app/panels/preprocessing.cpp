#include <imgui.h>

#include "panels/panels.h"
#include "settings/view_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

void drawPreprocessingPanel(filters::PreprocessOptions& p) {
  const auto table = preprocessingFields();
  fieldWidget(table, "quantize", p);
  ImGui::BeginDisabled(!p.quantize);
  {
    // 1, 2, 4 or 8 bits: a choice of four, not a slider over 1..8 (the row's label and help).
    const fields::Field<filters::PreprocessOptions>& f = fields::row(table, "bits");
    const int choices[] = {1, 2, 4, 8};
    const char* labels[] = {"1 bit", "2 bits", "4 bits", "8 bits"};
    int idx = p.bits == 1 ? 0 : p.bits == 2 ? 1 : p.bits == 4 ? 2 : 3;
    if (ImGui::Combo(f.label, &idx, labels, 4)) p.bits = choices[idx];
    helpMarker(f.help);
  }
  ImGui::EndDisabled();
  fieldWidget(table, "blur", p);
  fieldWidget(table, "gradients", p);
  ImGui::BeginDisabled(!p.gradients);
  fieldWidget(table, "gradientPart", p);
  ImGui::EndDisabled();
}

}  // namespace vislab::app
