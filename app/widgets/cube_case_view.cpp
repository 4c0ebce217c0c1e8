#include "widgets/cube_case_view.h"

#include <imgui.h>

#include <string>

#include "vislab/surface/marching_cubes.h"

namespace vislab::app {

namespace {
// Cabinet projection of the unit cube: x to the right, z up, y receding up and to the right at half depth.
ImVec2 project(ImVec2 origin, float size, glm::vec3 p) {
  return {origin.x + size * (p.x + 0.5f * 0.8f * p.y), origin.y - size * (p.z + 0.5f * 0.6f * p.y)};
}

glm::vec3 corner(int c) {
  return {static_cast<float>(c & 1), static_cast<float>((c >> 1) & 1), static_cast<float>((c >> 2) & 1)};
}

void drawCell(const surface::CubeCell& c, float size) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float w = size * 1.6f, h = size * 1.65f;  // the cube and its corners' numbers, with a margin
  ImGui::Dummy(ImVec2(w, h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 origin(at.x + 0.15f * size, at.y + h - 0.15f * size);
  for (int e = 0; e < 12; ++e) {  // the cell's edges, the three behind (at corner 2: x 0, y 1, z 0) fainter
    const auto [a, b] = surface::edgeCorners(e);
    const bool back = a == 2 || b == 2;
    dl->AddLine(project(origin, size, corner(a)), project(origin, size, corner(b)),
                back ? IM_COL32(120, 120, 120, 140) : IM_COL32(200, 200, 200, 220), 1.0f);
  }
  for (const auto& t : c.points) {  // the case's triangles at their crossings
    const ImVec2 p0 = project(origin, size, t[0]), p1 = project(origin, size, t[1]), p2 = project(origin, size, t[2]);
    dl->AddTriangleFilled(p0, p1, p2, IM_COL32(240, 150, 60, 120));
    dl->AddTriangle(p0, p1, p2, IM_COL32(255, 190, 110, 255), 1.5f);
  }
  for (int k = 0; k < 8; ++k) {  // the corners: filled at or above the value
    const ImVec2 p = project(origin, size, corner(k));
    if ((c.config >> k) & 1)
      dl->AddCircleFilled(p, 5.0f, IM_COL32(255, 255, 255, 255));
    else
      dl->AddCircle(p, 5.0f, IM_COL32(255, 255, 255, 255), 12, 1.5f);
    dl->AddText(ImVec2(p.x + 6.0f, p.y - 15.0f), IM_COL32(200, 220, 255, 255), std::to_string(k).c_str());
  }
}
}  // namespace

void cubeCaseView(const surface::CubeCell& c, float iso) {
  char bits[9];
  for (int k = 0; k < 8; ++k) bits[k] = (c.config >> (7 - k)) & 1 ? '1' : '0';
  bits[8] = 0;
  ImGui::Text("cell (%d, %d, %d) at value %g", c.cell.x, c.cell.y, c.cell.z, iso);
  ImGui::Text("case %d: corners 7..0 %s (1: at or above)", c.config, bits);
  for (int row = 0; row < 2; ++row)
    ImGui::Text("v%d %.4g  v%d %.4g  v%d %.4g  v%d %.4g", 4 * row, c.values[size_t(4 * row)], 4 * row + 1,
                c.values[size_t(4 * row + 1)], 4 * row + 2, c.values[size_t(4 * row + 2)], 4 * row + 3,
                c.values[size_t(4 * row + 3)]);
  drawCell(c, 110.0f);
  std::string tris = std::to_string(c.edges.size()) + (c.edges.size() == 1 ? " triangle" : " triangles");
  for (const auto& t : c.edges)
    tris += " (" + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + ")";
  ImGui::TextWrapped("%s", tris.c_str());
  ImGui::TextDisabled("edges 0-3 along x, 4-7 along y, 8-11 along z");
  if (c.ambiguousFaces > 0)
    ImGui::TextWrapped(
        "%d ambiguous face%s: diagonal corners alike; the corners at or above the value are kept apart "
        "there, as the cell beside it decides",
        c.ambiguousFaces, c.ambiguousFaces == 1 ? "" : "s");
}

}  // namespace vislab::app
