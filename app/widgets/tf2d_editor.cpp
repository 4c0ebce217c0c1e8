#include "widgets/tf2d_editor.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace vislab::app {

bool tf2dEditor(std::vector<tf::Widget2D>& ws, int& selected, float lo, float hi, float maxG, void* tex) {
  const float w = std::max(100.0f, ImGui::GetContentRegionAvail().x), h = 160.0f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos(), p1(p0.x + w, p0.y + h);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, p1, IM_COL32(20, 20, 24, 255));
  if (tex) dl->AddImage(reinterpret_cast<ImTextureID>(tex), p0, p1);
  const float span = hi > lo ? hi - lo : 1.0f;
  auto sx = [&](float v) { return p0.x + (v - lo) / span * w; };
  auto sy = [&](float g) { return p1.y - (maxG > 0 ? g / maxG : 0.0f) * h; };
  ImGui::InvisibleButton("tf2d", ImVec2(w, h));
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  const ImVec2 m = ImGui::GetIO().MousePos;
  const float mv = lo + std::clamp((m.x - p0.x) / w, 0.0f, 1.0f) * span;
  ImGuiStorage* store = ImGui::GetStateStorage();
  const ImGuiID dragId = ImGui::GetID("tf2d-drag"), partId = ImGui::GetID("tf2d-part");
  int drag = store->GetInt(dragId, -1), part = store->GetInt(partId, 0);  // part: 0 apex/centre, 1 corner/side
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    drag = -1;
    for (int i = 0; i < static_cast<int>(ws.size()); ++i) {
      const auto& x = ws[i];
      const float ax = sx(x.intensity), cx = sx(x.intensity + x.radius);
      const float ay =
          x.shape == tf::WidgetShape::Triangle ? p1.y : 0.5f * (sy(x.gradientLo * maxG) + sy(x.gradientHi * maxG));
      const float cy = x.shape == tf::WidgetShape::Triangle ? p0.y : ay;
      if (std::hypot(m.x - cx, m.y - cy) < 8)
        drag = i, part = 1;
      else if (std::hypot(m.x - ax, m.y - ay) < 10)
        drag = i, part = 0;
    }
    if (drag >= 0) selected = drag;
  }
  bool changed = false;
  if (active && drag >= 0 && drag < static_cast<int>(ws.size()) &&
      ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
    auto& x = ws[drag];
    if (part == 0)
      x.intensity = mv;
    else
      x.radius = std::max(0.0f, std::fabs(mv - x.intensity));
    changed = true;
  }
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) drag = -1;
  store->SetInt(dragId, drag);
  store->SetInt(partId, part);
  dl->PushClipRect(p0, p1, true);
  for (int i = 0; i < static_cast<int>(ws.size()); ++i) {
    const auto& x = ws[i];
    const ImU32 fill =
        ImGui::ColorConvertFloat4ToU32(ImVec4(x.color.x, x.color.y, x.color.z, 0.25f + 0.5f * x.color.w));
    const ImU32 edge = i == selected ? IM_COL32(255, 200, 0, 255) : IM_COL32(240, 240, 240, 255);
    if (x.shape == tf::WidgetShape::Triangle) {
      const ImVec2 apex(sx(x.intensity), p1.y), l(sx(x.intensity - x.radius), p0.y),
          r(sx(x.intensity + x.radius), p0.y);
      dl->AddTriangleFilled(apex, r, l, fill);
      dl->AddTriangle(apex, r, l, edge, 1.5f);
      dl->AddCircleFilled(r, 4.0f, edge);
    } else {
      const ImVec2 a(sx(x.intensity - x.radius), sy(x.gradientHi * maxG)),
          b(sx(x.intensity + x.radius), sy(x.gradientLo * maxG));
      dl->AddRectFilled(a, b, fill);
      dl->AddRect(a, b, edge, 0, 0, 1.5f);
      dl->AddCircleFilled(ImVec2(b.x, 0.5f * (a.y + b.y)), 4.0f, edge);
    }
  }
  dl->PopClipRect();
  if (hovered) {
    const float g = std::clamp((p1.y - m.y) / h, 0.0f, 1.0f) * maxG;
    ImGui::SetTooltip("value %.4g, gradient magnitude %.4g\ndrag the apex: intensity, the corner: radius", mv, g);
  }
  return changed;
}

}  // namespace vislab::app
