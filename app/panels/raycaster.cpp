#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "panels/panels.h"
#include "settings/raycaster_fields.h"
#include "vislab/io/volume_format.h"
#include "vislab/io/volume_io.h"
#include "vislab/render/camera_spec.h"
#include "vislab/render/settings_fields.h"
#include "vislab/util/memory.h"
#include "vislab/volume/builtin.h"
#include "widgets/field_widget.h"
#include "widgets/file_browser.h"

namespace vislab::app {

namespace {
// The raw dialog: the file's layout, given by the user.
void drawRawPopup(RawLayout& raw, VolumeRequests& req) {
  if (!ImGui::BeginPopup("Open raw volume")) return;
  ImGui::InputText("file", &raw.path);
  ImGui::InputInt3("dims x y z", raw.dims);
  ImGui::Combo("voxel type", &raw.type, "uint8\0int8\0uint16\0int16\0uint32\0int32\0float32\0float64\0");
  ImGui::Checkbox("big-endian", &raw.bigEndian);
  ImGui::InputInt("header bytes", &raw.headerBytes);
  raw.headerBytes = std::max(0, raw.headerBytes);
  helpMarker(
      "The voxels are read x fastest after `header bytes`; the file must hold dims x * y * z voxels of the type.");
  if (ImGui::Button("Load")) {
    req.loadRaw = true;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

// Value histogram, log counts (the background's huge bin would flatten everything else).
void drawValueHistogram(const std::vector<double>& h) {
  double mx = 0.0;
  for (double c : h) mx = std::max(mx, std::log1p(c));
  const float w = ImGui::GetContentRegionAvail().x, ht = 50.0f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, ImVec2(p0.x + w, p0.y + ht), IM_COL32(30, 30, 34, 255));
  const float bw = w / static_cast<float>(h.size());
  for (size_t i = 0; i < h.size(); ++i) {
    const float bh = mx > 0 ? static_cast<float>(std::log1p(h[i]) / mx) * ht : 0.0f;
    dl->AddRectFilled(ImVec2(p0.x + i * bw, p0.y + ht - bh), ImVec2(p0.x + (i + 1) * bw, p0.y + ht),
                      IM_COL32(150, 150, 170, 255));
  }
  ImGui::Dummy(ImVec2(w, ht));
  ImGui::TextDisabled("value histogram (log counts)");
}

// The loaded volume's size, type and where it is in the world.
void drawGeometry(const VolumeInfo& info) {
  const volume::Geometry& g = info.geometry;
  ImGui::TextWrapped("%d x %d x %d %s, spacing %g x %g x %g", info.dims.x, info.dims.y, info.dims.z, info.type.c_str(),
                     g.spacing.x, g.spacing.y, g.spacing.z);
  const std::string code = volume::orientationCode(g);
  ImGui::TextWrapped("origin (%g, %g, %g), %s", g.origin.x, g.origin.y, g.origin.z,
                     code.empty() ? "no anatomical frame" : (code + ", world RAS").c_str());
  if (ImGui::IsItemHovered()) {
    const glm::dmat4 a = g.indexToWorld();
    ImGui::BeginTooltip();
    ImGui::TextUnformatted("index to world (the file's affine; columns i, j, k, origin):");
    for (int r = 0; r < 3; ++r) ImGui::Text("%10.4f %10.4f %10.4f %10.3f", a[0][r], a[1][r], a[2][r], a[3][r]);
    ImGui::TextUnformatted("orientation: where each index axis points most (nibabel's aff2axcodes)");
    ImGui::EndTooltip();
  }
}

// Volume: file browser, built-ins, raw files; loading with progress and cancel; what is loaded.
// The memory held by the volume and each helper, and what a new volume may use.
void drawMemory(const VolumeInfo& info) {
  const std::string total = util::formatBytes(render::totalBytes(info.memory));
  if (!ImGui::TreeNode("memory", "memory: %s", total.c_str())) return;
  if (ImGui::BeginTable("memory", 2, ImGuiTableFlags_SizingStretchProp)) {
    for (const auto& m : info.memory) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(m.name.c_str());
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(util::formatBytes(m.bytes).c_str());
    }
    ImGui::EndTable();
  }
  if (info.memoryAvailable > 0)
    ImGui::TextDisabled("%s available for the next volume", util::formatBytes(info.memoryAvailable).c_str());
  helpMarker(
      "A volume whose voxels and helpers would not fit is refused before anything is allocated; the "
      "previous volume stays. VISLAB_MEMORY_LIMIT=2G in the environment sets what is available.");
  ImGui::TreePop();
}

void drawVolumeSource(RaycasterSettings& s, const VolumeInfo& info, RawLayout& raw, VolumeRequests& req) {
  if (ImGui::Button("Open volume...")) ImGui::OpenPopup("Open volume");
  ImGui::SameLine();
  if (ImGui::BeginCombo("##builtin", "built-in", ImGuiComboFlags_NoPreview)) {
    for (const auto& n : volume::builtinNames())
      if (ImGui::Selectable(n.c_str())) req.load = "builtin:" + n + ":128";
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::Button("Raw...")) ImGui::OpenPopup("Open raw volume");
  drawRawPopup(raw, req);
  ImGui::TextDisabled("or drop a file on the window");
  if (ImGui::BeginPopup("Open volume")) {
    std::string chosen;
    if (fileBrowser(s.browseFolder, chosen, io::formatExtensions(false))) {
      req.load = chosen;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (info.loading) {
    const std::string label = info.loadStep + " " + std::to_string(static_cast<int>(100 * info.progress)) + "%";
    ImGui::ProgressBar(info.progress, ImVec2(-80, 0), label.c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) req.cancelLoad = true;
  }
  if (!info.error.empty()) {  // wrapped: a refusal names its sizes at the end
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.5f, 0.4f, 1));
    ImGui::TextWrapped("%s", info.error.c_str());
    ImGui::PopStyleColor();
  }
  if (!info.loaded) return;
  ImGui::TextWrapped("%s", info.path.c_str());
  drawGeometry(info);
  if (info.arrays.size() > 1 && ImGui::BeginCombo(info.arrayKind.c_str(), info.arrayName.c_str())) {
    for (const auto& a : info.arrays)
      if (ImGui::Selectable(a.c_str(), a == info.arrayName)) s.volumeArray = a;  // syncFiles reloads with it
    ImGui::EndCombo();
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.75f, 0.3f, 1));
  for (const auto& w : info.warnings) ImGui::TextWrapped("note: %s", w.c_str());
  ImGui::PopStyleColor();
  ImGui::Text("range [%g, %g]", info.minValue, info.maxValue);
  if (info.histogram && !info.histogram->empty()) drawValueHistogram(*info.histogram);
  drawMemory(info);
}
// Looking along a world axis, named for anatomical volumes (RAS: +x points to the patient's right).
void drawAxisViews(RaycasterSettings& s, const VolumeInfo& info, glm::ivec2 size) {
  static const char* kAxes[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  static const char* kAnatomical[] = {"from the left",  "from the right", "from behind",
                                      "from the front", "from below",     "from above"};
  for (int k = 0; k < 6; ++k) {
    if (k % 2) ImGui::SameLine();
    const bool named = info.geometry.anatomical;
    const std::string label =
        named ? std::string(kAnatomical[k]) + " (" + kAxes[k] + ")" : std::string("along ") + kAxes[k];
    if (ImGui::SmallButton(label.c_str())) {
      const auto cam = render::cameraFromView(info.geometry, info.dims, kAxes[k], 1.0f, s.ortho, size.x, size.y);
      const auto spec = render::specOfCamera(cam, size.y);
      s.cameraPosition = spec.position;
      s.focalPoint = spec.focalPoint;
      s.viewUp = spec.viewUp;
      s.viewAngle = cam.fovYDeg;
      s.parallelScale = spec.parallelScale;
    }
  }
}

// The camera in ParaView's terms: what the view uses now, editable, and copied as options or ParaView Python.
void drawCamera(RaycasterSettings& s, const VolumeInfo& info) {
  if (!ImGui::TreeNode("Camera (world units)")) return;
  const glm::ivec2 size = glm::max(info.renderSize, glm::ivec2(1));
  const render::VolumeCamera cam = volumeCamera(s, info.geometry, info.dims, size.x, size.y);
  const render::CameraSpec spec = render::specOfCamera(cam, size.y);
  const bool explicitCamera = s.cameraPosition != s.focalPoint;
  if (explicitCamera) {
    for (const char* name :
         {"cameraPosition", "focalPoint", "viewUp", "viewAngle", "parallelScale", "clipNear", "clipFar"})
      fieldWidget(raycasterFields(), name, s);
    if (ImGui::SmallButton("back to the orbit camera")) s.cameraPosition = s.focalPoint = glm::vec3(0.0f);
    helpMarker("Dragging in the view orbits this camera about its focal point; the wheel moves it closer.");
  } else {
    ImGui::Text("position (%.4g, %.4g, %.4g)", spec.position.x, spec.position.y, spec.position.z);
    ImGui::Text("focal point (%.4g, %.4g, %.4g)", spec.focalPoint.x, spec.focalPoint.y, spec.focalPoint.z);
    ImGui::Text("view up (%.3f, %.3f, %.3f), %s %.4g", spec.viewUp.x, spec.viewUp.y, spec.viewUp.z,
                spec.ortho ? "parallel scale" : "view angle", spec.ortho ? spec.parallelScale : spec.viewAngle);
    if (ImGui::SmallButton("edit in these terms")) {
      s.cameraPosition = spec.position;
      s.focalPoint = spec.focalPoint;
      s.viewUp = spec.viewUp;
      s.viewAngle = spec.viewAngle;
      s.parallelScale = spec.parallelScale;
    }
  }
  drawAxisViews(s, info, size);
  if (ImGui::SmallButton("copy as options")) ImGui::SetClipboardText(render::cameraSpecOptions(spec).c_str());
  ImGui::SameLine();
  if (ImGui::SmallButton("copy as ParaView Python")) ImGui::SetClipboardText(render::cameraSpecPython(spec).c_str());
  const double h = info.geometry.minSpacing();
  ImGui::Text("sample distance %.4g, opacity unit %.4g (world units)", s.render.step * h,
              s.render.opacityUnitDistance > 0 ? s.render.opacityUnitDistance : h);
  helpMarker("The step counts the smallest spacing; `vislab render --sample-distance D` takes world units.");
  ImGui::TreePop();
}
}  // namespace

VolumeRequests drawRaycasterPanel(RaycasterSettings& s, const VolumeInfo& info, RawLayout& raw) {
  VolumeRequests req;
  auto& g = s.render;
  drawVolumeSource(s, info, raw, req);
  ImGui::Separator();
  fieldWidget(raycasterFields(), "gpu", s);
  auto row = [&](const char* name) { return fieldWidget(render::renderField(name), g); };
  row("interpolation");
  ImGui::TextDisabled("what a ray computes: Compositing; shading: Lighting");
  if (ImGui::TreeNode("Crop box and clipping plane")) {
    // One range slider per axis over the crop rows' range (cropMin and cropMax as a pair).
    const auto& crop = render::renderField("cropMin");
    const char* axes[] = {"crop x", "crop y", "crop z"};
    for (int k = 0; k < 3; ++k)
      ImGui::DragFloatRange2(axes[k], &g.cropMin[k], &g.cropMax[k], 0.005f, static_cast<float>(crop.min),
                             static_cast<float>(crop.max), "%.2f", "%.2f", ImGuiSliderFlags_AlwaysClamp);
    helpMarker(crop.help);
    row("clip");
    if (g.clip) {
      row("clipNormal");
      row("clipOffset");
    }
    if (ImGui::SmallButton("reset cut")) {
      g.cropMin = glm::vec3(0.0f);
      g.cropMax = glm::vec3(1.0f);
      g.clip = false;
    }
    ImGui::TreePop();
  }
  for (const char* name : {"resolutionScale", "interactiveScale", "dragFps", "dragCoarseStep"})
    fieldWidget(raycasterFields(), name, s);
  if (info.loaded) drawCamera(s, info);
  fieldWidget(raycasterFields(), "showOrientation", s);
  ImGui::SameLine();
  fieldWidget(raycasterFields(), "showScaleBar", s);
  fieldWidget(raycasterFields(), "ortho", s);
  ImGui::SameLine();
  if (ImGui::Button("reset camera")) resetVolumeCamera(s);
  ImGui::Text("%.0f ms at %d x %d", info.renderMs, info.renderSize.x, info.renderSize.y);
  if (info.probeHit)
    ImGui::Text("under the cursor: (%.1f, %.1f, %.1f) value %.4g%s%s", info.probePos.x, info.probePos.y,
                info.probePos.z, info.probeValue, info.probeLabel.empty() ? "" : ", ", info.probeLabel.c_str());
  ImGui::TextDisabled("same picture as:");
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(info.command.c_str());
  ImGui::PopTextWrapPos();
  if (ImGui::SmallButton("copy command")) ImGui::SetClipboardText(info.command.c_str());
  helpMarker(
      "The command carries the transfer functions in the line as their JSON (--tf and --tf2d take a file or the "
      "JSON itself) and names the volume by its full path, so it runs as printed from any folder. `vislab render "
      "--session S.json --print-command` prints this line for a saved session.");
  return req;
}

}  // namespace vislab::app
