#include <imgui.h>
#include <imgui_stdlib.h>

#include "panels/panels.h"
#include "settings/raycaster_fields.h"
#include "vislab/io/npy.h"
#include "vislab/tf/preset_tf.h"
#include "vislab/tf/transfer_function.h"
#include "widgets/field_widget.h"
#include "widgets/file_browser.h"
#include "widgets/tf1d_editor.h"
#include "widgets/tf2d_editor.h"

namespace vislab::app {

namespace {
// The TF file's path, Load (or Browse) and Save.
void tfFileRow(RaycasterSettings& s, TfEditorState& st, std::string& message) {
  ImGui::InputText("TF file", &s.tfPath);
  const bool loadTf = ImGui::Button("Load TF");
  ImGui::SameLine();
  if (browseButton("tf", s.tfPath, s.browseFolder, {".json"}) || loadTf) {
    try {
      const auto t = tf::readTfFile(s.tfPath);
      st.undo.push_back(s.tfPoints);
      s.tfPoints = t.points();
      message = "loaded " + s.tfPath;
    } catch (const std::exception& e) {
      message = std::string("error: ") + e.what();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Save TF")) {
    try {
      const std::string text = tf::tfToJson(tf::TransferFunction1D(s.tfPoints));
      io::writeFileAtomic(s.tfPath, text.data(), text.size());
      message = "saved " + s.tfPath;
    } catch (const std::exception& e) {
      message = std::string("error: ") + e.what();
    }
  }
}

// The visibility histogram's switch and what it sums to.
void visibilityRow(RaycasterSettings& s, const VolumeInfo& info) {
  fieldWidget(raycasterFields(), "visibilityHistogram", s);
  if (s.visibilityHistogram && info.visibility && info.visibility->pixels > 0)
    ImGui::TextDisabled("visibility: mean %.3f a pixel (its opacity)",
                        info.visibility->total() / info.visibility->pixels);
  else if (s.visibilityHistogram)
    ImGui::TextDisabled("visibility: after the next CPU render in a compositing mode");
}

void transferFunctionPanelBody(RaycasterSettings& s, const VolumeInfo& info, TfEditorState& st, std::string& message) {
  bool ended = false;
  const auto before = s.tfPoints;
  const std::vector<double>* visibility = s.visibilityHistogram && info.visibility ? &info.visibility->bins : nullptr;
  if (tf1dEditor(s.tfPoints, st.selected, info.minValue, info.maxValue, info.histogram, s.histogramLog, ended,
                 visibility) &&
      (st.undo.empty() || st.undo.back() != before))
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) || ended) st.undo.push_back(before);
  if (st.selected >= 0 && st.selected < static_cast<int>(s.tfPoints.size())) {
    auto& p = s.tfPoints[st.selected];
    const glm::vec4 old = p.rgba;
    ImGui::ColorEdit4("point colour", &p.rgba.x, ImGuiColorEditFlags_AlphaBar);
    if (ImGui::IsItemActivated()) st.undo.push_back(s.tfPoints), st.undo.back()[st.selected].rgba = old;
    ImGui::DragFloat("point value", &p.value, (info.maxValue - info.minValue) / 500.0f);
  }
  fieldWidget(raycasterFields(), "histogramLog", s);
  ImGui::SameLine();
  visibilityRow(s, info);
  ImGui::BeginDisabled(st.undo.empty());
  if (ImGui::Button("Undo") && !st.undo.empty()) {
    s.tfPoints = st.undo.back();
    st.undo.pop_back();
    st.selected = -1;
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Course default")) {
    st.undo.push_back(s.tfPoints);
    s.tfPoints = tf::TransferFunction1D::courseDefault(info.minValue, info.maxValue).points();
  }
  ImGui::SameLine();
  if (ImGui::Button("Auto")) {
    st.undo.push_back(s.tfPoints);
    if (info.histogram)
      s.tfPoints = tf::TransferFunction1D::fromHistogram(*info.histogram, info.minValue, info.maxValue).points();
  }
  helpMarker(
      "Auto: transparent up to just above the most common value (the background), then rising opacity "
      "from blue to white over the rest of the range.");
  tfFileRow(s, st, message);
  ImGui::Separator();
  ImGui::TextUnformatted("Presets");
  if (ImGui::Button("Store preset (TF + mode + shading)"))
    st.presets.push_back({s.tfPoints, s.render.mode, s.render.shading});
  for (size_t i = 0; i < st.presets.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    tfThumbnail(tf::TransferFunction1D(st.presets[i].points), info.minValue, info.maxValue, 120.0f, 14.0f);
    ImGui::SameLine();
    if (ImGui::SmallButton("apply")) {
      st.undo.push_back(s.tfPoints);
      s.tfPoints = st.presets[i].points;
      s.render.mode = st.presets[i].mode;
      s.render.shading = st.presets[i].shading;
    }
    ImGui::SameLine();
    ImGui::Text("%s, %s", render::modeName(st.presets[i].mode), render::shadingName(st.presets[i].shading));
    ImGui::PopID();
  }
}
}  // namespace

