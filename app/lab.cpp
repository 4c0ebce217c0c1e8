// The lab's window and frame loop, in the shape of Dear ImGui's example_glfw_opengl3.
#include "lab.h"

#include "raycaster_fields.h"

#include "gl/gl.h"  // glad before GLFW (GLFW must not pull in the system gl.h first)
// clang-format off
#include <GLFW/glfw3.h>
// clang-format on
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <imgui_stdlib.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "gl/shader_watcher.h"
#include "panels/panels.h"
#include "state.h"
#include "views/compare_view.h"
#include "views/field2d_view.h"
#include "views/heightplot_view.h"
#include "views/shadertoy_view.h"
#include "views/view.h"
#include "views/volume_view.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"
#include "vislab/io/volume_io.h"
#include "vislab/isolines/export.h"
#include "vislab/isolines/polyline.h"
#include "vislab/util/error.h"
#include "vislab/util/history.h"

namespace vislab::app {

namespace {

constexpr float kPanelWidth = 380.0f;

// What the 2D pipeline made of the live field this frame, for one side of a comparison.
struct FieldFrame {
  field::ScalarGrid shown;  // processed field of the 2D view
  field::Range shownRange;
  bool rangeForced = false;
  field::ScalarGrid isoSource;                            // the field the isolines were computed from
  std::vector<isolines::Level> isoLevels;                 // this frame's isolines
  std::vector<std::vector<isolines::Polyline>> isoLines;  // stitched, per level
  size_t isoSegments = 0;
  float isoMs = 0.0f;
};

// The B side's views (made when a comparison starts): the same kinds as A's, drawing B's settings.
struct SideViews {
  std::unique_ptr<Field2DView> field2d;
  std::unique_ptr<HeightplotView> heightplot;
  std::unique_ptr<VolumeView> volume;
  std::unique_ptr<ShadertoyView> shadertoy;
};

// Everything that lives for one run of the GUI besides the saved settings.
struct Lab {
  const LabOptions& opt;
  GLFWwindow* window = nullptr;
  AppState state;
  std::string message;  // last error or notice for the status line
  smoke::SmokeSolver solver;
  FieldFrame fa, fb;  // the 2D pipeline's output for A and B
  gl::ShaderWatcher watcher;
  std::unique_ptr<Field2DView> field2d;
  std::unique_ptr<ShadertoyView> shadertoy;
  std::unique_ptr<HeightplotView> heightplot;
  std::unique_ptr<VolumeView> volume;
  SideViews sideB;                       // B's views, made when a comparison starts
  std::unique_ptr<CompareView> compare;  // composes A and B
  std::string aVolume, aShader;          // what A's views have been asked to load
  std::string bVolume, bShader;          // what B's views have been asked to load
  bool wipeDragging = false;
  bool cursorValid = false;    // one cursor shared by the 2D view and the height plot
  glm::vec2 cursorCell{0.0f};  // grid cell (fractional; int() is the cell) last hovered in either
  TfEditorState tfEditor;
  ShaderEditorState shaderEditor;
  RawLayout rawLayout;
  VolumeInfo volumeInfo;
  std::vector<std::string> dropped;  // files dropped on the window this frame
  History<std::string> history;      // undo/redo over every settings change (session JSON snapshots)
  bool showShortcuts = false;
  std::string screenshotPath = "screenshot.png";
  bool screenshotDialog = false, screenshotViewOnly = false, screenshotPending = false, screenshotDouble = false;
  double labTime = 0.0, simAccumulator = 0.0;
  int frame = 0;
  float fps = 0.0f, sps = 0.0f;
  long stepsInWindow = 0;
  double rateWindowStart = 0.0;
  int framesInWindow = 0;
  ViewInput viewInput;
  glm::ivec2 viewSize{640, 480};
  std::vector<std::string> recent;  // recently opened files, newest first (File > Open recent)
  std::string recentPath;           // where the list is kept ("" for offline runs)
  bool sessionDialog = false, sessionSave = false;
  std::string sessionPath = "session.json";

