// The panel column: every panel of panelNames() (settings/panel_help.h) bound to what it draws, in that order. The
// panels edit the side the Compare panel chose (A, or B while "edit B" is on) through plain settings.
#include <imgui.h>

#include <map>

#include "model/setting_bindings.h"
#include "settings/session.h"
#include "shell/lab_shell.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

namespace vislab::app {

namespace {
// What a panel entry draws with: the lab, and the settings of the side being edited.
struct PanelContext {
  Lab& lab;
  Side side;
  ViewSettings& vs;
  FieldFrame& frame;
};

// A panel: whether it starts open for the view the lab starts in, and what it draws.
struct PanelEntry {
  bool (*openFirst)(const AppState& s);
  void (*draw)(PanelContext& c);
};

bool fieldView(const AppState& s) {
  return s.view == ViewKind::Field2D || s.view == ViewKind::HeightPlot;
}
bool tf2dVolume(const AppState& s) {
  return s.view == ViewKind::Volume && s.a().raycaster.render.mode == render::Mode::Tf2d;
}
// A 2D-TF session opens its editor (with the histogram projections) instead of the Raycaster panel.
bool volumeView(const AppState& s) {
  return s.view == ViewKind::Volume && !tf2dVolume(s);
}
bool never(const AppState&) {
  return false;
}

void drawCompare(PanelContext& c) {
  AppState& s = c.lab.state();
  const auto req = drawComparePanel(
      s.compare, s.compare.enabled ? settingsDifferences(s.a(), s.b(), s.view) : std::vector<std::string>{},
      c.lab.compareNumbers);
  if (req.start || req.copyAToB) s.b() = s.a();
  if (req.swap) std::swap(s.sides[0], s.sides[1]);
}

void drawSimulation(PanelContext& c) {
  LabModel& m = c.lab.model;
  const SimulationStatus st{m.solver.steps(), c.lab.rates.sps, c.lab.rates.fps};
  const auto req = drawSimulationPanel(m.state.simulation, st);
  if (req.reset) m.solver.reset();
  if (req.singleStep) m.solver.step();
}

void drawIsolines(PanelContext& c) {
  const IsolineStatus st{c.frame.isoSegments, c.frame.isoMs, {c.frame.mapping.clampMin, c.frame.mapping.clampMax}};
  if (drawIsolinesPanel(c.vs.isolines, st).exportFile) c.lab.model.exportIsolines();
}

void drawRaycaster(PanelContext& c) {
  Lab& lab = c.lab;
  VolumePipeline& volume = lab.views(c.side).volume().pipeline();
  const auto req = drawRaycasterPanel(c.vs.raycaster, lab.volumeInfo, lab.rawLayout);
  if (req.loadRaw) {
    const RawLayout& r = lab.rawLayout;
    volume.requestLoadRaw(r.path, {r.dims[0], r.dims[1], r.dims[2]}, static_cast<io::VoxelType>(r.type), r.bigEndian,
                          static_cast<size_t>(r.headerBytes));
    lab.state().view = ViewKind::Volume;
  }
  if (!req.load.empty()) {
    c.vs.raycaster.volume = req.load;    // syncFiles loads it
    lab.model.isoFromVolume = req.load;  // its iso value: the middle of its range, once loaded
    rememberFile(lab, req.load);
    lab.state().view = ViewKind::Volume;
  }
  if (req.cancelLoad) volume.cancelLoad();
}

void drawShadertoy(PanelContext& c) {
  Lab& lab = c.lab;
  ShadertoyView& view = lab.views(c.side).shadertoy();
  auto& s = c.vs.shadertoy;
  ShadertoyStatus st;
  auto* program = view.program();
  st.error = (program ? program->error() : std::string()) + view.passErrors();
  st.annotations = &view.annotations();
  st.webglNotes = &view.webglNotes();
  st.inspected = lab.state().view == ViewKind::ShaderToy && lab.viewInput.hovered &&
                 view.inspect(sideInput(lab, lab.viewInput).mouse, st.pixel);
  if (st.inspected)
    for (const auto& p : view.passValues(sideInput(lab, lab.viewInput).mouse))
      st.passValues.push_back({p.pass, p.value});
  const auto& counts = view.invalidCounts();
  st.nanPixels = counts.nan;
  st.infPixels = counts.inf;
  st.belowPixels = counts.below;
  st.abovePixels = counts.above;
  st.generatedSource = view.generatedSource();
  st.shaderRoot = lab.opt.shaderRoot;
  const auto req = drawShadertoyPanel(s, st, lab.shaderEditor, lab.model.shadertoyTime);
  const auto toggles = [&] { return shaderToggles(view.annotations(), s.toggles, c.vs.raycaster.render); };
  if (req.loadFile) {
    view.setFile(s.file, lab.watcher, lab.model.clock);
    view.setToggles(toggles());
    lab.views(c.side).loadedShader = s.file;
    rememberFile(lab, s.file);
  }
  if (req.togglesChanged) view.setToggles(toggles());
  if (req.resetTime) lab.model.shadertoyTime = 0.0f;
}

void drawShaderLog(PanelContext& c) {
  std::vector<std::string> failing;
  for (const auto* p : c.lab.watcher.failing()) failing.push_back(p->name());
  if (drawShaderLogPanel(c.lab.watcher.log(), failing)) c.lab.watcher.rebuildAll(c.lab.model.clock);
}

// One line per panel of panelNames().
const std::map<std::string, PanelEntry>& panelEntries() {
  static const std::map<std::string, PanelEntry> entries = {
      {"Compare", {[](const AppState& s) { return s.compare.enabled; }, drawCompare}},
      {"Simulation", {fieldView, drawSimulation}},
      {"Preprocessing", {never, [](PanelContext& c) { drawPreprocessingPanel(c.vs.preprocessing); }}},
      {"Colormap",
       {fieldView,
        [](PanelContext& c) {
          drawColormapPanel(c.vs.colormap, c.frame.shownRange, c.frame.rangeForced,
                            {c.frame.mapping.clampMin, c.frame.mapping.clampMax}, c.lab.presets, c.lab.model.message);
        }}},
      {"Height plot", {never, [](PanelContext& c) { drawHeightplotPanel(c.vs.heightplot); }}},
      {"Isolines", {never, drawIsolines}},
      {"Vector field", {never, [](PanelContext& c) { drawVectorPanel(c.vs.vectors, c.frame); }}},
      {"Streamlines",
       {[](const AppState& s) {
          return s.a().vectors.streamlines || s.a().vectors.particles != vector::ParticleMode::Off;
        },
        [](PanelContext& c) { drawStreamlinesPanel(c.vs.vectors, c.frame); }}},
      {"LIC",
       {[](const AppState& s) { return s.a().vectors.lic; },
        [](PanelContext& c) { drawLicPanel(c.vs.vectors, c.frame); }}},
      {"Raycaster", {volumeView, drawRaycaster}},
      {"Compositing",
       {volumeView, [](PanelContext& c) { drawCompositingPanel(c.vs.raycaster.render, c.lab.volumeInfo); }}},
      {"Lighting", {never, [](PanelContext& c) { drawLightingPanel(c.vs.raycaster.render, c.lab.volumeInfo); }}},
      {"Transfer function",
       {volumeView,
        [](PanelContext& c) {
          drawTransferFunctionPanel(c.vs.raycaster, c.lab.volumeInfo, c.lab.tfEditor, c.lab.presets,
                                    c.lab.model.message);
        }}},
      {"2D transfer function",
       {tf2dVolume, [](PanelContext& c) { drawTf2dPanel(c.vs.raycaster, c.lab.volumeInfo, c.lab.model.message); }}},
      {"Ray", {never, [](PanelContext& c) { drawRayPanel(c.lab.rayInspector); }}},
      {"ShaderToy", {[](const AppState& s) { return s.view == ViewKind::ShaderToy; }, drawShadertoy}},
      {"Shader log", {never, drawShaderLog}},
  };
  return entries;
}
}  // namespace

void checkPanelRegistry() {
  for (const auto& name : panelNames())
    if (!panelEntries().count(name)) throw Error("panel '" + name + "'", "named in panelNames() but not bound");
}

void drawPanels(Lab& lab) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(vp->WorkPos);
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, vp->WorkSize.y));
  ImGui::Begin("Panels", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  // Widgets leave room for their labels and help markers ("injected density (?)", "steps per second (?)"): ImGui's
  // default of two thirds of the column cut them short.
  ImGui::PushItemWidth(-ImGui::GetFontSize() * 12.0f);
  AppState& s = lab.state();
  int view = static_cast<int>(s.view);
  const auto& names = viewNames();
  if (ImGui::Combo("view", &view, names.names.data(), names.count())) s.view = static_cast<ViewKind>(view);
  for (const auto& name : panelNames()) {
    const PanelEntry& e = panelEntries().at(name);
    // Compare chooses the side the panels below edit, so each panel reads it afresh.
    const Side side = editedSide(lab);
    PanelContext c{lab, side, s.side(side), lab.model.frames[static_cast<size_t>(side)]};
    if (name == "Simulation" && side == Side::B) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "editing B");
    // A --trace-pixel run shows the Ray panel alone (its figures).
    ImGui::SetNextItemOpen(lab.opt.tracing ? name == "Ray" : e.openFirst(s), ImGuiCond_Once);
    if (ImGui::CollapsingHeader(name.c_str())) e.draw(c);
    if (name == "Compare" && s.compare.enabled && !lab.views(Side::B).made()) {  // turned on this frame
      makeSide(lab, Side::B);
      syncFiles(lab, Side::B);
    }
  }
  if (editedSide(lab) == Side::B) shareCameraAndTime(s.b(), s.a());  // a camera or time B's panels changed is shared
  ImGui::PopItemWidth();
  ImGui::End();
}

}  // namespace vislab::app
