#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "panels/panels.h"
#include "vislab/io/volume_io.h"
#include "vislab/volume/builtin.h"

namespace vislab::app {

namespace {
// A small file browser: the folder's entries with volume extensions, folders first.
bool fileBrowser(std::string& folder, std::string& chosen) {
  namespace fs = std::filesystem;
  bool picked = false;
  ImGui::InputText("folder", &folder);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "not a folder");
    return false;
  }
  ImGui::BeginChild("files", ImVec2(0, 160), true);
  if (ImGui::Selectable("..")) folder = fs::path(folder).parent_path().string();
  std::vector<fs::directory_entry> entries;
  for (const auto& e : fs::directory_iterator(folder, fs::directory_options::skip_permission_denied, ec)) entries.push_back(e);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    if (a.is_directory() != b.is_directory()) return a.is_directory();
    return a.path().filename() < b.path().filename();
  });
  static const char* exts[] = {".fld", ".nrrd", ".nhdr", ".nii", ".nii.gz", ".mha", ".mhd", ".vti", ".npy"};
  for (const auto& e : entries) {
    const std::string name = e.path().filename().string();
    if (e.is_directory(ec)) {
      if (ImGui::Selectable((name + "/").c_str())) folder = e.path().string();
      continue;
    }
    const std::string ext = io::detail::extensionOf(name);
    if (std::find(std::begin(exts), std::end(exts), ext) == std::end(exts)) continue;
    if (ImGui::Selectable(name.c_str())) {
      chosen = e.path().string();
      picked = true;
    }
  }
  ImGui::EndChild();
  return picked;
}
}  // namespace