namespace {
// The third histogram projection: value (x) x f'' (y, -max at the bottom, +max at the top), with each widget's
// value span and f'' band drawn over it.
void secondDerivativeProjection(const std::vector<tf::Widget2D>& ws, int selected, const VolumeInfo& info) {
  const float w = std::max(100.0f, ImGui::GetContentRegionAvail().x), h = 80.0f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos(), p1(p0.x + w, p0.y + h);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, p1, IM_COL32(20, 20, 24, 255));
  if (info.histogramSecondTexture) dl->AddImage(reinterpret_cast<ImTextureID>(info.histogramSecondTexture), p0, p1);
  const float span = info.maxValue > info.minValue ? info.maxValue - info.minValue : 1.0f;
  auto sx = [&](float v) { return p0.x + (v - info.minValue) / span * w; };
  auto sy = [&](float n) { return p1.y - 0.5f * (n + 1.0f) * h; };
  dl->PushClipRect(p0, p1, true);
  dl->AddLine(ImVec2(p0.x, sy(0.0f)), ImVec2(p1.x, sy(0.0f)), IM_COL32(120, 120, 140, 160));
  for (int i = 0; i < static_cast<int>(ws.size()); ++i) {
    const auto& x = ws[i];
    const ImU32 edge = i == selected ? IM_COL32(255, 200, 0, 255) : IM_COL32(240, 240, 240, 200);
    dl->AddRect(ImVec2(sx(x.intensity - x.radius), sy(x.secondHi)), ImVec2(sx(x.intensity + x.radius), sy(x.secondLo)),
                edge, 0, 0, 1.5f);
  }
  dl->PopClipRect();
  ImGui::Dummy(ImVec2(w, h));
  if (ImGui::IsItemHovered()) {
    const float n = std::clamp((p1.y - ImGui::GetIO().MousePos.y) / h * 2.0f - 1.0f, -1.0f, 1.0f);
    ImGui::SetTooltip("value x second derivative along the gradient (log counts)\nf'' = %.4g (%.2f of the maximum)",
                      n * info.maxSecond, n);
  }
  ImGui::TextDisabled("value x f'' (third axis; 0 = boundary centres)");
}
}  // namespace

namespace {
// ParaView presets as the TF over the volume's value range (the opacity kept where the preset has none), and the
// TF exported as a preset in data units.
void presetSection(RaycasterSettings& s, const VolumeInfo& info, TfEditorState& st, PresetBrowser& b,
                   std::string& message) {
  if (!ImGui::TreeNode("ParaView presets")) return;
  ImGui::PushID("tf presets");
  if (presetPicker(b, "Apply to the TF", message)) {
    try {
      const tf::TransferFunction1D current(s.tfPoints);
      const auto t = tf::tfFromPreset(b.presets[b.selected], info.minValue, info.maxValue, &current);
      st.undo.push_back(s.tfPoints);
      s.tfPoints = t.points();
      message = "applied preset " + b.presets[b.selected].name + " over [" + std::to_string(info.minValue) + ", " +
                std::to_string(info.maxValue) + "]";
    } catch (const std::exception& e) {
      message = std::string("error: ") + e.what();
    }
  }
  helpMarker(
      "The preset is stretched over the volume's value range, as ParaView applies a preset to the data range. "
      "Presets without opacity keep the TF's opacity.");
  presetExport(b, "Export TF", {tf::presetFromTf(tf::TransferFunction1D(s.tfPoints), "vislab TF")}, message);
  ImGui::PopID();
  ImGui::TreePop();
}
}  // namespace