  explicit Lab(const LabOptions& o) : opt(o) {}
};

// Where the lab keeps the last session: $XDG_CONFIG_HOME/vislab (or ~/.config/vislab)/last-session.json.
// Offline runs (--frames), an explicit --session and VISLAB_NO_AUTOSAVE=1 neither restore nor save it.
std::string autosavePath(const LabOptions& opt) {
  if (opt.frames > 0 || !opt.session.empty() || std::getenv("VISLAB_NO_AUTOSAVE")) return {};
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  if (!xdg && !home) return {};
  const std::filesystem::path dir =
      xdg ? std::filesystem::path(xdg) / "vislab" : std::filesystem::path(home) / ".config" / "vislab";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  return ec ? std::string() : (dir / "last-session.json").string();
}

// The recent-files list lives next to the last session (recent.json), for interactive runs only.
void loadRecent(Lab& lab) {
  const std::string last = autosavePath(lab.opt);
  if (last.empty()) return;
  lab.recentPath = (std::filesystem::path(last).parent_path() / "recent.json").string();
  try {
    const auto bytes = io::readFileBytes(lab.recentPath);
    const auto j = nlohmann::json::parse(std::string(bytes.begin(), bytes.end()));
    if (j.contains("recent") && j["recent"].is_array())
      for (const auto& p : j["recent"])
        if (p.is_string() && lab.recent.size() < 8) lab.recent.push_back(p.get<std::string>());
  } catch (const std::exception&) {
    // no list yet, or an unreadable one: start empty (it is rewritten on the next open)
  }
}

void rememberFile(Lab& lab, const std::string& path) {
  if (path.empty() || path.rfind("builtin:", 0) == 0) return;
  std::error_code ec;
  const auto abs = std::filesystem::absolute(path, ec);
  lab.recent = addRecent(lab.recent, ec ? path : abs.lexically_normal().string());
  if (lab.recentPath.empty()) return;
  try {
    const std::string text = nlohmann::json{{"recent", lab.recent}}.dump(2) + "\n";
    io::writeFileAtomic(lab.recentPath, text.data(), text.size());
  } catch (const std::exception& e) {
    lab.message = std::string("error: ") + e.what();
  }
}

// Keeps a side's views loaded with the files its settings name: a panel, a dropped file, an opened session
// and undo all just change the settings.
void syncFiles(Lab& lab, VolumeView& volume, ShadertoyView& toy, ViewSettings& vs, std::string& loadedVolume,
               std::string& loadedShader) {
  if (loadedVolume != vs.raycaster.volume) {
    loadedVolume = vs.raycaster.volume;
    volume.requestLoad(loadedVolume);
  }
  toy.setChannels(vs.shadertoy.channels);
  if (loadedShader != vs.shadertoy.file) {
    loadedShader = vs.shadertoy.file;
    toy.setFile(loadedShader, lab.watcher, lab.labTime);
    for (const auto& [k, name] : toy.channelHints())  // what the shader asks for, where nothing is bound
      if (vs.shadertoy.channels[k].source == ChannelSource::None)
        channelSourceFromName(name, vs.shadertoy.channels[k].source);
  }
  toy.setToggles(vs.shadertoy.toggles);
}

void applyOptions(Lab& lab) {
  auto& s = lab.state;
  if (const std::string last = autosavePath(lab.opt); !last.empty() && std::filesystem::exists(last)) {
    try {
      std::vector<std::string> warnings;
      AppState restored;
      loadSession(last, restored, warnings);  // an older or newer session: defaults for what it lacks
      s = restored;
      lab.message = "restored the last session";
    } catch (const std::exception& e) {
      lab.message = std::string("error: ") + e.what() + " (starting with defaults)";
    }
  }
  if (!lab.opt.session.empty()) {
    std::vector<std::string> warnings;
    loadSession(lab.opt.session, s, warnings);  // throws: a bad --session is a command-line error
    for (const auto& w : warnings) std::cerr << "warning: " << lab.opt.session << ": " << w << "\n";
    lab.sessionPath = lab.opt.session;
  }
  if (!lab.opt.view.empty() && !viewFromName(lab.opt.view, s.view))
    throw Error("--view " + lab.opt.view, "choose field2d, heightplot, volume or shadertoy");
  if (!lab.opt.shadertoy.empty()) {
    s.shadertoy.file = lab.opt.shadertoy;
    if (lab.opt.view.empty()) s.view = ViewKind::ShaderToy;
  }
  if (!lab.opt.volume.empty()) s.raycaster.volume = lab.opt.volume;
  lab.solver.setParams(s.simulation.params);
}

void simulate(Lab& lab, double dt) {
  auto& sim = lab.state.simulation;
  lab.solver.setParams(sim.params);
  if (!sim.running) return;
  lab.simAccumulator += dt * sim.stepsPerSecond;
  int n = 0;
  while (lab.simAccumulator >= 1.0 && n < 8) {  // at most 8 steps a frame: a slow frame never snowballs
    if (sim.autoStir) smoke::scriptedStir(lab.solver, lab.solver.steps());
    lab.solver.step();
    lab.simAccumulator -= 1.0;
    ++n;
  }
  if (lab.simAccumulator > 1.0) lab.simAccumulator = 0.0;
  lab.stepsInWindow += n;
}

// The shown field of one side: the simulation's field through that side's preprocessing; the colormap's
// range follows it when asked to.
void updateShownField(const smoke::SmokeSolver& solver, smoke::SmokeField field, ViewSettings& vs, FieldFrame& f) {
  const auto r = filters::preprocess(solver.scalarField(field), vs.preprocessing);
  f.shown = r.field;
  f.shownRange = field::finiteRange(f.shown);
  f.rangeForced = r.forcedRange.has_value();
  auto& m = vs.colormap.mapping;
  if (r.forcedRange) {
    m.clampMin = r.forcedRange->min;
    m.clampMax = r.forcedRange->max;
  } else if (vs.colormap.autoRange) {
    m.clampMin = f.shownRange.min;
    m.clampMax = std::max(f.shownRange.max, f.shownRange.min + 1e-6f);
  }
}

// A field of the simulation by source, or the shown (preprocessed) field.
const field::ScalarGrid& sourceField(const smoke::SmokeSolver& solver, const FieldFrame& f, IsolineSource src,
                                     field::ScalarGrid& storage) {
  if (src == IsolineSource::Shown) return f.shown;
  const smoke::SmokeField k = src == IsolineSource::Density             ? smoke::SmokeField::Density
                              : src == IsolineSource::VelocityMagnitude ? smoke::SmokeField::VelocityMagnitude
                                                                        : smoke::SmokeField::ForceMagnitude;
  storage = solver.scalarField(k);
  return storage;
}

void updateIsolines(const smoke::SmokeSolver& solver, ViewSettings& vs, FieldFrame& f) {
  IsolineSettings& is = vs.isolines;
  if (is.useColormapRange) {  // follow the colormap's range every frame, panel open or not
    is.rangeMin = vs.colormap.mapping.clampMin;
    is.rangeMax = vs.colormap.mapping.clampMax;
  }
  f.isoLevels.clear();
  f.isoLines.clear();
  f.isoSegments = 0;
  if (!is.enabled) return;
  const auto t0 = std::chrono::steady_clock::now();
  field::ScalarGrid storage;
  f.isoSource = sourceField(solver, f, is.source, storage);
  isolines::Options opt;
  opt.placement = is.placement;
  opt.decider = is.decider;
  opt.periodic = true;  // the smoke grid wraps
  for (float v : isolines::isolineLevels(is.count, is.rangeMin, is.rangeMax)) {
    f.isoLevels.push_back({v, isolines::marchingSquares(f.isoSource, v, opt)});
    f.isoSegments += f.isoLevels.back().segments.size();
    f.isoLines.push_back(isolines::stitch(f.isoLevels.back().segments));
  }
  f.isoMs = std::chrono::duration<float, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void exportIsolines(Lab& lab) {
  const std::string& path = lab.state.isolines.exportPath;
  try {
    const bool svg = path.size() >= 4 && path.compare(path.size() - 4, 4, ".svg") == 0;
    std::string text;
    if (svg) {
      const auto& cm = lab.state.colormap;
      const auto table = color::colormapTable(cm.kind, cm.numColors, cm.custom);
      std::vector<std::string> colors;
      for (const auto& l : lab.fa.isoLevels) {
        const color::Rgb c = lab.state.isolines.colorByValue ? color::mapValue(cm.mapping, table, l.value)
                                                             : color::Rgb{0.1f, 0.1f, 0.1f};
        char b[8];
        std::snprintf(b, sizeof b, "#%02x%02x%02x", int(c.r * 255), int(c.g * 255), int(c.b * 255));
        colors.push_back(b);
      }
      text = isolines::toSvg(lab.fa.isoLevels, lab.fa.shown.width, lab.fa.shown.height, colors);
    } else {
      text = isolines::toJson(lab.fa.isoLevels);
    }
    io::writeFileAtomic(path, text.data(), text.size());
    lab.message = "wrote " + path;
  } catch (const std::exception& e) {
    lab.message = std::string("error: ") + e.what();
  }
}

// Draws one side's stitched isolines over its 2D view image (ImGui draw list: any width, labels). origin is
// where that side's picture starts on screen; clip limits the drawing (the wipe's half).
void drawIsolineOverlay(const FieldFrame& f, const Field2DView& view, const IsolineSettings& is,
                        const ColormapSettings& cm, ImVec2 origin, ImVec2 clipMin, ImVec2 clipMax) {
  if (f.isoLines.empty() || f.shown.empty()) return;
  const glm::ivec4 vp = view.viewport();
  const float fbH = static_cast<float>(view.target().height());
  const float sx = vp.z / static_cast<float>(f.shown.width), sy = vp.w / static_cast<float>(f.shown.height);
  // Sample (x, y) is the centre of texel (x, y); the image's y runs down.
  auto toScreen = [&](glm::vec2 p) {
    return ImVec2(origin.x + vp.x + (p.x + 0.5f) * sx, origin.y + fbH - vp.y - (p.y + 0.5f) * sy);
  };
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 a(std::max(clipMin.x, origin.x + vp.x), std::max(clipMin.y, origin.y + fbH - vp.y - vp.w));
  const ImVec2 b(std::min(clipMax.x, origin.x + vp.x + vp.z), std::min(clipMax.y, origin.y + fbH - vp.y));
  if (a.x >= b.x || a.y >= b.y) return;
  dl->PushClipRect(a, b, true);
  const auto table = color::colormapTable(cm.kind, cm.numColors, cm.custom);
  std::vector<ImVec2> pts;
  for (size_t k = 0; k < f.isoLines.size(); ++k) {
    const color::Rgb c = is.colorByValue ? color::mapValue(cm.mapping, table, f.isoLevels[k].value) : is.color;
    const ImU32 col = ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f));
    for (const auto& line : f.isoLines[k]) {
      pts.clear();
      for (const auto& p : line.points) pts.push_back(toScreen(p));
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), col, line.closed ? ImDrawFlags_Closed : 0,
                      is.lineWidth);
    }
    if (!is.labels) continue;
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", f.isoLevels[k].value);
    const ImVec2 ts = ImGui::CalcTextSize(text);
    for (const auto& lp : isolines::placeLabels(f.isoLines[k], 4.0f * ts.x / sx, 1.2f * ts.x / sx, 1.4f * ts.y / sy)) {
      const ImVec2 at = toScreen(lp.center);
      dl->AddRectFilled(ImVec2(at.x - ts.x / 2 - 2, at.y - ts.y / 2), ImVec2(at.x + ts.x / 2 + 2, at.y + ts.y / 2),
                        IM_COL32(0, 0, 0, 160), 3.0f);
      dl->AddText(ImVec2(at.x - ts.x / 2, at.y - ts.y / 2), col, text);
    }
  }
  dl->PopClipRect();
}

