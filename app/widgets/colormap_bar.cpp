#include "widgets/colormap_bar.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>

namespace vislab::app {

namespace {
ImU32 toU32(const color::Rgb& c) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f));
}
}  // namespace

void colormapBar(const std::vector<color::Rgb>& table, const color::ColorMapping& m, float width, float height) {
  if (table.empty() || width < 4.0f) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float lo = m.clampMin, hi = m.clampMax;
  // Each pixel column shows the colour of the value at its position (so log scaling shows as such).
  const int cols = static_cast<int>(width);
  for (int i = 0; i < cols; ++i) {
    const float t = (i + 0.5f) / cols;
    float v = lo + t * (hi - lo);
    if (m.scaling == color::Scaling::Log && !m.diverging) v = lo + std::expm1(t * std::log1p(hi - lo));
    color::ColorMapping clamped = m;
    clamped.distinctOutOfRange = false;
    dl->AddRectFilled(ImVec2(p.x + i, p.y), ImVec2(p.x + i + 1, p.y + height),
                      toU32(color::mapValue(clamped, table, v)));
  }
  dl->AddRect(p, ImVec2(p.x + width, p.y + height), IM_COL32(200, 200, 200, 255));
  // Ticks at nice values, placed where the map puts them.
  const auto ticks = color::niceTicks(lo, hi, 5);
  const float textY = p.y + height + 2.0f;
  for (double tv : ticks) {
    const float t = color::normalizedPosition(m, static_cast<float>(tv));
    const float x = p.x + t * width;
    dl->AddLine(ImVec2(x, p.y + height), ImVec2(x, p.y + height + 4.0f), IM_COL32(220, 220, 220, 255));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", tv);
    const float tw = ImGui::CalcTextSize(buf).x;
    dl->AddText(ImVec2(std::fmin(std::fmax(x - tw / 2, p.x), p.x + width - tw), textY + 3.0f),
                IM_COL32(230, 230, 230, 255), buf);
  }
  ImGui::Dummy(ImVec2(width, height + ImGui::GetTextLineHeight() + 8.0f));
}

}  // namespace vislab::app
