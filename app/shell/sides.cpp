// The views of both sides of the lab: made, kept loaded with their side's files, rendered.
#include <algorithm>

#include "model/setting_bindings.h"
#include "model/shadertoy_import.h"
#include "settings/raycaster_fields.h"
#include "shell/lab_shell.h"
#include "shell/view_registry.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/memory.h"

namespace vislab::app {

void makeSide(Lab& lab, Side side) {
  SideViews& v = lab.views(side);
  if (v.made()) return;
  for (const ViewEntry& e : viewRegistry()) {
    v.views.push_back(e.make(lab));
    for (gl::Program* p : v.views.back()->programs()) lab.watcher.watch(p, lab.model.clock);
  }
  if (side == Side::B && !lab.compare) {
    lab.compare = std::make_unique<CompareView>(lab.opt.shaderRoot);
    lab.watcher.watch(&lab.compare->program(), lab.model.clock);
  }
}

// A panel, a dropped file, an opened session and undo all just change the settings; this loads what they name.
namespace {
// A shadertoy.com export named as the ShaderToy file: its passes written next to it and bound (the settings then
// name the image pass); what could not be bound goes to the Shader log and the message line. A bad file keeps the
// shader that was shown.
void importShadertoyFile(Lab& lab, ShadertoySettings& s, const std::string& shown) {
  const std::string json = s.file;
  try {
    const ShadertoyImport r = importShadertoy(json, lab.opt.media, 0, s);
    s = r.settings;
    lab.model.message = "imported " + json + " into " + r.folder + "/";
    for (const auto& n : r.notes) lab.watcher.note(json, n, lab.model.clock);
    if (!r.notes.empty()) lab.model.message += " (" + std::to_string(r.notes.size()) + " notes in the Shader log)";
    rememberFile(lab, json);
  } catch (const std::exception& e) {
    lab.model.message = std::string("error: ") + e.what();
    s.file = shown;
  }
}
}  // namespace

void syncFiles(Lab& lab, Side side) {
  SideViews& v = lab.views(side);
  ViewSettings& vs = lab.state().side(side);
  const std::string wanted = vs.raycaster.volume + '\n' + vs.raycaster.volumeArray;  // a path and its array
  if (v.loadedVolume != wanted) {
    v.loadedVolume = wanted;
    v.volume().pipeline().requestLoad(vs.raycaster.volume, vs.raycaster.volumeArray);
  }
  if (io::detail::extensionOf(vs.shadertoy.file) == ".json") importShadertoyFile(lab, vs.shadertoy, v.loadedShader);
  v.shadertoy().setChannels(vs.shadertoy.channels);
  if (v.loadedShader != vs.shadertoy.file) {
    v.loadedShader = vs.shadertoy.file;
    v.shadertoy().setFile(v.loadedShader, lab.watcher, lab.model.clock);
    for (const auto& [k, name] : v.shadertoy().channelHints())  // what the shader asks for, where nothing is bound
      if (vs.shadertoy.channels[k].source == ChannelSource::None)
        channelSourceFromName(name, vs.shadertoy.channels[k].source);
  }
  // @toggle defines as the session chose, @setting ones as the render settings say (a change rebuilds).
  v.shadertoy().setToggles(shaderToggles(v.shadertoy().annotations(), vs.shadertoy.toggles, vs.raycaster.render));
}

bool comparing(const Lab& lab) {
  return lab.state().compare.enabled && lab.sides[1].made() && lab.compare;
}

Side editedSide(const Lab& lab) {
  return comparing(lab) && lab.state().compare.editB ? Side::B : Side::A;
}

ViewInput sideInput(const Lab& lab, ViewInput in) {
  if (comparing(lab) && lab.state().compare.layout == CompareLayout::SideBySide) {
    const float half =
        static_cast<float>(CompareView::sideSize(CompareLayout::SideBySide, lab.viewSize.x, lab.viewSize.y).x);
    if (in.mouse.x >= half) in.mouse.x -= half;
  }
  return in;
}

SidePicture currentPicture(Lab& lab) {
  if (comparing(lab)) return {lab.compare->target().colorTexture(), true};
  return lab.views(Side::A).view(lab.state().view).picture();
}

void renderView(Lab& lab, float dt) {
  const int w = lab.viewSize.x, h = lab.viewSize.y;
  const ViewEntry& view = viewEntry(lab.state().view);
  if (!lab.state().compare.enabled) {
    view.render(lab, Side::A, lab.viewInput, w, h, dt);
    return;
  }
  makeSide(lab, Side::B);  // made (and its files synced) by updateModel or the Compare panel; a no-op then
  const glm::ivec2 side = CompareView::sideSize(lab.state().compare.layout, w, h);
  view.render(lab, Side::A, sideInput(lab, lab.viewInput), side.x, side.y, dt);
  shareCameraAndTime(lab.state().a(), lab.state().b());  // after A took the mouse
  view.render(lab, Side::B, sideInput(lab, lab.viewInput), side.x, side.y, dt);
  lab.compare->render(lab.views(Side::A).view(view.kind).picture(), lab.views(Side::B).view(view.kind).picture(),
                      lab.state().compare, lab.model.clock, w, h);
}

// Ctrl over the volume view: both sides' rays of the pixel under the cursor, for the Ray panel.
void updateRayInspector(Lab& lab, glm::ivec2 size) {
  const ViewInput in = sideInput(lab, lab.viewInput);
  if (lab.state().view != ViewKind::Volume || (!lab.opt.tracing && (!in.hovered || !in.ctrl))) return;
  const glm::ivec2 px = lab.opt.tracing ? glm::ivec2(lab.opt.traceX, lab.opt.traceY) : glm::ivec2(in.mouse);
  if (px.x < 0 || px.y < 0 || px.x >= size.x || px.y >= size.y) return;
  RayInspector& ri = lab.rayInspector;
  const RaycasterSettings& a = lab.state().a().raycaster;
  VolumeView& view = lab.views(Side::A).volume();
  if (!view.pipeline().trace(a, px, size.x, size.y, ri.traces[0])) return;
  ri.valid = true;
  ri.pixel = px;
  ri.size = size;
  ri.hasB = comparing(lab) &&
            lab.views(Side::B).volume().pipeline().trace(lab.state().b().raycaster, px, size.x, size.y, ri.traces[1]);
  ri.hasGpu = a.gpu && view.traceGpu(a, px, size.x, size.y, ri.gpu);
  const VolumeScene& sc = *view.pipeline().scene();
  ri.maxValue = sc.volume.maxValue;
  ri.maxGradient = std::max(sc.gradients ? sc.gradients->gradients.maxMagnitude : 0.0f, 1e-6f);
  ri.dims = sc.volume.dims;
  ri.azimuth = a.azimuth;
  ri.elevation = a.elevation;
}

void updateVolumeInfo(Lab& lab) {
  VolumeInfo& vi = lab.volumeInfo;
  const Side side = editedSide(lab);  // the panels show the side they edit
  VolumeView& view = lab.views(side).volume();
  const VolumePipeline& volume = view.pipeline();
  const RaycasterSettings& rs = lab.state().side(side).raycaster;
  const auto st = volume.loadStatus();
  vi.loading = st.loading;
  vi.progress = st.progress;
  vi.loadStep = st.step;
  vi.error = st.error;
  vi.memory = volume.memoryInUse();
  try {
    vi.memoryAvailable = util::availableMemory();
  } catch (const std::exception&) {  // a malformed VISLAB_MEMORY_LIMIT: the next load says so
    vi.memoryAvailable = 0;
  }
  const VolumeScene* sc = volume.scene();
  vi.loaded = sc != nullptr;
  if (sc) lab.model.volumeLoaded(sc->path, sc->volume.minValue, sc->volume.maxValue);
  if (sc) {
    vi.path = sc->path;
    vi.dims = sc->volume.dims;
    vi.geometry = sc->volume.geometry;
    vi.arrays = sc->volume.arrays;
    vi.arrayName = sc->volume.arrayName;
    vi.arrayKind = sc->volume.arrayKind;
    vi.warnings = sc->volume.warnings;
    vi.type = sc->volume.type;
    vi.minValue = sc->volume.minValue;
    vi.maxValue = sc->volume.maxValue;
    vi.maxGradient = sc->gradients ? sc->gradients->gradients.maxMagnitude : 1.0f;
    vi.histogram = volume.valueHistogram() ? &volume.valueHistogram()->counts : nullptr;
    vi.histogram2dTexture = reinterpret_cast<void*>(static_cast<intptr_t>(view.histogram2dTexture()));
    vi.histogramSecondTexture = reinterpret_cast<void*>(static_cast<intptr_t>(view.histogramSecondTexture()));
    vi.maxSecond = sc->gradients ? sc->gradients->second.maxAbs : 0.0f;
  }
  const auto ao = volume.occlusionStatus();
  vi.aoComputing = ao.computing;
  vi.aoProgress = ao.progress;
  vi.aoMs = ao.ms;
  vi.aoDims = ao.dims;
  vi.renderMs = volume.lastRenderMs();
  vi.renderSize = volume.lastRenderSize();
  const glm::ivec2 size =
      comparing(lab) ? CompareView::sideSize(lab.state().compare.layout, lab.viewSize.x, lab.viewSize.y) : lab.viewSize;
  vi.command = renderCommand(rs, size.x, size.y);
  updateRayInspector(lab, size);
  const glm::vec2 probed = lab.opt.probing ? glm::vec2(lab.opt.probeX, lab.opt.probeY)  // --probe-pixel
                                           : sideInput(lab, lab.viewInput).mouse;
  vi.probeHit = lab.state().view == ViewKind::Volume && (lab.viewInput.hovered || lab.opt.probing) &&
                volume.probe(rs, probed, size.x, size.y, vi.probePos, vi.probeValue);
  vi.probeLabel.clear();
  vi.visibility = volume.visibility();
  vi.probeCell.reset();
  if (vi.probeHit && volume.scene()) {  // the probe's point is in the volume's voxels; the labels have their own grid
    const volume::Volume& v = volume.scene()->volume;
    vi.probeLabel = volume.surfaces().labelAt(glm::vec3(v.geometry.toWorld(glm::dvec3(vi.probePos))));
    surface::CubeCell cell;  // the case inspector's: the cell holding the point, at the surface's value
    if (rs.surface && surface::cubeCell(v, glm::ivec3(glm::floor(vi.probePos)), rs.surfaceValue, cell))
      vi.probeCell = cell;
  }
}

}  // namespace vislab::app
