// The panel column: every panel of the panel table (shell/panel_table.h), in its order. The panels edit the side the
// Compare panel chose (A, or B while "edit B" is on) through plain settings.
#include <imgui.h>

#include "settings/session.h"
#include "settings/view_fields.h"
#include "shell/panel_table.h"
#include "widgets/field_widget.h"

namespace vislab::app {

void drawPanels(Lab& lab) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(vp->WorkPos);
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, vp->WorkSize.y));
  ImGui::Begin("Panels", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  // Widgets leave room for their labels and help markers ("injected density (?)", "steps per second (?)"): ImGui's
  // default of two thirds of the column cut them short.
  ImGui::PushItemWidth(-ImGui::GetFontSize() * 12.0f);
  AppState& s = lab.state();
  fieldWidget(appFields(), "view", s);
  for (const PanelRow& e : panelTable()) {
    const std::string name = e.title;
    // Compare chooses the side the panels below edit, so each panel reads it afresh.
    const Side side = editedSide(lab);
    PanelContext c{lab, side, s.side(side), lab.model.frames[static_cast<size_t>(side)]};
    if (name == "Simulation" && side == Side::B) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "editing B");
    // A --trace-pixel run shows the Ray panel alone (its figures).
    ImGui::SetNextItemOpen(lab.opt.tracing ? name == "Ray" : e.openFirst(s), ImGuiCond_Once);
    if (ImGui::CollapsingHeader(e.title)) {
      e.draw(c);
      howItWorks(e.help);
    }
    if (name == "Compare" && s.compare.enabled && !lab.views(Side::B).made()) {  // turned on this frame
      makeSide(lab, Side::B);
      syncFiles(lab, Side::B);
    }
  }
  if (editedSide(lab) == Side::B) shareCameraAndTime(s.b(), s.a());  // a camera or time B's panels changed is shared
  ImGui::PopItemWidth();
  ImGui::End();
}

}  // namespace vislab::app
