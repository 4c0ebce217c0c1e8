#include <imgui.h>

#include "panels/help.h"
#include "panels/panels.h"
#include "view_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

CompareRequests drawComparePanel(CompareSettings& c, const std::vector<std::string>& differences) {
  CompareRequests r;
  bool on = c.enabled;
  if (ImGui::Checkbox("compare A / B", &on)) {
    c.enabled = on;
    r.start = on;
  }
  helpMarker("Turning it on copies the current settings into B. The camera, the simulation and the time stay shared.");
  if (!c.enabled) {
    howItWorks(helpText("Compare"));
    return r;
  }
  auto row = [&](const char* name) { return fieldWidget(*fields::find(compareFields(), name), c); };
  row("layout");
  if (c.layout == CompareLayout::Wipe) row("wipe");
  if (c.layout == CompareLayout::Difference) row("gain");
  int side = c.editB ? 1 : 0;
  ImGui::TextUnformatted("panels edit:");
  ImGui::SameLine();
  ImGui::RadioButton("A", &side, 0);
  ImGui::SameLine();
  ImGui::RadioButton("B", &side, 1);
  c.editB = side == 1;
  ImGui::SameLine();
  if (ImGui::SmallButton("A -> B")) r.copyAToB = true;
  ImGui::SameLine();
  if (ImGui::SmallButton("swap")) r.swap = true;
  if (differences.empty()) {
    ImGui::TextDisabled("A and B are the same: edit B to compare");
  } else {
    ImGui::TextDisabled("A | B differ in:");
    for (const auto& d : differences) ImGui::BulletText("%s", d.c_str());
  }
  howItWorks(helpText("Compare"));
  return r;
}

}  // namespace vislab::app
