#include "widgets/tf1d_editor.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace vislab::app {

namespace {
ImU32 rgba(const glm::vec4& c, float a = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x, c.y, c.z, a));
}

// Histogram bars (log or linear counts) behind the editor at p0, w x h.
void drawHistogramBars(ImDrawList* dl, const std::vector<double>& hist, bool logScale, ImVec2 p0, float w, float h) {
  double mx = 0;
  for (double c : hist) mx = std::max(mx, logScale ? std::log1p(c) : c);
  const float bw = w / static_cast<float>(hist.size());
  for (size_t i = 0; i < hist.size(); ++i) {
    const double c = logScale ? std::log1p(hist[i]) : hist[i];
    const float bh = mx > 0 ? static_cast<float>(c / mx) * h : 0.0f;
    dl->AddRectFilled(ImVec2(p0.x + i * bw, p0.y + h - bh), ImVec2(p0.x + (i + 1) * bw, p0.y + h),
                      IM_COL32(90, 90, 100, 255));
  }
}

// The opacity curve and its points, coloured (the selected one ringed).
template <typename ToScreen>
void drawCurve(ImDrawList* dl, const std::vector<tf::ControlPoint>& pts, int selected, ToScreen toScreen) {
  for (size_t i = 1; i < pts.size(); ++i)
    dl->AddLine(toScreen(pts[i - 1].value, pts[i - 1].rgba.w), toScreen(pts[i].value, pts[i].rgba.w),
                IM_COL32(230, 230, 230, 255), 1.5f);
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    const ImVec2 q = toScreen(pts[i].value, pts[i].rgba.w);
    dl->AddCircleFilled(q, 5.0f, rgba(pts[i].rgba));
    dl->AddCircle(q, 5.0f, i == selected ? IM_COL32(255, 200, 0, 255) : IM_COL32(255, 255, 255, 255), 0,
                  i == selected ? 2.5f : 1.0f);
  }
}
// The visibility histogram as a line over the editor, its largest bin at 90% of the height.
void drawVisibility(ImDrawList* dl, const std::vector<double>& bins, ImVec2 p0, float w, float h) {
  const double most = *std::max_element(bins.begin(), bins.end());
  if (!(most > 0.0)) return;
  std::vector<ImVec2> pts(bins.size());
  for (size_t b = 0; b < bins.size(); ++b)
    pts[b] = ImVec2(p0.x + (static_cast<float>(b) + 0.5f) / static_cast<float>(bins.size()) * w,
                    p0.y + h - 0.9f * h * static_cast<float>(bins[b] / most));
  dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(255, 150, 40, 230), ImDrawFlags_None, 1.5f);
}
}  // namespace

bool tf1dEditor(std::vector<tf::ControlPoint>& pts, int& selected, float lo, float hi, const std::vector<double>* hist,
                bool logScale, bool& editEnded, const std::vector<double>* visibility) {
  editEnded = false;
  const float w = std::max(100.0f, ImGui::GetContentRegionAvail().x), h = 140.0f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos(), p1(p0.x + w, p0.y + h);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, p1, IM_COL32(30, 30, 34, 255));
  const float span = hi > lo ? hi - lo : 1.0f;
  auto toScreen = [&](float v, float a) { return ImVec2(p0.x + (v - lo) / span * w, p1.y - a * h); };
  if (hist && !hist->empty()) drawHistogramBars(dl, *hist, logScale, p0, w, h);
  if (visibility && !visibility->empty()) drawVisibility(dl, *visibility, p0, w, h);
  ImGui::InvisibleButton("tf1d", ImVec2(w, h), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  const ImVec2 m = ImGui::GetIO().MousePos;
  const float mv = lo + std::clamp((m.x - p0.x) / w, 0.0f, 1.0f) * span, ma = std::clamp((p1.y - m.y) / h, 0.0f, 1.0f);
  // The point under the cursor (within 6 px).
  int hot = -1;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    const ImVec2 q = toScreen(pts[i].value, pts[i].rgba.w);
    if (std::fabs(q.x - m.x) < 6 && std::fabs(q.y - m.y) < 6) hot = i;
  }
  bool changed = false;
  // The dragged point lives in ImGui's per-window storage (UI state, not a global of ours).
  ImGuiStorage* store = ImGui::GetStateStorage();
  const ImGuiID dragId = ImGui::GetID("tf1d-dragging");
  int dragging = store->GetInt(dragId, -1);
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    if (hot >= 0) {
      dragging = selected = hot;
    } else {
      const tf::TransferFunction1D t(pts);
      glm::vec4 c = t.evaluate(mv);
      c.w = ma;
      pts.push_back({mv, c});
      std::stable_sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
      for (int i = 0; i < static_cast<int>(pts.size()); ++i)
        if (pts[i].value == mv && pts[i].rgba.w == ma) dragging = selected = i;
      changed = true;
    }
  }
  if (active && dragging >= 0 && dragging < static_cast<int>(pts.size()) &&
      ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
    // Keep the order: a point cannot pass its neighbours.
    const float left = dragging > 0 ? pts[dragging - 1].value : lo,
                right = dragging + 1 < static_cast<int>(pts.size()) ? pts[dragging + 1].value : hi;
    pts[dragging].value = std::clamp(mv, left, right);
    pts[dragging].rgba.w = ma;
    changed = true;
  }
  if (dragging >= 0 && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    dragging = -1;
    editEnded = true;
  }
  store->SetInt(dragId, dragging);
  if (hovered && hot >= 0 && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && pts.size() > 1) {
    pts.erase(pts.begin() + hot);
    selected = -1;
    changed = editEnded = true;
  }
  drawCurve(dl, pts, selected, toScreen);
  if (hovered) ImGui::SetTooltip("value %.4g, opacity %.3f\nclick: add / drag: move / right click: delete", mv, ma);
  return changed;
}

void tfThumbnail(const tf::TransferFunction1D& t, float lo, float hi, float width, float height) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const int n = std::max(2, static_cast<int>(width));
  for (int i = 0; i < n; ++i) {
    const glm::vec4 c = t.evaluate(lo + (hi - lo) * (i + 0.5f) / n);
    dl->AddRectFilled(ImVec2(p.x + i, p.y), ImVec2(p.x + i + 1, p.y + height * 0.7f), rgba(c));
    const float a = std::sqrt(std::clamp(c.w, 0.0f, 1.0f));
    dl->AddRectFilled(ImVec2(p.x + i, p.y + height * 0.7f), ImVec2(p.x + i + 1, p.y + height),
                      ImGui::ColorConvertFloat4ToU32(ImVec4(a, a, a, 1)));
  }
  ImGui::Dummy(ImVec2(width, height));
}

}  // namespace vislab::app
