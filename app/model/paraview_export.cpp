#include "model/paraview_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "settings/animation.h"
#include "settings/raycaster_fields.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_io.h"
#include "vislab/render/camera_spec.h"
#include "vislab/render/render_modes.h"
#include "vislab/tf/transfer_function.h"
#include "vislab/util/error.h"
#include "vislab/util/format.h"

namespace vislab::app {

namespace {
using render::Mode;
using render::ParaViewMode;

std::string num(float x) {
  return util::formatNumber(x);
}

// The lab's grey ramps: MIP and average show clamp(v / max), the slicer (v - min) / (max - min); opaque.
void greyRamp(float lo, float hi, render::ParaViewView& pv) {
  if (!(hi > lo)) hi = lo + 1.0f;
  pv.rgbPoints = {lo, 0, 0, 0, hi, 1, 1, 1};
  pv.opacityPoints = {lo, 1, 0.5, 0, hi, 1, 0.5, 0};
}

void tfPoints(const RaycasterSettings& rs, const volume::Volume& v, render::ParaViewView& pv) {
  const tf::TransferFunction1D tf = rs.tfPoints.empty() ? tf::TransferFunction1D::courseDefault(v.minValue, v.maxValue)
                                                        : tf::TransferFunction1D(rs.tfPoints);
  for (const auto& p : tf.points()) {
    pv.rgbPoints.insert(pv.rgbPoints.end(), {p.value, p.rgba.x, p.rgba.y, p.rgba.z});
    pv.opacityPoints.insert(pv.opacityPoints.end(), {p.value, p.rgba.w, 0.5, 0.0});
  }
}

void modeOf(const RaycasterSettings& rs, const volume::Volume& v, render::ParaViewView& pv) {
  const auto& s = rs.render;
  const render::ModeRow& row = render::modeRow(s.mode);
  pv.mode = row.paraview;
  if (*row.paraviewLacks) pv.skipped.push_back(row.paraviewLacks);
  switch (pv.mode) {
    case ParaViewMode::Slice:
      greyRamp(v.minValue, v.maxValue, pv);
      return;
    case ParaViewMode::Mip:
    case ParaViewMode::Average:
      greyRamp(std::min(0.0f, v.minValue), v.maxValue, pv);
      return;
    case ParaViewMode::Contour:
      pv.contourValue = std::isnan(s.isoValue) ? 0.5f * (v.minValue + v.maxValue) : s.isoValue;
      pv.contourColor = s.isoColor;
      break;
    case ParaViewMode::Composite:
      break;
  }
  tfPoints(rs, v, pv);
}

void lightingOf(const render::RenderSettings& s, render::ParaViewView& pv) {
  pv.shade = s.shading == render::Shading::Phong || s.shading == render::Shading::BlinnPhong;
  pv.material = s.material;
  if (s.shading == render::Shading::BlinnPhong)
    pv.skipped.push_back("Blinn-Phong's half vector: ParaView's Phong terms are used");
  if (s.shading == render::Shading::Gooch) pv.skipped.push_back("Gooch shading: rendered unshaded");
  if (pv.shade && !s.lightAtEye) pv.skipped.push_back("the light direction: ParaView's headlight is at the eye");
  if (s.aoStrength > 0.0f) pv.skipped.push_back("ambient occlusion (strength " + num(s.aoStrength) + ")");
}

void extrasOf(const render::RenderSettings& s, render::ParaViewView& pv) {
  if (s.boundaryK > 0.0f) pv.skipped.push_back("boundary enhancement (k_gs " + num(s.boundaryK) + ")");
  if (s.silhouetteK > 0.0f) pv.skipped.push_back("silhouette enhancement (k_ss " + num(s.silhouetteK) + ")");
  if (s.depthCueK > 0.0f) pv.skipped.push_back("depth cueing (k_ds " + num(s.depthCueK) + ")");
  if (s.goochEdge > 0.0f && s.shading == render::Shading::Gooch) pv.skipped.push_back("Gooch silhouette darkening");
  if (s.cropMin != glm::vec3(0.0f) || s.cropMax != glm::vec3(1.0f)) pv.skipped.push_back("the crop box");
  if (s.clip) pv.skipped.push_back("the clipping plane");
  if (!s.opacityCorrection) pv.skipped.push_back("opacity correction off (ParaView always corrects for the step)");
  if (s.interpolation != volume::Interpolation::Linear)
    pv.skipped.push_back("the interpolation (" + std::string(volume::interpolationName(s.interpolation)) +
                         "): ParaView interpolates linearly");
}
size_t frameOf(const RaycasterSettings& rs, const io::VolumeSeries& s) {
  return static_cast<size_t>(std::clamp(rs.frame, 0, static_cast<int>(s.size()) - 1));
}

// Every frame as volume_0000.vti (.pvti in pieces) ... beside volume.pvd, which lists them with their times.
void writeSeries(const ParaViewExport& e, const std::string& dir, render::ParaViewView& pv) {
  const io::VolumeSeries& s = *e.series;
  std::vector<io::SeriesFrame> written;
  volume::Volume first;
  for (size_t k = 0; k < s.size(); ++k) {
    const volume::Volume v = io::readFrame(s, k, nullptr, e.read, k ? &first : nullptr);
    if (k == 0) first.dims = v.dims, first.geometry = v.geometry;
    const std::string file = dir + io::patternFile(e.pieces > 1 ? "volume_%04d.pvti" : "volume_%04d.vti", int(k));
    if (e.pieces > 1)
      io::writePvti(file, v, e.pieces);
    else
      io::writeVolume(file, v);
    written.push_back({file, -1, s.frames[k].time});
  }
  pv.dataFile = "volume.pvd";
  io::writeCollection(dir + pv.dataFile, written);
}

// What a frame's view states besides the camera (and the slice normal, which follows it), named for the note.
void changedBesidesCamera(const render::ParaViewView& a, const render::ParaViewView& b, std::set<std::string>& out) {
  if (a.rgbPoints != b.rgbPoints || a.opacityPoints != b.opacityPoints) out.insert("the transfer functions");
  if (a.mode != b.mode) out.insert("the rendering mode");
  if (a.shade != b.shade || a.material != b.material) out.insert("the shading");
  if (a.contourValue != b.contourValue || a.contourColor != b.contourColor) out.insert("the iso-surface");
  if (a.background != b.background) out.insert("the background");
  if (a.opacityUnitDistance != b.opacityUnitDistance) out.insert("the opacity unit distance");
  if (a.sliceOrigin != b.sliceOrigin) out.insert("the slice");
}

void movieOf(const ParaViewExport& e, const volume::Volume& v, render::ParaViewView& pv) {
  render::ParaViewAnimation& a = pv.animation;
  a.frames = static_cast<int>(e.movie.size());
  a.seconds = e.seconds;
  a.fps = e.fps;
  std::set<std::string> changed;
  for (const RaycasterSettings& rs : e.movie) {
    const render::ParaViewView f = paraViewViewOf(rs, v, e.width, e.height);
    a.cameras.push_back(f.camera);
    if (a.series) a.dataTimes.push_back(e.series->frames[frameOf(rs, *e.series)].time);
    changedBesidesCamera(f, pv, changed);
  }
  if (changed.empty()) return;
  std::string what;
  for (const auto& c : changed) what += (what.empty() ? "" : ", ") + c;
  pv.skipped.push_back("the animation of " + what + ": ParaView's movie holds the session's (only the camera and " +
                       "the time step move there)");
}
}  // namespace

render::ParaViewView paraViewViewOf(const RaycasterSettings& rs, const volume::Volume& v, int w, int h) {
  render::ParaViewView pv;
  pv.dataFile = "volume.vti";
  pv.width = w;
  pv.height = h;
  modeOf(rs, v, pv);
  lightingOf(rs.render, pv);
  // The lab's slicer, MIP and average are unlit grey: so are ParaView's.
  if (pv.mode == ParaViewMode::Slice || pv.mode == ParaViewMode::Mip || pv.mode == ParaViewMode::Average)
    pv.shade = false;
  extrasOf(rs.render, pv);
  const auto& g = v.geometry;
  pv.opacityUnitDistance =
      rs.render.opacityUnitDistance > 0.0f ? rs.render.opacityUnitDistance : static_cast<float>(g.minSpacing());
  const render::VolumeCamera cam = volumeCamera(rs, g, v.dims, w, h);
  pv.camera = render::specOfCamera(cam, h);
  pv.background = rs.render.background;
  pv.sliceOrigin = glm::vec3(g.toWorld(0.5 * (glm::dvec3(v.dims) - 1.0)));
  pv.sliceNormal = -cam.forward;
  return pv;
}

render::ParaViewView exportForParaView(const RaycasterSettings& rs, const volume::Volume& v, const ParaViewExport& e) {
  if (v.empty()) throw Error("paraview-export", "no volume to export");
  io::pieceExtents(v.dims.z, e.pieces);  // checks the count before anything is written
  std::error_code ec;
  std::filesystem::create_directories(e.dir, ec);
  if (ec) throw Error(e.dir, "cannot create the folder: " + ec.message());
  render::ParaViewView pv = paraViewViewOf(rs, v, e.width, e.height);
  pv.madeBy = e.madeBy;
  const std::string dir = e.dir.empty() || e.dir.back() == '/' ? e.dir : e.dir + "/";
  pv.animation.series = e.series && e.series->size() > 1;
  if (pv.animation.series) {
    pv.animation.stillTime = e.series->frames[frameOf(rs, *e.series)].time;
    writeSeries(e, dir, pv);
  } else if (e.pieces > 1) {
    pv.dataFile = "volume.pvti";
    io::writePvti(dir + pv.dataFile, v, e.pieces);
  } else {
    io::writeVolume(dir + pv.dataFile, v);
  }
  if (!e.movie.empty()) movieOf(e, v, pv);
  const std::string script = render::paraViewScript(pv);
  io::writeFileAtomic(dir + "view.py", script.data(), script.size());
  return pv;
}

void addParaViewMovie(const AppState& state, Side side, double duration, const std::string& source,
                      const std::string& durationHint, std::vector<std::string>& more, ParaViewExport& e) {
  if (state.animation.tracks.empty() && !e.series && duration <= 0.0) return;
  const Animation a = prepareAnimation(state, source, duration, e.fps, more, durationHint);
  e.seconds = a.seconds;
  e.movie = volumeViews(a, side);
}

}  // namespace vislab::app