ViewInput sideInput(const Lab& lab, ViewInput in);
bool comparing(const Lab& lab);

void stirFromMouse(Lab& lab) {
  const ViewInput in = sideInput(lab, lab.viewInput);
  if (!in.hovered || !in.leftDown || lab.state.view != ViewKind::Field2D) return;
  glm::vec2 cell;
  const int n = lab.solver.dim();
  if (!lab.field2d->cellAt(in.mouse, n, n, cell)) return;
  const float dx = in.mouseDelta.x, dy = -in.mouseDelta.y;  // screen y down, grid y up
  if (dx == 0.0f && dy == 0.0f) return;
  lab.state.simulation.autoStir = false;  // the user stirs now
  lab.solver.stir(static_cast<int>(cell.x), static_cast<int>(cell.y), dx, dy);
}

// Applies an undo/redo snapshot; the clock and the demo stirring are not part of an edit.
void restoreSnapshot(Lab& lab, const std::string& json) {
  std::vector<std::string> w;
  try {
    AppState next = lab.state;
    sessionFromJson(json, "history", next, w);
    next.shadertoy.time = lab.state.shadertoy.time;
    next.simulation.autoStir = lab.state.simulation.autoStir;
    lab.state = next;
  } catch (const std::exception&) {
  }
}

// Undo/redo (Ctrl+Z / Ctrl+Y), space pauses the simulation, R resets the camera of the view, F1 lists
// the shortcuts; only when ImGui does not want the keyboard (a text field has focus).
void handleKeys(Lab& lab) {
  const ImGuiIO& io = ImGui::GetIO();
  auto restore = [&](const std::string& json) { restoreSnapshot(lab, json); };
  if (!io.WantCaptureKeyboard) {
    if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z)) && lab.history.canUndo())
      restore(lab.history.undo());
    if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y)) && lab.history.canRedo())
      restore(lab.history.redo());
    if (!io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space)))
      lab.state.simulation.running = !lab.state.simulation.running;
    if (!io.KeyCtrl && ImGui::IsKeyPressed('R')) {
      if (lab.state.view == ViewKind::HeightPlot) lab.state.heightplot.camera = HeightplotSettings{}.camera;
      if (lab.state.view == ViewKind::Volume) {
        lab.state.raycaster.azimuth = 30.0f;
        lab.state.raycaster.elevation = 20.0f;
        lab.state.raycaster.zoom = 1.0f;
      }
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_F1)) lab.showShortcuts = !lab.showShortcuts;
  }
  // A settings change becomes one undo step once the mouse is released (a drag is one step).
  // Values that follow the data or the clock every frame are not user edits: leave them out.
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
    AppState snap = lab.state;
    snap.simulation.autoStir = false;
    for (ViewSettings* side : {static_cast<ViewSettings*>(&snap), &snap.b}) {  // A and B alike
      side->shadertoy.time = 0.0f;
      if (side->colormap.autoRange) side->colormap.mapping.clampMin = side->colormap.mapping.clampMax = 0.0f;
      if (side->isolines.useColormapRange) side->isolines.rangeMin = side->isolines.rangeMax = 0.0f;
    }
    lab.history.record(sessionToJson(snap));
  }
}

void drawShortcuts(Lab& lab) {
  if (!lab.showShortcuts) return;
  ImGui::SetNextWindowPos(ImVec2(420, 60), ImGuiCond_Appearing);
  ImGui::Begin("Shortcuts (F1)", &lab.showShortcuts, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::TextUnformatted(
      "Ctrl+Z / Ctrl+Y   undo / redo any settings change\n"
      "Space             pause or run the simulation\n"
      "R                 reset the camera (height plot, volume)\n"
      "F1                this list\n"
      "Mouse             drag on the 2D field stirs it; in 3D views left drag rotates,\n"
      "                  right drag pans (height plot) or zooms (volume), wheel zooms\n"
      "Drop a file       a volume, a .glsl ShaderToy shader or a .json session");
  ImGui::End();
}

void drawScreenshotDialog(Lab& lab) {
  if (lab.screenshotDialog) {
    ImGui::OpenPopup("Save screenshot");
    lab.screenshotDialog = false;
  }
  if (!ImGui::BeginPopupModal("Save screenshot", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::InputText("path (.png)", &lab.screenshotPath);
  ImGui::Checkbox("view only (not the whole window)", &lab.screenshotViewOnly);
  ImGui::BeginDisabled(!lab.screenshotViewOnly);
  ImGui::Checkbox("2x resolution", &lab.screenshotDouble);
  ImGui::EndDisabled();
  helpMarker(
      "The view renders once more at twice its size for the picture (for figures in papers). The "
      "isolines and labels drawn over the 2D view are in window screenshots only.");
  if (ImGui::Button("Save")) {
    lab.screenshotPending = true;  // written after this frame is drawn
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void drawMenuBar(Lab& lab) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open session...")) {
      lab.sessionDialog = true;
      lab.sessionSave = false;
    }
    if (ImGui::MenuItem("Save session...")) {
      lab.sessionDialog = true;
      lab.sessionSave = true;
    }
    if (ImGui::BeginMenu("Open recent", !lab.recent.empty())) {
      for (const auto& f : lab.recent)
        if (ImGui::MenuItem(f.c_str())) lab.dropped.push_back(f);  // opened like a dropped file, next frame
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save screenshot...")) lab.screenshotDialog = true;
    if (ImGui::MenuItem("Quit")) glfwSetWindowShouldClose(lab.window, 1);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, lab.history.canUndo())) restoreSnapshot(lab, lab.history.undo());
    if (ImGui::MenuItem("Redo", "Ctrl+Y", false, lab.history.canRedo())) restoreSnapshot(lab, lab.history.redo());
    if (ImGui::MenuItem("Shortcuts", "F1")) lab.showShortcuts = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    for (int v = 0; v < 4; ++v)
      if (ImGui::MenuItem(viewName(static_cast<ViewKind>(v)), nullptr, lab.state.view == static_cast<ViewKind>(v)))
        lab.state.view = static_cast<ViewKind>(v);
    ImGui::EndMenu();
  }
  if (!lab.message.empty()) ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.4f, 1.0f), "%s", lab.message.c_str());
  ImGui::EndMainMenuBar();
}

