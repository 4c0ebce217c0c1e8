#include <imgui.h>

#include <algorithm>

#include "panels/panels.h"
#include "settings/view_fields.h"
#include "widgets/colormap_bar.h"
#include "widgets/field_widget.h"
#include "widgets/preset_picker.h"

namespace vislab::app {

namespace {
void colorEdit(const char* label, color::Rgb& c) {
  ImGui::ColorEdit3(label, &c.r, ImGuiColorEditFlags_NoInputs);
}

// ParaView presets: one becomes the map (its 256 colours kept in the settings), the map exports as one.
void presetSection(ColormapSettings& c, PresetBrowser& b, std::string& message) {
  if (!ImGui::TreeNode("ParaView presets")) return;
  ImGui::PushID("colormap presets");
  if (presetPicker(b, "Use as colormap", message)) {
    const color::Preset& p = b.presets[b.selected];
    c.kind = color::ColormapKind::Preset;
    c.presetName = p.name;
    c.presetColors = color::presetTable(p, 256);
    if (p.categorical()) c.numColors = std::clamp(static_cast<int>(c.presetColors.size()), 2, 256);
  }
  const std::string name = c.kind == color::ColormapKind::Preset ? c.presetName : color::colormapName(c.kind);
  presetExport(b, "Export map", {color::presetFromTable("vislab " + name, colormapTableOf(c), 0.0, 1.0)}, message);
  ImGui::PopID();
  ImGui::TreePop();
}
}  // namespace

void drawColormapPanel(ColormapSettings& c, field::Range dataRange, bool rangeForced, field::Range shownRange,
                       PresetBrowser& presets, std::string& message) {
  const bool preset = c.kind == color::ColormapKind::Preset;
  std::string current = preset ? "preset: " + c.presetName : color::colormapName(c.kind);
  // The kind row, whose preset entry is offered once a preset is loaded, under its name.
  const auto& kind = fields::row(colormapFields(), "kind");
  if (ImGui::BeginCombo(kind.label, current.c_str())) {
    for (auto k : color::allColormaps()) {
      if (k == color::ColormapKind::Preset && c.presetColors.empty()) continue;  // until a preset is loaded
      const std::string n = k == color::ColormapKind::Preset ? "preset: " + c.presetName : color::colormapName(k);
      if (ImGui::Selectable(n.c_str(), k == c.kind)) c.kind = k;
    }
    ImGui::EndCombo();
  }
  helpMarker(kind.help);
  if (c.kind == color::ColormapKind::Custom3) {
    colorEdit("low", c.custom[0]);
    ImGui::SameLine();
    colorEdit("middle", c.custom[1]);
    ImGui::SameLine();
    colorEdit("high", c.custom[2]);
  }
  fieldWidget(colormapFields(), "numColors", c);
  auto& m = c.mapping;
  const auto mapping = colorMappingFields();
  // With auto or a forced range the range shown is this frame's (frame state); the settings keep the user's.
  const bool derived = c.autoRange || rangeForced;
  color::ColorMapping shown = m;
  if (derived) shown.clampMin = shownRange.min, shown.clampMax = shownRange.max;
  ImGui::BeginDisabled(derived);
  drawRows(mapping, derived ? shown : m, {"clampMin", "clampMax"});
  ImGui::EndDisabled();
  if (m.clampMax < m.clampMin) m.clampMax = m.clampMin;
  fieldWidget(colormapFields(), "autoRange", c);
  ImGui::SameLine();
  if (ImGui::Button("fit once")) {
    m.clampMin = dataRange.min;
    m.clampMax = dataRange.max;
    c.autoRange = false;
  }
  fieldWidget(mapping, "scaling", m);
  fieldWidget(mapping, "diverging", m);
  if (m.diverging) fieldWidget(mapping, "centerValue", m);
  fieldWidget(mapping, "distinctOutOfRange", m);
  if (m.distinctOutOfRange) drawRows(mapping, m, {"belowColor", "aboveColor"});
  fieldWidget(mapping, "nanColor", m);
  fieldWidget(colormapFields(), "linearFilter", c);
  presetSection(c, presets, message);
  color::ColorMapping barMapping = m;  // the legend shows the range the view uses this frame
  if (derived) {
    barMapping.clampMin = shownRange.min;
    barMapping.clampMax = shownRange.max;
  }
  colormapBar(colormapTableOf(c), barMapping, ImGui::GetContentRegionAvail().x - 8.0f, 18.0f);
  ImGui::Text("field range: [%.4g, %.4g]", dataRange.min, dataRange.max);
}

}  // namespace vislab::app
