#include <imgui.h>
#include <imgui_stdlib.h>

#include "model/surface_model.h"
#include "panels/panels.h"
#include "settings/raycaster_fields.h"
#include "vislab/render/settings_fields.h"
#include "widgets/cube_case_view.h"
#include "widgets/field_widget.h"

namespace vislab::app {

namespace {
// A mesh's numbers, as `vislab isosurface` prints them.
void meshNumbers(const surface::MeshStats& m) {
  ImGui::Text("%zu triangles, %zu vertices", m.triangles, m.vertices);
  ImGui::Text("area %.6g, enclosed volume %.6g", m.area, m.volume);
  ImGui::Text("Euler characteristic %lld, %s", m.euler, m.closed ? "closed" : "open");
  ImGui::TextDisabled("box (%.4g, %.4g, %.4g) .. (%.4g, %.4g, %.4g)", m.lo.x, m.lo.y, m.lo.z, m.hi.x, m.hi.y, m.hi.z);
}
}  // namespace

// The marching cubes case inspector: the cell last under the cursor, at the surface's value.
void caseInspector(const RaycasterSettings& s, const VolumeInfo& info, SurfacePanelState& ps) {
  if (!s.surface) return;
  if (info.probeCell) ps.cell = info.probeCell, ps.cellValue = s.surfaceValue;
  ImGui::Separator();
  if (!ImGui::TreeNodeEx("Case inspector", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (ps.cell)
    cubeCaseView(*ps.cell, ps.cellValue);
  else
    ImGui::TextDisabled("hover the volume (the slicer: a slice) to see the cell under the cursor");
  ImGui::TreePop();
}

// The segmentation's fields: its files, the labels shown, how they show (surfaces, mask, over the slicer).
void labelFields(RaycasterSettings& s, const SurfaceStatus& st, SurfacePanelState& ps) {
  const auto& table = raycasterFields();
  ImGui::InputText("labels", &ps.labels);
  helpMarker(
      "A segmentation (integer labels: 3D Slicer, ITK-SNAP, nnU-Net; NIfTI, NRRD, any volume format): each "
      "label's surface in the view, in its table's colour and opacity (a default palette without one). The "
      "smoothing above applies to them too.");
  ImGui::InputText("label table", &ps.labelTable);
  helpMarker("ITK-SNAP's label description file or a 3D Slicer colour table (.txt, .ctbl); empty: default colours.");
  ImGui::InputText("labels shown", &ps.labelsShown);
  helpMarker("e.g. 3,5: those labels alone; empty: every label.");
  if (ImGui::Button("Show labels")) s.labels = ps.labels, s.labelTable = ps.labelTable, s.labelsShown = ps.labelsShown;
  ImGui::SameLine();
  if (ImGui::Button("Remove labels")) s.labels.clear();
  if (!s.labels.empty()) fieldWidget(table, "labelsAs", s);
  if (!s.labels.empty() && s.labelsAs != LabelsAs::Surfaces)
    ImGui::TextDisabled("the volume inside the labels %s alone",
                        s.labelsShown.empty() ? "(all)" : s.labelsShown.c_str());
  if (!s.labels.empty()) {  // over the slicer's plane (the Raycaster panel's mode)
    fieldWidget(table, "labelOverlay", s);
    if (s.labelOverlay == render::LabelOverlay::Fill || s.labelOverlay == render::LabelOverlay::Both)
      fieldWidget(table, "labelFill", s);
    if (s.render.mode != render::Mode::Slicer) ImGui::TextDisabled("(shown in the slicer mode)");
  }
  if (!s.labels.empty() && s.labelsAs != LabelsAs::Mask)
    ImGui::TextDisabled("showing %zu label surfaces of %s (%zu triangles)", st.labels, s.labels.c_str(),
                        st.labelTriangles);
}

SurfaceRequests drawSurfacePanel(RaycasterSettings& s, const VolumeInfo& info, const SurfaceStatus& st,
                                 SurfacePanelState& ps) {
  SurfaceRequests req;
  if (!ps.filled) {  // a session's files in the fields at first
    ps.meshFile = s.meshFile, ps.labels = s.labels, ps.labelTable = s.labelTable, ps.labelsShown = s.labelsShown;
    ps.filled = true;
  }
  const auto& table = raycasterFields();
  if (fieldWidget(table, "surface", s) && s.surface &&
      !(s.surfaceValue > info.minValue && s.surfaceValue < info.maxValue))
    s.surfaceValue = s.render.isoValue;  // a first surface: at the iso value, inside the volume's range
  if (s.surface) {
    // The value's slider spans the loaded volume's range (the table's is unbounded).
    ImGui::SliderFloat(fields::row(table, "surfaceValue").label, &s.surfaceValue, info.minValue, info.maxValue);
    helpMarker(fields::row(table, "surfaceValue").help);
  }
  if (s.surface || !s.labels.empty()) fieldWidget(table, "surfaceSmooth", s);
  ImGui::InputText("mesh file", &ps.meshFile);
  helpMarker(
      "A PLY, STL, OBJ or VTP mesh in the volume's world frame (a surface from 3D Slicer, a `vislab isosurface` "
      "file), shown with the volume.");
  if (ImGui::Button("Show")) s.meshFile = ps.meshFile;
  ImGui::SameLine();
  if (ImGui::Button("Remove")) s.meshFile.clear();
  if (!s.meshFile.empty()) ImGui::TextDisabled("showing %s", s.meshFile.c_str());
  labelFields(s, st, ps);
  if (s.surface || !s.meshFile.empty()) {
    fieldWidget(render::renderField("meshColor"), s.render);
    fieldWidget(render::renderField("meshOpacity"), s.render);
  }
  if (st.working) {  // marching cubes says no fraction: the step and a running dot
    const int dots = static_cast<int>(ImGui::GetTime() * 3.0) % 4;
    ImGui::Text("%s%.*s", st.step.c_str(), dots, "...");
    ImGui::SameLine();
    req.cancel = ImGui::SmallButton("Cancel");
  }
  if (!st.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", st.error.c_str());
  if (!st.note.empty()) ImGui::TextDisabled("%s", st.note.c_str());
  if (st.hasSurface && s.surface) {
    ImGui::Separator();
    ImGui::TextUnformatted("Surface");
    meshNumbers(st.surface);
    ImGui::TextDisabled("built in %.0f ms", st.ms);
    ImGui::InputText("export to", &ps.exportPath);
    helpMarker("The surface as .ply (binary), .stl, .obj or .vtp, in world coordinates.");
    if (ImGui::Button("Export")) req.exportPath = ps.exportPath;
  }
  if (st.hasFile && !s.meshFile.empty()) {
    ImGui::Separator();
    ImGui::TextUnformatted("Mesh file");
    meshNumbers(st.file);
  }
  if (!ps.message.empty()) ImGui::TextWrapped("%s", ps.message.c_str());
  caseInspector(s, info, ps);
  return req;
}

}  // namespace vislab::app