void drawSessionDialog(Lab& lab) {
  if (lab.sessionDialog) {
    ImGui::OpenPopup("Session file");
    lab.sessionDialog = false;
  }
  if (!ImGui::BeginPopupModal("Session file", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::InputText("path", &lab.sessionPath);
  if (ImGui::Button(lab.sessionSave ? "Save" : "Open")) {
    try {
      if (lab.sessionSave) {
        saveSession(lab.sessionPath, lab.state);
        lab.message = "saved " + lab.sessionPath;
        rememberFile(lab, lab.sessionPath);
      } else {
        AppState next = lab.state;
        std::vector<std::string> warnings;
        loadSession(lab.sessionPath, next, warnings);
        lab.state = next;
        lab.message = warnings.empty() ? "opened " + lab.sessionPath : warnings.front();
        rememberFile(lab, lab.sessionPath);
      }
    } catch (const std::exception& e) {
      lab.message = std::string("error: ") + e.what();  // the GUI keeps running with its previous state
    }
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

// One side's views: A's are the lab's own, B's are made when a comparison starts.
struct SideRefs {
  Field2DView* field2d;
  HeightplotView* heightplot;
  VolumeView* volume;
  ShadertoyView* shadertoy;
};
SideRefs sideA(Lab& lab) {
  return {lab.field2d.get(), lab.heightplot.get(), lab.volume.get(), lab.shadertoy.get()};
}
SideRefs sideB(Lab& lab) {
  auto& b = lab.sideB;
  return {b.field2d.get(), b.heightplot.get(), b.volume.get(), b.shadertoy.get()};
}
bool comparing(const Lab& lab) {
  return lab.state.compare.enabled && lab.sideB.field2d && lab.compare;
}

// Makes B's views (once) and keeps B's volume and shader file loaded as B's settings say.
void ensureSideB(Lab& lab) {
  auto& b = lab.sideB;
  ViewSettings& vs = lab.state.b;
  if (!b.field2d) {
    b.field2d = std::make_unique<Field2DView>(lab.opt.shaderRoot);
    b.heightplot = std::make_unique<HeightplotView>(lab.opt.shaderRoot);
    b.volume = std::make_unique<VolumeView>(lab.opt.shaderRoot, &lab.watcher);
    b.volume->setBlocking(lab.opt.frames > 0);
    b.shadertoy = std::make_unique<ShadertoyView>(lab.opt.shaderRoot);
    lab.compare = std::make_unique<CompareView>(lab.opt.shaderRoot);
    lab.watcher.watch(&b.field2d->program(), lab.labTime);
    lab.watcher.watch(&b.heightplot->program(), lab.labTime);
    lab.watcher.watch(&b.heightplot->lineProgram(), lab.labTime);
    lab.watcher.watch(&lab.compare->program(), lab.labTime);
  }
  syncFiles(lab, *b.volume, *b.shadertoy, vs, lab.bVolume, lab.bShader);
}

void updateVolumeInfo(Lab& lab) {
  VolumeInfo& vi = lab.volumeInfo;
  // The panels show the side they edit.
  const bool editB = comparing(lab) && lab.state.compare.editB;
  VolumeView& volume = editB ? *lab.sideB.volume : *lab.volume;
  const RaycasterSettings& rs = editB ? lab.state.b.raycaster : lab.state.raycaster;
  const auto st = volume.loadStatus();
  vi.loading = st.loading;
  vi.progress = st.progress;
  vi.error = st.error;
  const VolumeScene* sc = volume.scene();
  vi.loaded = sc != nullptr;
  if (sc) {
    vi.path = sc->path;
    vi.dims = sc->volume.dims;
    vi.spacing = sc->volume.spacing;
    vi.type = sc->volume.type;
    vi.minValue = sc->volume.minValue;
    vi.maxValue = sc->volume.maxValue;
    vi.maxGradient = sc->gradients.maxMagnitude;
    vi.histogram = &sc->histogram.counts;
    vi.histogram2dTexture = reinterpret_cast<void*>(static_cast<intptr_t>(volume.histogram2dTexture()));
    vi.histogramSecondTexture = reinterpret_cast<void*>(static_cast<intptr_t>(volume.histogramSecondTexture()));
    vi.maxSecond = sc->second.maxAbs;
  }
  const auto ao = volume.occlusionStatus();
  vi.aoComputing = ao.computing;
  vi.aoProgress = ao.progress;
  vi.aoMs = ao.ms;
  vi.aoDims = ao.dims;
  vi.renderMs = volume.lastRenderMs();
  vi.renderSize = volume.lastRenderSize();
  const glm::ivec2 size =
      comparing(lab) ? CompareView::sideSize(lab.state.compare.layout, lab.viewSize.x, lab.viewSize.y) : lab.viewSize;
  vi.command = renderCommand(rs, size.x, size.y);
  vi.probeHit = lab.state.view == ViewKind::Volume && lab.viewInput.hovered &&
                volume.probe(rs, sideInput(lab, lab.viewInput).mouse, size.x, size.y, vi.probePos, vi.probeValue);
}

// Files dropped on the window: a session, a ShaderToy shader, or a volume.
void handleDrops(Lab& lab) {
  for (const std::string& f : lab.dropped) {
    const std::string ext = io::detail::extensionOf(f);
    if (ext == ".json") {
      try {
        std::vector<std::string> warnings;
        AppState next = lab.state;
        loadSession(f, next, warnings);
        lab.state = next;
        lab.message = "opened " + f;
      } catch (const std::exception& e) {
        lab.message = std::string("error: ") + e.what();
      }
    } else if (ext == ".glsl" || ext == ".frag") {
      lab.state.shadertoy.file = f;  // syncFiles loads it
      lab.state.view = ViewKind::ShaderToy;
    } else {
      lab.state.raycaster.volume = f;
      lab.state.view = ViewKind::Volume;
    }
    rememberFile(lab, f);
  }
  lab.dropped.clear();
}

void drawPanels(Lab& lab) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(vp->WorkPos);
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, vp->WorkSize.y));
  ImGui::Begin("Panels", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  auto& s = lab.state;
  int view = static_cast<int>(s.view);
  if (ImGui::Combo("view", &view, "field2d\0heightplot\0volume\0shadertoy\0")) s.view = static_cast<ViewKind>(view);
  if (s.compare.enabled) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("Compare")) {
    const auto req = drawComparePanel(
        s.compare, s.compare.enabled ? settingsDifferences(s, s.b, s.view) : std::vector<std::string>{});
    if (req.start || req.copyAToB) s.b = static_cast<const ViewSettings&>(s);
    if (req.swap) std::swap(static_cast<ViewSettings&>(s), s.b);
    if (s.compare.enabled) ensureSideB(lab);
  }
  // While B is edited, the panels below draw B's settings and drive B's views (swapped back at the end).
  const bool editB = comparing(lab) && s.compare.editB;
  if (editB) std::swap(static_cast<ViewSettings&>(s), s.b);
  const SideRefs side = editB ? sideB(lab) : sideA(lab);
  FieldFrame& frame = editB ? lab.fb : lab.fa;
  if (editB) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "editing B");
  // Open the panels of the view the lab starts in.
  // A 2D-TF session opens its editor (with the histogram projections) instead of the Raycaster panel.
  const bool tf2dFirst = s.view == ViewKind::Volume && s.raycaster.render.mode == render::Mode::Tf2d;
  const bool volumeFirst = s.view == ViewKind::Volume && !tf2dFirst;
  const bool fieldFirst = s.view == ViewKind::Field2D || s.view == ViewKind::HeightPlot;
  ImGui::SetNextItemOpen(fieldFirst, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("Simulation")) {
    const SimulationStatus st{lab.solver.steps(), lab.sps, lab.fps};
    const auto req = drawSimulationPanel(s.simulation, st);
    if (req.reset) lab.solver.reset();
    if (req.singleStep) lab.solver.step();
  }
  if (ImGui::CollapsingHeader("Preprocessing")) drawPreprocessingPanel(s.preprocessing);
  ImGui::SetNextItemOpen(fieldFirst, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("Colormap")) drawColormapPanel(s.colormap, frame.shownRange, frame.rangeForced);
  if (ImGui::CollapsingHeader("Height plot")) drawHeightplotPanel(s.heightplot);
  if (ImGui::CollapsingHeader("Isolines")) {
    const IsolineStatus st{frame.isoSegments, frame.isoMs, {s.colormap.mapping.clampMin, s.colormap.mapping.clampMax}};
    if (drawIsolinesPanel(s.isolines, st).exportFile) exportIsolines(lab);
  }
  ImGui::SetNextItemOpen(volumeFirst, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("Raycaster")) {
    const auto req = drawRaycasterPanel(s.raycaster, lab.volumeInfo, lab.rawLayout);
    if (req.loadRaw) {
      const RawLayout& r = lab.rawLayout;
      side.volume->requestLoadRaw(r.path, {r.dims[0], r.dims[1], r.dims[2]}, static_cast<io::VoxelType>(r.type),
                                  r.bigEndian, static_cast<size_t>(r.headerBytes));
      s.view = ViewKind::Volume;
    }
    if (!req.load.empty()) {
      s.raycaster.volume = req.load;  // syncFiles loads it
      rememberFile(lab, req.load);
      s.view = ViewKind::Volume;
    }
    if (req.cancelLoad) side.volume->cancelLoad();
  }
  ImGui::SetNextItemOpen(volumeFirst, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("Transfer function"))
    drawTransferFunctionPanel(s.raycaster, lab.volumeInfo, lab.tfEditor, lab.message);
  ImGui::SetNextItemOpen(tf2dFirst, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("2D transfer function")) drawTf2dPanel(s.raycaster, lab.volumeInfo, lab.message);
  ImGui::SetNextItemOpen(s.view == ViewKind::ShaderToy, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("ShaderToy")) {
    ShadertoyStatus st;
    auto* program = side.shadertoy->program();
    st.error = (program ? program->error() : std::string()) + side.shadertoy->passErrors();
    st.annotations = &side.shadertoy->annotations();
    st.inspected = s.view == ViewKind::ShaderToy && lab.viewInput.hovered &&
                   side.shadertoy->inspect(sideInput(lab, lab.viewInput).mouse, st.pixel);
    st.generatedSource = side.shadertoy->generatedSource();
    st.shaderRoot = lab.opt.shaderRoot;
    const auto req = drawShadertoyPanel(s.shadertoy, st, lab.shaderEditor);
    if (req.loadFile) {
      side.shadertoy->setFile(s.shadertoy.file, lab.watcher, lab.labTime);
      side.shadertoy->setToggles(s.shadertoy.toggles);
      (editB ? lab.bShader : lab.aShader) = s.shadertoy.file;
      rememberFile(lab, s.shadertoy.file);
    }
    if (req.togglesChanged) side.shadertoy->setToggles(s.shadertoy.toggles);
    if (req.resetTime) s.shadertoy.time = 0.0f;
  }
  if (ImGui::CollapsingHeader("Shader log")) {
    std::vector<std::string> failing;
    for (const auto* p : lab.watcher.failing()) failing.push_back(p->name());
    if (drawShaderLogPanel(lab.watcher.log(), failing)) lab.watcher.rebuildAll(lab.labTime);
  }
  if (editB) {
    std::swap(static_cast<ViewSettings&>(s), s.b);
    shareCameraAndTime(s.b, s);  // a camera or time B's panels changed is the shared one
  }
  ImGui::End();
}

