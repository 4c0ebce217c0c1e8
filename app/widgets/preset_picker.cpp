#include "widgets/preset_picker.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

#include "vislab/io/npy.h"

namespace vislab::app {

namespace {
// The preset's colours as a strip under the combo (categorical: one block per colour).
void swatch(const color::Preset& p, float width, float height) {
  const auto table = color::presetTable(p, 64);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float w = width / static_cast<float>(table.size());
  for (size_t i = 0; i < table.size(); ++i) {
    const auto& c = table[i];
    dl->AddRectFilled(ImVec2(p0.x + w * i, p0.y), ImVec2(p0.x + w * (i + 1), p0.y + height),
                      ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f)));
  }
  ImGui::Dummy(ImVec2(width, height));
}
}  // namespace

bool presetPicker(PresetBrowser& b, const char* apply, std::string& message) {
  ImGui::InputText("preset file", &b.path);
  if (ImGui::Button("Load preset file")) {
    try {
      b.presets = color::readPresetFile(b.path);
      b.selected = 0;
      message = "loaded " + std::to_string(b.presets.size()) + " presets from " + b.path;
    } catch (const std::exception& e) {
      message = std::string("error: ") + e.what();  // the presets loaded before stay
    }
  }
  if (b.presets.empty()) {
    ImGui::TextDisabled("ParaView: Choose Preset > Export writes such a file.");
    return false;
  }
  b.selected = std::clamp(b.selected, 0, static_cast<int>(b.presets.size()) - 1);
  const color::Preset& cur = b.presets[b.selected];
  if (ImGui::BeginCombo("preset", cur.name.c_str())) {
    for (int i = 0; i < static_cast<int>(b.presets.size()); ++i)
      if (ImGui::Selectable(b.presets[i].name.c_str(), i == b.selected)) b.selected = i;
    ImGui::EndCombo();
  }
  swatch(b.presets[b.selected], ImGui::GetContentRegionAvail().x - 8.0f, 12.0f);
  ImGui::TextDisabled("%s%s", b.presets[b.selected].categorical() ? "categorical" : color::presetSpaceName(cur.space),
                      cur.points.empty() ? "" : ", with opacity");
  return ImGui::Button(apply);
}

void presetExport(PresetBrowser& b, const char* button, const std::vector<color::Preset>& presets,
                  std::string& message) {
  ImGui::InputText("export to", &b.exportPath);
  if (!ImGui::Button(button)) return;
  try {
    const std::string text = color::presetsToJson(presets);
    io::writeFileAtomic(b.exportPath, text.data(), text.size());
    message = "saved " + b.exportPath + " (ParaView: Choose Preset > Import)";
  } catch (const std::exception& e) {
    message = std::string("error: ") + e.what();
  }
}

}  // namespace vislab::app