VolumeRequests drawRaycasterPanel(RaycasterSettings& s, const VolumeInfo& info, RawLayout& raw) {
  VolumeRequests req;
  auto& g = s.render;
  // Volume: file browser, built-ins, path; loading with progress and cancel.
  std::string& folder = s.browseFolder;
  if (ImGui::Button("Open volume...")) ImGui::OpenPopup("Open volume");
  ImGui::SameLine();
  if (ImGui::BeginCombo("##builtin", "built-in", ImGuiComboFlags_NoPreview)) {
    for (const auto& n : volume::builtinNames())
      if (ImGui::Selectable(n.c_str())) req.load = "builtin:" + n + ":128";
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::Button("Raw...")) ImGui::OpenPopup("Open raw volume");
  if (ImGui::BeginPopup("Open raw volume")) {
    ImGui::InputText("file", &raw.path);
    ImGui::InputInt3("dims x y z", raw.dims);
    ImGui::Combo("voxel type", &raw.type, "uint8\0int8\0uint16\0int16\0uint32\0int32\0float32\0float64\0");
    ImGui::Checkbox("big-endian", &raw.bigEndian);
    ImGui::InputInt("header bytes", &raw.headerBytes);
    raw.headerBytes = std::max(0, raw.headerBytes);
    helpMarker("The voxels are read x fastest after `header bytes`; the file must hold dims x * y * z voxels of the type.");
    if (ImGui::Button("Load")) {
      req.loadRaw = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  ImGui::TextDisabled("or drop a file on the window");
  if (ImGui::BeginPopup("Open volume")) {
    std::string chosen;
    if (fileBrowser(folder, chosen)) {
      req.load = chosen;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (info.loading) {
    ImGui::ProgressBar(info.progress, ImVec2(-80, 0));
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) req.cancelLoad = true;
  }
  if (!info.error.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", info.error.c_str());
  if (info.loaded) {
    ImGui::TextWrapped("%s", info.path.c_str());
    ImGui::Text("%d x %d x %d, spacing %g %g %g, %s", info.dims.x, info.dims.y, info.dims.z, info.spacing.x, info.spacing.y,
                info.spacing.z, info.type.c_str());
    ImGui::Text("range [%g, %g]", info.minValue, info.maxValue);
    if (info.histogram && !info.histogram->empty()) {
      // Value histogram, log counts (the background's huge bin would flatten everything else).
      const auto& h = *info.histogram;
      double mx = 0.0;
      for (double c : h) mx = std::max(mx, std::log1p(c));
      const float w = ImGui::GetContentRegionAvail().x, ht = 50.0f;
      const ImVec2 p0 = ImGui::GetCursorScreenPos();
      ImDrawList* dl = ImGui::GetWindowDrawList();
      dl->AddRectFilled(p0, ImVec2(p0.x + w, p0.y + ht), IM_COL32(30, 30, 34, 255));
      const float bw = w / static_cast<float>(h.size());
      for (size_t i = 0; i < h.size(); ++i) {
        const float bh = mx > 0 ? static_cast<float>(std::log1p(h[i]) / mx) * ht : 0.0f;
        dl->AddRectFilled(ImVec2(p0.x + i * bw, p0.y + ht - bh), ImVec2(p0.x + (i + 1) * bw, p0.y + ht), IM_COL32(150, 150, 170, 255));
      }
      ImGui::Dummy(ImVec2(w, ht));
      ImGui::TextDisabled("value histogram (log counts)");
    }
  }
  ImGui::Separator();
  int backend = s.gpu ? 1 : 0;
  if (ImGui::Combo("backend", &backend, "CPU (core ray caster)\0GPU (shaders/raycast.frag)\0")) s.gpu = backend == 1;
  helpMarker("Both implement the same modes with the same names (sampleVolume, classify, shade, ...); a test holds "
             "their images against each other. The GPU shader hot-reloads when you edit it.");
  int mode = static_cast<int>(g.mode);
  if (ImGui::Combo("mode", &mode, "slicer\0MIP\0average\0iso-surface\0composite (1D TF)\0composite (2D TF)\0MIDA\0"))
    g.mode = static_cast<render::Mode>(mode);
  int interp = static_cast<int>(g.interpolation);
  if (ImGui::Combo("interpolation", &interp, "nearest\0trilinear\0tricubic (Catmull-Rom)\0"))
    g.interpolation = static_cast<volume::Interpolation>(interp);
  ImGui::SliderFloat("sample step", &g.step, 0.1f, 4.0f, "%.2f voxels", ImGuiSliderFlags_Logarithmic);
  helpMarker("Distance between samples along a ray. Opacity is corrected for the step (reference 1 voxel): "
             "a_i = 1 - (1 - a_tf)^step, so a smaller step does not brighten the picture.");
  ImGui::Checkbox("ray-start jitter", &g.jitter);
  helpMarker("A per-pixel offset in [0, step) along each ray removes wood-grain rings. On by default here; the "
             "command line uses it only with --jitter.");
  if (g.mode == render::Mode::Iso) {
    ImGui::SliderFloat("iso value", &g.isoValue, info.minValue, info.maxValue);
    ImGui::ColorEdit3("iso colour", &g.isoColor.x);
    ImGui::Checkbox("bisection", &g.bisection);
    helpMarker("Refine the first sample at or above the iso value between it and the previous sample, until "
               "|f - iso| < 0.01 or 16 halvings.");
  }
  if (g.mode == render::Mode::Mida) {
    ImGui::SliderFloat("gamma", &g.midaGamma, -1.0f, 1.0f);
    helpMarker("Bruckner and Groller 2009: -1 is compositing (DVR), 0 MIDA, +1 MIP.");
  }
  int shading = static_cast<int>(g.shading);
  if (ImGui::Combo("shading", &shading, "none\0Phong\0Gooch\0")) g.shading = static_cast<render::Shading>(shading);
  if (g.shading != render::Shading::None) {
    ImGui::SliderFloat("k_a", &g.material.x, 0.0f, 1.0f);
    ImGui::SliderFloat("k_d", &g.material.y, 0.0f, 1.0f);
    ImGui::SliderFloat("k_s", &g.material.z, 0.0f, 1.0f);
    ImGui::SliderFloat("alpha", &g.material.w, 1.0f, 200.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
    helpMarker("Course defaults: k_a 0.1, k_d 0.7, k_s 0.2, alpha 100, light at the eye.");
    if (g.shading == render::Shading::Gooch) {
      ImGui::SliderFloat("k_blue", &g.goochBlue, 0.0f, 1.0f);
      ImGui::SliderFloat("k_yellow", &g.goochYellow, 0.0f, 1.0f);
      ImGui::SliderFloat("Gooch alpha", &g.goochAlpha, 0.0f, 1.0f);
      ImGui::SliderFloat("Gooch beta", &g.goochBeta, 0.0f, 1.0f);
      helpMarker("Gooch et al. 1998: k_cool = (0, 0, k_blue) + alpha colour, k_warm = (k_yellow, k_yellow, 0) + beta "
                 "colour, mixed by (1 + N . L) / 2: surfaces facing the light are warm, facing away cool. Defaults "
                 "0.55, 0.3, 0.25, 0.5.");
      ImGui::SliderFloat("silhouette darkening", &g.goochEdge, 0.0f, 1.0f);
      helpMarker("Colour x min(1, |N . V| / edge): surfaces seen edge-on go dark, drawing outlines. 0 = off; 0.3 "
                 "gives thin lines.");
    }
    int scheme = g.gradientScheme == volume::GradientScheme::Central ? 0 : 1;
    if (ImGui::Combo("gradient", &scheme, "central differences\0intermediate differences\0"))
      g.gradientScheme = scheme ? volume::GradientScheme::Intermediate : volume::GradientScheme::Central;
  }
  const bool illustrated = g.boundaryK > 0.0f || g.silhouetteK > 0.0f || g.depthCueK > 0.0f;
  if (illustrated) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if ((g.mode == render::Mode::Composite || g.mode == render::Mode::Tf2d) && ImGui::TreeNode("Illustration (Rheingans and Ebert 2001)")) {
    ImGui::SliderFloat("boundary k_gs", &g.boundaryK, 0.0f, 20.0f);
    ImGui::SliderFloat("boundary k_ge", &g.boundaryExp, 0.1f, 4.0f);
    helpMarker("Opacity x (1 + k_gs (|grad| / max)^k_ge): material boundaries stand out. 0 = off.");
    ImGui::SliderFloat("silhouette k_ss", &g.silhouetteK, 0.0f, 20.0f);
    ImGui::SliderFloat("silhouette k_se", &g.silhouetteExp, 0.1f, 8.0f);
    helpMarker("Opacity x (1 + k_ss (1 - |N . V|)^k_se): surfaces seen edge-on stand out.");
    ImGui::SliderFloat("depth cue k_ds", &g.depthCueK, 0.0f, 1.0f);
    ImGui::SliderFloat("depth cue k_de", &g.depthCueExp, 0.1f, 4.0f);
    helpMarker("Colour mixed towards the background by k_ds depth^k_de: far parts fade.");
    ImGui::TreePop();
  }
  const bool aoModes = g.mode != render::Mode::Slicer && g.mode != render::Mode::Mip && g.mode != render::Mode::Average;
  if (aoModes && g.aoStrength > 0.0f) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (aoModes && ImGui::TreeNode("Ambient occlusion")) {
    ImGui::SliderFloat("AO strength", &g.aoStrength, 0.0f, 1.0f);
    helpMarker("Colour x (1 - strength x occlusion). Occlusion = the opacity a short ray collects, averaged over "
               "the sample directions (local ambient occlusion after Hernell et al. 2007 / Kroes et al. 2015). "
               "0 = off: the base modes cost nothing extra.");
    ImGui::SliderFloat("AO radius", &g.aoRadius, 1.0f, 32.0f, "%.0f voxels");
    ImGui::SliderInt("AO samples", &g.aoSamples, 1, 128);
    helpMarker("Directions per point, spread evenly over the sphere. The occlusion grid is computed once per "
               "transfer function, radius and sample count, on a coarse grid (at most 64 points per axis).");
    if (info.aoComputing) {
      ImGui::ProgressBar(info.aoProgress, ImVec2(-1, 0), "computing occlusion");
    } else if (info.aoDims.x > 0) {
      ImGui::TextDisabled("occlusion grid %d x %d x %d, %.0f ms", info.aoDims.x, info.aoDims.y, info.aoDims.z, info.aoMs);
    }
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("Crop box and clipping plane")) {
    const char* axes[] = {"crop x", "crop y", "crop z"};
    for (int k = 0; k < 3; ++k) ImGui::DragFloatRange2(axes[k], &g.cropMin[k], &g.cropMax[k], 0.005f, 0.0f, 1.0f, "%.2f", "%.2f");
    ImGui::Checkbox("clipping plane", &g.clip);
    helpMarker("Removes the side the normal points to, beyond `offset` voxels from the centre.");
    if (g.clip) {
      ImGui::DragFloat3("normal", &g.clipNormal.x, 0.01f, -1.0f, 1.0f);
      ImGui::DragFloat("offset", &g.clipOffset, 0.5f);
    }
    if (ImGui::SmallButton("reset cut")) {
      g.cropMin = glm::vec3(0.0f);
      g.cropMax = glm::vec3(1.0f);
      g.clip = false;
    }
    ImGui::TreePop();
  }
  ImGui::SliderFloat("resolution", &s.resolutionScale, 0.25f, 2.0f, "%.2fx");
  helpMarker("Render resolution relative to the view. While you drag, the view renders at the lower "
             "'interactive' scale and refines when you stop.");
  ImGui::SliderFloat("interactive", &s.interactiveScale, 0.1f, 1.0f, "%.2fx");
  ImGui::SliderFloat("drag target", &s.dragFps, 0.0f, 60.0f, s.dragFps > 0.0f ? "%.0f fps" : "off");
  helpMarker("While you drag, the resolution drops below 'interactive' as far as the last renders say is needed "
             "for this many updates per second (0: the interactive scale alone).");
  ImGui::Checkbox("coarser step while dragging", &s.dragCoarseStep);
  helpMarker("While you drag, the CPU ray caster samples at twice the step (opacity-corrected, so the picture "
             "keeps its brightness): half the samples, so a finer preview at the same rate.");
  ImGui::Checkbox("orthographic", &s.ortho);
  ImGui::SameLine();
  if (ImGui::Button("reset camera")) {
    s.azimuth = 30.0f;
    s.elevation = 20.0f;
    s.zoom = 1.0f;
  }
  ImGui::Text("%.0f ms at %d x %d", info.renderMs, info.renderSize.x, info.renderSize.y);
  if (info.probeHit)
    ImGui::Text("under the cursor: (%.1f, %.1f, %.1f) value %.4g", info.probePos.x, info.probePos.y, info.probePos.z,
                info.probeValue);
  ImGui::TextDisabled("same picture as:");
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(info.command.c_str());
  ImGui::PopTextWrapPos();
  if (ImGui::SmallButton("copy command")) ImGui::SetClipboardText(info.command.c_str());
  howItWorks(helpText("Raycaster"));
  return req;
}

}  // namespace vislab::app