// One side's picture of the current view.
SidePicture sidePicture(const Lab& lab, const SideRefs& v) {
  switch (lab.state.view) {
    case ViewKind::ShaderToy:
      return {v.shadertoy->target().colorTexture(), true};
    case ViewKind::HeightPlot:
      return {v.heightplot->target().colorTexture(), true};
    case ViewKind::Volume:
      return {v.volume->texture(), v.volume->textureFlipped()};
    default:
      return {v.field2d->target().colorTexture(), true};
  }
}

// What the view window shows: A's picture, or the composition of A and B.
SidePicture currentPicture(Lab& lab) {
  if (comparing(lab)) return {lab.compare->target().colorTexture(), true};
  return sidePicture(lab, sideA(lab));
}

// The view pixel under the cursor, mapped into one side's picture (side by side: either half).
ViewInput sideInput(const Lab& lab, ViewInput in) {
  if (comparing(lab) && lab.state.compare.layout == CompareLayout::SideBySide) {
    const float half =
        static_cast<float>(CompareView::sideSize(CompareLayout::SideBySide, lab.viewSize.x, lab.viewSize.y).x);
    if (in.mouse.x >= half) in.mouse.x -= half;
  }
  return in;
}

// Probe of the 2D view and the height plot: the grid cell under the cursor, its raw and preprocessed value
// and gradient. The cell becomes the shared cursor, marked in both views.
void drawProbe(Lab& lab) {
  const ViewInput in = sideInput(lab, lab.viewInput);
  const ViewKind view = lab.state.view;
  if (!in.hovered || (view != ViewKind::Field2D && view != ViewKind::HeightPlot) || lab.fa.shown.empty()) return;
  glm::vec2 cell;
  const int n = lab.solver.dim();
  if (view == ViewKind::Field2D && !lab.field2d->cellAt(in.mouse, n, n, cell)) return;
  if (view == ViewKind::HeightPlot) {
    if (!lab.heightplot->pick(in.mouse, cell)) return;
    cell += glm::vec2(0.5f);  // sample (x, y) is the centre of cell (x, y)
  }
  lab.cursorValid = true;
  lab.cursorCell = cell;
  const int x = std::clamp(static_cast<int>(cell.x), 0, n - 1), y = std::clamp(static_cast<int>(cell.y), 0, n - 1);
  const field::ScalarGrid raw = lab.solver.scalarField(lab.state.simulation.field);
  if (lab.fa.shown.width != n || raw.width != n) return;
  const float gx = 0.5f * (lab.fa.shown.atWrap(x + 1, y) - lab.fa.shown.atWrap(x - 1, y));
  const float gy = 0.5f * (lab.fa.shown.atWrap(x, y + 1) - lab.fa.shown.atWrap(x, y - 1));
  std::string text;
  char line[160];
  std::snprintf(line, sizeof line, "cell (%d, %d)\nvalue %.4g (raw %.4g)\ngradient (%.3g, %.3g)", x, y,
                lab.fa.shown.at(x, y), raw.at(x, y), gx, gy);
  text = line;
  if (comparing(lab) && !lab.fb.shown.empty() && lab.fb.shown.width == n) {
    std::snprintf(line, sizeof line, "\nB: value %.4g", lab.fb.shown.at(x, y));
    text += line;
  }
  ImGui::SetTooltip("%s", text.c_str());
}

