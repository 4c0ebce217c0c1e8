#include "shell/view_registry.h"

#include "vislab/color/colormap.h"
#include "vislab/util/error.h"

namespace vislab::app {

namespace {
const ViewSettings& settingsOf(const Lab& lab, Side side) {
  return lab.state().side(side);
}
const FieldFrame& frameOf(const Lab& lab, Side side) {
  return lab.model.frames[static_cast<size_t>(side)];
}

// The LIC shading of a side's 2D view and height plot (none while its LIC panel is off).
LicShading licShadingOf(const ViewSettings& vs, const FieldFrame& f) {
  if (!vs.vectors.lic) return {};
  return {&f.lic, vs.vectors.licStrength, f.licMean, licScale(vs.vectors, f)};
}

void renderField2D(Lab& lab, Side side, const ViewInput&, int w, int h, float) {
  const ViewSettings& vs = settingsOf(lab, side);
  const FieldFrame& f = frameOf(lab, side);
  const ColormapSettings cm = shownColormap(vs, f);
  Field2DView& view = lab.views(side).field2d();
  // One-pixel streamlines and trails drawn into the picture (wider ones and the glyphs: the overlay).
  vectorLines(vs.vectors, f, false, view.lines());
  view.render(f.shown, cm, f.table, w, h, licShadingOf(vs, f));
}

void renderHeightplot(Lab& lab, Side side, const ViewInput& in, int w, int h, float) {
  ViewSettings& vs = lab.state().side(side);
  const FieldFrame& f = frameOf(lab, side);
  HeightplotView& view = lab.views(side).heightplot();
  if (side == Side::A) view.handleInput(in, vs.heightplot, h);
  field::ScalarGrid hs, cs;
  const field::ScalarGrid& height = sourceField(lab.model.solver, f, vs.heightplot.heightSource, hs);
  const field::ScalarGrid& colour = sourceField(lab.model.solver, f, vs.heightplot.colorSource, cs);
  const ColormapSettings cm = shownColormap(vs, f);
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
  frame.lic = licShadingOf(vs, f);
  const VectorLines lines = vectorLines(vs.vectors, f, true);
  frame.vectors = &lines;
  view.render(frame, vs.heightplot, cm, f.table, w, h);
}

void renderVolume(Lab& lab, Side side, const ViewInput& in, int w, int h, float) {
  lab.views(side).volume().update(lab.state().side(side).raycaster, side == Side::A ? in : ViewInput{}, w, h);
}

void renderShadertoy(Lab& lab, Side side, const ViewInput& in, int w, int h, float dt) {
  // The channels can read this side's colormap, its shown field and its loaded volume.
  ViewSettings& vs = lab.state().side(side);
  const FieldFrame& f = frameOf(lab, side);
  SideViews& v = lab.views(side);
  ChannelInputs ci;
  ci.colormap = &f.table;
  ci.field = &f.shown;
  ci.fieldMin = f.mapping.clampMin;
  ci.fieldMax = f.mapping.clampMax;
  v.volume().poll();  // a volume loaded while another view was shown
  ci.volume = v.volume().pipeline().scene() ? &v.volume().pipeline().scene()->volume : nullptr;
  ci.render = &vs.raycaster.render;  // what @setting uniforms follow
  ci.keyboard = lab.model.keys.texels.data();
  v.shadertoy().render(w, h, lab.model.shadertoyTime, dt, in, vs.shadertoy, ci);
}

std::unique_ptr<LabView> makeField2D(Lab& lab) {
  return std::make_unique<Field2DView>(lab.opt.shaderRoot);
}
std::unique_ptr<LabView> makeHeightplot(Lab& lab) {
  return std::make_unique<HeightplotView>(lab.opt.shaderRoot);
}
std::unique_ptr<LabView> makeVolume(Lab& lab) {
  auto v = std::make_unique<VolumeView>(lab.opt.shaderRoot, &lab.watcher);
  v->pipeline().setBlocking(lab.opt.frames > 0);  // a scripted run waits for each render: its screenshots are complete
  return v;
}
std::unique_ptr<LabView> makeShadertoy(Lab& lab) {
  return std::make_unique<ShadertoyView>(lab.opt.shaderRoot);
}

const ViewEntry kViews[] = {
    {ViewKind::Field2D, makeField2D, renderField2D},
    {ViewKind::HeightPlot, makeHeightplot, renderHeightplot},
    {ViewKind::Volume, makeVolume, renderVolume},
    {ViewKind::ShaderToy, makeShadertoy, renderShadertoy},
};
}  // namespace

std::span<const ViewEntry> viewRegistry() {
  return kViews;
}

const ViewEntry& viewEntry(ViewKind kind) {
  for (const auto& e : kViews)
    if (e.kind == kind) return e;
  return kViews[0];
}

void checkViewRegistry() {
  const auto& names = viewNames();
  if (static_cast<int>(std::size(kViews)) != names.count())
    throw Error("view registry", std::to_string(std::size(kViews)) + " entries for " + std::to_string(names.count()) +
                                     " views (" + names.choices() + ")");
  for (size_t i = 0; i < std::size(kViews); ++i)
    if (static_cast<size_t>(kViews[i].kind) != i)
      throw Error("view registry",
                  std::string("entry ") + std::to_string(i) + " is not view '" + names.name(static_cast<int>(i)) + "'");
}

}  // namespace vislab::app