void drawTransferFunctionPanel(RaycasterSettings& s, const VolumeInfo& info, TfEditorState& st, PresetBrowser& presets,
                               std::string& message) {
  if (!info.loaded) {
    ImGui::TextDisabled("Load a volume first.");
    return;
  }
  // No points stand for the course default: the editor shows it, and an unedited default stays "no points"
  // (so a session, a comparison's list of differences and an undo step see no change where there was none).
  const auto courseDefault = tf::TransferFunction1D::courseDefault(info.minValue, info.maxValue).points();
  if (s.tfPoints.empty()) s.tfPoints = courseDefault;
  transferFunctionPanelBody(s, info, st, message);
  presetSection(s, info, st, presets, message);
  if (s.tfPoints == courseDefault) s.tfPoints.clear();
}

void drawTf2dPanel(RaycasterSettings& s, const VolumeInfo& info, std::string& message) {
  if (!info.loaded) {
    ImGui::TextDisabled("Load a volume first.");
    return;
  }
  ImGuiStorage* st = ImGui::GetStateStorage();
  const ImGuiID selId = ImGui::GetID("tf2d-selected");
  int selected = st->GetInt(selId, 0);
  tf2dEditor(s.tf2dWidgets, selected, info.minValue, info.maxValue, info.maxGradient, info.histogram2dTexture);
  if (selected >= 0 && selected < static_cast<int>(s.tf2dWidgets.size())) {
    auto& w = s.tf2dWidgets[selected];
    ImGui::ColorEdit4("widget colour", &w.color.x, ImGuiColorEditFlags_AlphaBar);
    ImGui::DragFloat("intensity", &w.intensity, (info.maxValue - info.minValue) / 500.0f);
    ImGui::DragFloat("radius", &w.radius, (info.maxValue - info.minValue) / 500.0f, 0.0f, 1e9f);
    int shape = static_cast<int>(w.shape);
    if (ImGui::Combo("shape", &shape, "triangle\0rectangle\0")) w.shape = static_cast<tf::WidgetShape>(shape);
    if (w.shape == tf::WidgetShape::Rectangle)
      ImGui::DragFloatRange2("gradient band", &w.gradientLo, &w.gradientHi, 0.005f, 0.0f, 1.0f);
    ImGui::DragFloatRange2("f'' band", &w.secondLo, &w.secondHi, 0.005f, -1.0f, 1.0f);
    helpMarker(
        "Third axis (Kniss et al. 2002): the widget acts only where the second derivative along the gradient, "
        "f'' / max|f''|, lies in this band. -1..1 is the whole axis. A band around 0 keeps the centres of "
        "boundaries; below 0 their inner side, above 0 the outer side.");
  }
  secondDerivativeProjection(s.tf2dWidgets, selected, info);
  if (ImGui::Button("Add triangle")) {
    tf::Widget2D w;
    w.intensity = 0.5f * (info.minValue + info.maxValue);
    w.radius = 0.1f * (info.maxValue - info.minValue);
    s.tf2dWidgets.push_back(w);
    selected = static_cast<int>(s.tf2dWidgets.size()) - 1;
  }
  ImGui::SameLine();
  if (ImGui::Button("Remove") && selected >= 0 && selected < static_cast<int>(s.tf2dWidgets.size())) {
    s.tf2dWidgets.erase(s.tf2dWidgets.begin() + selected);
    selected = -1;
  }
  ImGui::SameLine();
  if (ImGui::Button("Course default")) s.tf2dWidgets = tf::courseDefault2D().widgets;
  st->SetInt(selId, selected);
  ImGui::InputText("TF2D file", &s.tf2dPath);
  const bool loadTf2d = ImGui::Button("Load TF2D");
  ImGui::SameLine();
  if (browseButton("tf2d", s.tf2dPath, s.browseFolder, {".json"}) || loadTf2d) {
    try {
      s.tf2dWidgets = tf::readTf2dFile(s.tf2dPath).widgets;
      message = "loaded " + s.tf2dPath;
    } catch (const std::exception& e) {
      message = std::string("error: ") + e.what();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Save TF2D")) {
    try {
      const std::string text = tf::tf2dToJson(tf::TransferFunction2D{s.tf2dWidgets});
      io::writeFileAtomic(s.tf2dPath, text.data(), text.size());
      message = "saved " + s.tf2dPath;
    } catch (const std::exception& e) {
      message = std::string("error: ") + e.what();
    }
  }
  ImGui::TextDisabled("Used by the mode 'composite (2D TF)'.");
}

}  // namespace vislab::app