// The shared cursor's cell, marked in the 2D view (a square around the cell) or on the height plot (a ring).
void drawCursorMarker(Lab& lab, ImVec2 origin) {
  if (!lab.cursorValid || lab.fa.shown.empty()) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const glm::vec2 sample = glm::floor(lab.cursorCell);
  const ImU32 col = IM_COL32(255, 80, 200, 255);
  if (lab.state.view == ViewKind::Field2D) {
    const glm::ivec4 vp = lab.field2d->viewport();
    const float fbH = static_cast<float>(lab.field2d->target().height());
    const float sx = vp.z / static_cast<float>(lab.fa.shown.width), sy = vp.w / static_cast<float>(lab.fa.shown.height);
    const ImVec2 a(origin.x + vp.x + sample.x * sx, origin.y + fbH - vp.y - (sample.y + 1.0f) * sy);
    dl->AddRect(a, ImVec2(a.x + std::max(sx, 3.0f), a.y + std::max(sy, 3.0f)), col, 0.0f, 0, 2.0f);
  } else if (lab.state.view == ViewKind::HeightPlot) {
    glm::vec2 px;
    if (lab.heightplot->project(sample, px))
      dl->AddCircle(ImVec2(origin.x + px.x, origin.y + px.y), 5.0f, col, 16, 2.0f);
  }
}

// The wipe line: drawn over the view, dragged with the left button (then the camera does not move).
void handleWipe(Lab& lab, ImVec2 origin, ImVec2 size, ViewInput& in) {
  auto& c = lab.state.compare;
  if (!comparing(lab) || c.layout != CompareLayout::Wipe) return;
  const float x = origin.x + c.wipe * size.x;
  const ImVec2 m = ImGui::GetIO().MousePos;
  if (in.hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && std::fabs(m.x - x) < 8.0f) lab.wipeDragging = true;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) lab.wipeDragging = false;
  if (lab.wipeDragging) {
    c.wipe = std::clamp((m.x - origin.x) / std::max(1.0f, size.x), 0.0f, 1.0f);
    in.leftDown = in.leftClicked = false;
    in.mouseDelta = {0.0f, 0.0f};
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const bool near = in.hovered && std::fabs(m.x - x) < 8.0f;
  dl->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + size.y),
              near || lab.wipeDragging ? IM_COL32(255, 200, 0, 255) : IM_COL32(255, 255, 255, 200), 2.0f);
  dl->AddCircleFilled(ImVec2(x, origin.y + 0.5f * size.y), 6.0f, IM_COL32(255, 200, 0, 255));
  if (near) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
}

// "A" and "B" in the corners of their pictures.
void drawSideLabels(const Lab& lab, ImVec2 origin, ImVec2 size) {
  if (!comparing(lab)) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  auto label = [&](ImVec2 at, const char* text) {
    dl->AddRectFilled(ImVec2(at.x - 4, at.y - 2),
                      ImVec2(at.x + ImGui::CalcTextSize(text).x + 4, at.y + ImGui::GetFontSize() + 2),
                      IM_COL32(0, 0, 0, 170), 3.0f);
    dl->AddText(at, IM_COL32(255, 255, 255, 255), text);
  };
  const auto layout = lab.state.compare.layout;
  if (layout == CompareLayout::Difference) {
    label(ImVec2(origin.x + 10, origin.y + 8), "|A - B|");
    return;
  }
  const float bx =
      layout == CompareLayout::SideBySide ? origin.x + 0.5f * size.x : origin.x + lab.state.compare.wipe * size.x;
  label(ImVec2(origin.x + 10, origin.y + 8), "A");
  label(ImVec2(std::min(bx + 10, origin.x + size.x - 24), origin.y + 8), "B");
  if (layout == CompareLayout::SideBySide)
    dl->AddLine(ImVec2(bx, origin.y), ImVec2(bx, origin.y + size.y), IM_COL32(255, 255, 255, 120), 1.0f);
}

void drawViewWindow(Lab& lab) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + kPanelWidth, vp->WorkPos.y));
  ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x - kPanelWidth, vp->WorkSize.y));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("View", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoBringToFrontOnFocus);
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  lab.viewSize = {std::max(1, static_cast<int>(avail.x)), std::max(1, static_cast<int>(avail.y))};
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  // Framebuffers have row 0 at the bottom (flip v); the ray caster's image has row 0 at the top.
  const SidePicture pic = currentPicture(lab);
  const bool flip = pic.bottomUp;
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(pic.texture)), avail, ImVec2(0, flip ? 1.0f : 0.0f),
               ImVec2(1, flip ? 0.0f : 1.0f));
  const ImGuiIO& io = ImGui::GetIO();
  ViewInput& in = lab.viewInput;
  in.hovered = ImGui::IsItemHovered();
  in.mouse = {io.MousePos.x - origin.x, io.MousePos.y - origin.y};
  in.mouseDelta = {io.MouseDelta.x, io.MouseDelta.y};
  in.leftDown = in.hovered && ImGui::IsMouseDown(ImGuiMouseButton_Left);
  in.leftClicked = in.hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  in.rightDown = in.hovered && ImGui::IsMouseDown(ImGuiMouseButton_Right);
  in.wheel = in.hovered ? io.MouseWheel : 0.0f;
  if (lab.state.view == ViewKind::Field2D) {
    const ImVec2 end(origin.x + avail.x, origin.y + avail.y);
    const auto& c = lab.state.compare;
    if (!comparing(lab)) {
      drawIsolineOverlay(lab.fa, *lab.field2d, lab.state.isolines, lab.state.colormap, origin, origin, end);
    } else if (c.layout == CompareLayout::SideBySide) {
      const float half = 0.5f * avail.x;
      drawIsolineOverlay(lab.fa, *lab.field2d, lab.state.isolines, lab.state.colormap, origin, origin,
                         ImVec2(origin.x + half, end.y));
      drawIsolineOverlay(lab.fb, *lab.sideB.field2d, lab.state.b.isolines, lab.state.b.colormap,
                         ImVec2(origin.x + half, origin.y), ImVec2(origin.x + half, origin.y), end);
    } else if (c.layout == CompareLayout::Wipe) {
      const float x = origin.x + c.wipe * avail.x;
      drawIsolineOverlay(lab.fa, *lab.field2d, lab.state.isolines, lab.state.colormap, origin, origin,
                         ImVec2(x, end.y));
      drawIsolineOverlay(lab.fb, *lab.sideB.field2d, lab.state.b.isolines, lab.state.b.colormap, origin,
                         ImVec2(x, origin.y), end);
    }
  }
  drawCursorMarker(lab, origin);
  drawSideLabels(lab, origin, avail);
  handleWipe(lab, origin, avail, in);
  drawProbe(lab);
  ImGui::End();
  ImGui::PopStyleVar();
}

// Renders one side's view at w x h. Only A takes the mouse (the camera is shared: B copies A's).
void renderSide(Lab& lab, const SideRefs& v, ViewSettings& vs, FieldFrame& f, const ViewInput& in, bool isA, int w,
                int h, float dt) {
  switch (lab.state.view) {
    case ViewKind::ShaderToy: {
      // The channels can read this side's colormap, its shown field and its loaded volume.
      const auto table = color::colormapTable(vs.colormap.kind, vs.colormap.numColors, vs.colormap.custom);
      ChannelInputs ci;
      ci.colormap = &table;
      ci.field = &f.shown;
      ci.fieldMin = vs.colormap.mapping.clampMin;
      ci.fieldMax = vs.colormap.mapping.clampMax;
      v.volume->poll();  // a volume loaded while another view was shown
      ci.volume = v.volume->scene() ? &v.volume->scene()->volume : nullptr;
      v.shadertoy->render(w, h, vs.shadertoy.time, dt, lab.frame, in, vs.shadertoy, ci);
      break;
    }
    case ViewKind::Volume:
      v.volume->update(vs.raycaster, isA ? in : ViewInput{}, w, h);
      break;
    case ViewKind::HeightPlot: {
      auto& hp = vs.heightplot;
      if (isA) v.heightplot->handleInput(in, hp, h);
      field::ScalarGrid hs, cs;
      const field::ScalarGrid& height = sourceField(lab.solver, f, hp.heightSource, hs);
      const field::ScalarGrid& colour = sourceField(lab.solver, f, hp.colorSource, cs);
      const auto& cm = vs.colormap;
      HeightplotFrame frame;
      frame.height = &height;
      frame.color = &colour;
      frame.heightOffset = cm.mapping.clampMin;
      frame.heightSpan = cm.mapping.clampMax - cm.mapping.clampMin;
      if (vs.isolines.enabled) {
        frame.isolines = &f.isoLevels;
        frame.isolineField = &f.isoSource;
        frame.isolinesByValue = vs.isolines.colorByValue;
        frame.isolineColor = vs.isolines.color;
      }
      v.heightplot->render(frame, hp, cm, color::colormapTable(cm.kind, cm.numColors, cm.custom), w, h);
      break;
    }
    default: {
      const auto& cm = vs.colormap;
      v.field2d->render(f.shown, cm, color::colormapTable(cm.kind, cm.numColors, cm.custom), w, h);
    }
  }
}

void renderView(Lab& lab, float dt) {
  const int w = lab.viewSize.x, h = lab.viewSize.y;
  if (!lab.state.compare.enabled) {
    renderSide(lab, sideA(lab), lab.state, lab.fa, lab.viewInput, true, w, h, dt);
    return;
  }
  ensureSideB(lab);
  const glm::ivec2 side = CompareView::sideSize(lab.state.compare.layout, w, h);
  renderSide(lab, sideA(lab), lab.state, lab.fa, sideInput(lab, lab.viewInput), true, side.x, side.y, dt);
  shareCameraAndTime(lab.state, lab.state.b);  // after A took the mouse
  renderSide(lab, sideB(lab), lab.state.b, lab.fb, sideInput(lab, lab.viewInput), false, side.x, side.y, dt);
  lab.compare->render(sidePicture(lab, sideA(lab)), sidePicture(lab, sideB(lab)), lab.state.compare, w, h);
}

void saveWindowPng(Lab& lab, const std::string& path) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(lab.window, &w, &h);
  std::vector<unsigned char> px(static_cast<size_t>(w) * h * 4), flipped(px.size());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  const size_t row = static_cast<size_t>(w) * 4;
  for (int y = 0; y < h; ++y) std::copy_n(&px[(h - 1 - y) * row], row, &flipped[y * row]);
  for (size_t i = 3; i < flipped.size(); i += 4) flipped[i] = 255;
  io::writePng(path, w, h, 4, flipped.data());
}

// The current view alone: its framebuffer (or the ray caster's last image), as PNG.
void saveViewPng(Lab& lab, const std::string& path) {
  const SidePicture pic = currentPicture(lab);
  const GLuint tex = pic.texture;
  GLint w = 0, h = 0;
  glBindTexture(GL_TEXTURE_2D, tex);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
  if (w <= 0 || h <= 0) throw Error(path, "the view has no picture yet");
  std::vector<unsigned char> px(static_cast<size_t>(w) * h * 4), out(px.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  const bool flip = pic.bottomUp;
  const size_t row = static_cast<size_t>(w) * 4;
  for (int y = 0; y < h; ++y) std::copy_n(&px[(flip ? h - 1 - y : y) * row], row, &out[y * row]);
  for (size_t i = 3; i < out.size(); i += 4) out[i] = 255;
  io::writePng(path, w, h, 4, out.data());
}

// The view alone at `scale` times its size: the views render once more at that size (the volume views wait
// for their full-resolution render), then the next frame goes back to the window's size.
void saveViewScaled(Lab& lab, const std::string& path, int scale) {
  if (scale <= 1) {
    saveViewPng(lab, path);
    return;
  }
  const glm::ivec2 keep = lab.viewSize;
  const ViewInput input = lab.viewInput;
  lab.viewSize = keep * scale;
  lab.viewInput = ViewInput{};  // the mouse already acted this frame
  auto setBlocking = [&](bool b) {
    lab.volume->setBlocking(b);
    if (lab.sideB.volume) lab.sideB.volume->setBlocking(b);
  };
  auto restore = [&] {
    setBlocking(lab.opt.frames > 0);
    lab.viewSize = keep;
    lab.viewInput = input;
  };
  setBlocking(true);
  try {
    renderView(lab, 0.0f);
    saveViewPng(lab, path);
  } catch (...) {
    restore();
    throw;
  }
  restore();
}

void frameRates(Lab& lab, double now) {
  ++lab.framesInWindow;
  if (now - lab.rateWindowStart < 0.5) return;
  const double span = now - lab.rateWindowStart;
  lab.fps = static_cast<float>(lab.framesInWindow / span);
  lab.sps = static_cast<float>(lab.stepsInWindow / span);
  lab.framesInWindow = 0;
  lab.stepsInWindow = 0;
  lab.rateWindowStart = now;
}

// The median of v (0 when empty).
template <typename T>
T medianOf(std::vector<T> v) {
  if (v.empty()) return T(0);
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// VISLAB_FRAME_STATS: the volume renders made while dragging, as medians (render time, time between new images).
void printDragStats(const std::vector<VolumeView::DragRender>& d) {
  if (d.empty()) return;
  std::vector<float> ms, interval, pixels;
  for (const auto& r : d) {
    ms.push_back(r.ms);
    pixels.push_back(static_cast<float>(r.size.x * r.size.y));
    if (r.intervalMs > 0.0f) interval.push_back(r.intervalMs);
  }
  const float gap = medianOf(interval);
  std::printf(
      "volume while dragging: %zu renders, median %.2f ms at %.0f pixels; median %.2f ms between images (%.1f fps)\n",
      d.size(), medianOf(ms), medianOf(pixels), gap, gap > 0.0f ? 1000.0f / gap : 0.0f);
}

int loop(Lab& lab) {
  const bool offline = lab.opt.frames > 0;
  const double fixedStep = lab.opt.timeStep > 0 ? lab.opt.timeStep : offline ? 1.0 / 60.0 : 0.0;
  auto last = std::chrono::steady_clock::now();
  const auto start = last;
  // VISLAB_FRAME_STATS=1: the median time between frames (after 10 frames of warm-up) printed at the end.
  const bool stats = std::getenv("VISLAB_FRAME_STATS") != nullptr;
  std::vector<double> frameTimes;
  while (!glfwWindowShouldClose(lab.window)) {
    glfwPollEvents();
    const auto now = std::chrono::steady_clock::now();
    const double realDt = std::chrono::duration<double>(now - last).count();
    last = now;
    if (stats && lab.frame > 10) frameTimes.push_back(realDt);
    const double dt = fixedStep > 0 ? fixedStep : std::min(realDt, 0.25);
    lab.labTime += dt;
    lab.watcher.poll(offline ? lab.labTime : std::chrono::duration<double>(now - start).count());

    stirFromMouse(lab);
    simulate(lab, dt);
    if (!lab.state.shadertoy.paused) lab.state.shadertoy.time += static_cast<float>(dt);
    updateShownField(lab.solver, lab.state.simulation.field, lab.state, lab.fa);
    updateIsolines(lab.solver, lab.state, lab.fa);
    if (lab.state.compare.enabled) {
      updateShownField(lab.solver, lab.state.simulation.field, lab.state.b, lab.fb);
      updateIsolines(lab.solver, lab.state.b, lab.fb);
    }
    handleDrops(lab);
    syncFiles(lab, *lab.volume, *lab.shadertoy, lab.state, lab.aVolume, lab.aShader);
    updateVolumeInfo(lab);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    drawMenuBar(lab);
    drawPanels(lab);
    drawViewWindow(lab);
    drawSessionDialog(lab);
    drawScreenshotDialog(lab);
    drawShortcuts(lab);
    handleKeys(lab);
    ImGui::Render();

    renderView(lab, static_cast<float>(dt));
    gl::Framebuffer::unbind();  // whatever a view left bound, the window is drawn into the default framebuffer
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(lab.window, &fw, &fh);
    glViewport(0, 0, fw, fh);
    glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (lab.screenshotPending) {
      lab.screenshotPending = false;
      try {
        if (lab.screenshotViewOnly)
          saveViewScaled(lab, lab.screenshotPath, lab.screenshotDouble ? 2 : 1);
        else
          saveWindowPng(lab, lab.screenshotPath);
        lab.message = "saved " + lab.screenshotPath;
      } catch (const std::exception& e) {
        lab.message = std::string("error: ") + e.what();
      }
    }
    ++lab.frame;
    frameRates(lab, std::chrono::duration<double>(now - start).count());
    if (!lab.opt.record.empty()) {
      char name[64];
      std::snprintf(name, sizeof name, "frame_%05d.png", lab.frame - 1);
      saveWindowPng(lab, (std::filesystem::path(lab.opt.record) / name).string());
    }
    if (offline && lab.frame >= lab.opt.frames) {
      if (!lab.opt.screenshot.empty()) {
        if (lab.opt.screenshotView)
          saveViewScaled(lab, lab.opt.screenshot, lab.opt.screenshotScale);
        else
          saveWindowPng(lab, lab.opt.screenshot);
      }
      break;
    }
    glfwSwapBuffers(lab.window);
  }
  if (stats && !frameTimes.empty()) {
    const double median = medianOf(frameTimes);
    std::printf("frames: %zu timed, median %.2f ms (%.1f fps)\n", frameTimes.size(), 1000.0 * median, 1.0 / median);
  }
  if (stats) printDragStats(lab.volume->dragRenders());
  return 0;
}

}  // namespace

int runLab(const LabOptions& opt) {
  Lab lab(opt);
  applyOptions(lab);  // before the window: a bad --session fails fast with error: ... and exit 1
  if (!opt.record.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(opt.record, ec);
    if (ec) throw Error("--record " + opt.record, ec.message());
  }
  glfwSetErrorCallback([](int code, const char* desc) { std::cerr << "glfw error " << code << ": " << desc << "\n"; });
  if (!glfwInit()) throw Error("window", "cannot initialise GLFW (no display? run under xvfb-run or set DISPLAY)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
  lab.window = glfwCreateWindow(opt.width, opt.height, "vislab", nullptr, nullptr);
  if (!lab.window) {
    glfwTerminate();
    throw Error("window", "cannot create an OpenGL 3.3 core window");
  }
  glfwMakeContextCurrent(lab.window);
  glfwSwapInterval(opt.frames > 0 ? 0 : 1);
  if (!gladLoadGL(glfwGetProcAddress)) throw Error("OpenGL", "cannot load the OpenGL 3.3 functions");

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // layout is fixed; nothing to persist next to the user's files
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(lab.window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int rc = 0;
  {
    lab.field2d = std::make_unique<Field2DView>(opt.shaderRoot);
    lab.shadertoy = std::make_unique<ShadertoyView>(opt.shaderRoot);
    lab.heightplot = std::make_unique<HeightplotView>(opt.shaderRoot);
    lab.volume = std::make_unique<VolumeView>(opt.shaderRoot, &lab.watcher);
    lab.volume->setBlocking(opt.frames > 0);
    glfwSetWindowUserPointer(lab.window, &lab);
    glfwSetDropCallback(lab.window, [](GLFWwindow* w, int n, const char** paths) {
      auto* l = static_cast<Lab*>(glfwGetWindowUserPointer(w));
      for (int i = 0; i < n; ++i) l->dropped.emplace_back(paths[i]);
    });
    lab.watcher.watch(&lab.heightplot->program(), 0.0);
    lab.watcher.watch(&lab.heightplot->lineProgram(), 0.0);
    lab.watcher.watch(&lab.field2d->program(), 0.0);
    syncFiles(lab, *lab.volume, *lab.shadertoy, lab.state, lab.aVolume, lab.aShader);  // the shader and its hints
    loadRecent(lab);
    rc = loop(lab);
    if (const std::string last = autosavePath(opt); !last.empty()) {
      try {
        saveSession(last, lab.state);  // written to a temporary file and renamed: never half a file
      } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
      }
    }
    lab.sideB = SideViews{};
    lab.compare.reset();
    lab.field2d.reset();
    lab.heightplot.reset();
    lab.volume.reset();
    lab.shadertoy.reset();
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(lab.window);
  glfwTerminate();
  return rc;
}

}  // namespace vislab::app
