// The scene of a render: the volume and its helpers (render_scene.h).
#include "cli/render_scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <filesystem>

#include "vislab/io/mesh_io.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"
#include "vislab/io/volume_io.h"
#include "vislab/io/volume_series.h"
#include "vislab/render/scene_memory.h"
#include "vislab/render/settings_fields.h"
#include "vislab/surface/isosurface.h"
#include "vislab/surface/label_surfaces.h"
#include "vislab/util/error.h"
#include "vislab/util/memory.h"

namespace vislab::cli {

namespace {
// The gradients, the 2D TF's third axis and the occlusion grid, where `needs` asks for them.
void addDerived(const render::RenderSettings& s, const render::SceneNeeds& needs, bool report, SceneData& d,
                ProgressLine& line) {
  render::Scene& sc = d.scene;
  const auto& v = d.voxels();
  if (needs.gradients) {
    line.step("gradients");
    d.gradients = volume::computeGradients(v, s.gradientScheme);
  }
  if (needs.gradientsSampled) sc.gradients = &d.gradients;
  sc.gradientsFromVoxels = needs.gradientsFromVoxels && !needs.gradients;
  if (needs.secondDerivative) {
    line.step("second derivative");
    d.second = volume::computeSecondDerivative(d.gradients, d.voxels().geometry);
    sc.second = &d.second;
  }
  if (!needs.occlusionOpacity) return;
  line.step("ambient occlusion");
  const auto t0 = std::chrono::steady_clock::now();
  const auto opacity = render::occlusionOpacity(s, v, sc.tf, sc.tf2d, &d.gradients, sc.second);
  d.occlusion =
      render::computeOcclusion(v.dims, opacity, s.aoRadius, s.aoSamples, 0, &d.gradients, nullptr, nullptr, v.geometry);
  if (report)  // computed once per TF: reported on its own
    std::printf("occlusion grid %d x %d x %d: %.3f ms\n", d.occlusion.dims.x, d.occlusion.dims.y, d.occlusion.dims.z,
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  sc.occlusion = &d.occlusion;
}

// The 16-bit copies of the CPU packets (optional speed-ups): built where exact and where they fit beside the rest. A
// single Phong picture has no gradients to copy (shadingNeeds: it differentiates the voxels).
void addCompactCopies(const std::string& path, render::SceneNeeds needs, uint64_t available, SceneData& d,
                      ProgressLine& line) {
  render::Scene& sc = d.scene;
  if (d.gradients.empty()) needs.compactGradients = false;
  if (!needs.compact) return;
  if (render::totalBytes(render::memoryEstimate(d.voxels().dims, needs, d.voxels().bytesPerVoxel())) > available) {
    std::fprintf(stderr, "note: %s: the 16-bit copies are left out (they would not fit in %s): slower rendering\n",
                 path.c_str(), util::formatBytes(available).c_str());
    return;
  }
  line.step("16-bit copies");
  d.compact = volume::compactVolume(d.voxels());
  if (!d.compact.empty()) sc.compact = &d.compact;
  if (needs.compactGradients) d.compactGradients = volume::compactGradients(d.gradients, d.voxels());
  if (!d.compactGradients.empty()) sc.compactGradients = &d.compactGradients;
}

// Stored gradients or the voxels differentiated where the Phong packets sample (render::withoutStoredGradients):
// a single picture differentiates (computing a gradient volume takes longer than the 10-20% of one frame it saves),
// a scene of many frames stores them where they fit and make frames faster (render::storedGradientsPay).
render::SceneNeeds shadingNeeds(const std::string& path, const volume::Volume& v, const render::SceneNeeds& full,
                                const render::SceneNeeds& least, bool manyFrames, uint64_t available) {
  if (!full.gradientsFromVoxels || !manyFrames || !render::storedGradientsPay(v.dims)) return least;
  const auto estimate = render::memoryEstimate(v.dims, render::withoutCompactCopies(full), v.bytesPerVoxel());
  if (render::totalBytes(estimate) <= available) return full;
  std::fprintf(stderr,
               "note: %s: no gradient volume (it would not fit in %s): the voxels are differentiated where "
               "they are sampled, slower frames\n",
               path.c_str(), util::formatBytes(available).c_str());
  return least;
}

// --tf and --tf2d: a file, or the JSON itself (what --print-command writes, so that its line needs no file).
bool inlineJson(const std::string& arg) {
  const size_t at = arg.find_first_not_of(" \t\r\n");
  return at != std::string::npos && arg[at] == '\x7b';  // an opening brace (spelled so for tools/function_lengths.py)
}
tf::TransferFunction1D tfArgument(const std::string& arg) {
  return inlineJson(arg) ? tf::parseTf(arg, "--tf") : tf::readTfFile(arg);
}
tf::TransferFunction2D tf2dArgument(const std::string& arg) {
  return inlineJson(arg) ? tf::parseTf2d(arg, "--tf2d") : tf::readTf2dFile(arg);
}

// The scene needs of these settings (render::sceneNeeds) and the least of them (gradients not stored).
struct NeedsOf {
  render::SceneNeeds full, least;
};
NeedsOf needsOf(const render::RenderSettings& s, const app::RaycasterSettings& rs, const tf::TransferFunction2D& tf2d) {
  const bool third = std::any_of(tf2d.widgets.begin(), tf2d.widgets.end(),
                                 [](const tf::Widget2D& x) { return x.secondLo > -1.0f || x.secondHi < 1.0f; });
  const render::SceneNeeds full = render::sceneNeeds(s, rs.gpu, third);
  return {full, render::withoutStoredGradients(full)};
}
tf::TransferFunction2D tf2dOf(const SceneInputs& o, const app::RaycasterSettings& rs) {
  return !o.tf2d.empty() ? tf2dArgument(o.tf2d) : tf::TransferFunction2D{rs.tf2dWidgets};
}
}  // namespace

namespace {
// A TF argument's file as it is now (its time and size); "" for inline JSON and no file.
std::string fileStamp(const std::string& arg) {
  std::error_code e;
  if (arg.empty() || arg.front() == '\x7b' || !std::filesystem::is_regular_file(arg, e)) return "";
  const auto time = std::filesystem::last_write_time(arg, e).time_since_epoch().count();
  return std::to_string(time) + ":" + std::to_string(std::filesystem::file_size(arg, e));
}
}  // namespace

std::string sceneKey(const SceneInputs& in, const app::RaycasterSettings& rs) {
  std::string key =
      rs.volume + "|" + rs.volumeArray + "|" + std::to_string(rs.frame) + "|" + in.tf + "|" + fileStamp(in.tf) + "|" +
      in.tf2d + "|" + fileStamp(in.tf2d) +
      (rs.gpu ? "|gpu|" : "|cpu|") +  // the GPU builds its own skip bound, and no 16-bit copies
      rs.meshFile + "|" + fileStamp(rs.meshFile) + "|" + rs.labels + "|" + fileStamp(rs.labels) + "|" + rs.labelTable +
      "|" + fileStamp(rs.labelTable) + "|" + rs.labelsShown + "|" + std::to_string(static_cast<int>(rs.labelsAs)) +
      "|" +
      (app::labelsOverSlice(rs) ? std::to_string(static_cast<int>(rs.labelOverlay)) + "," + std::to_string(rs.labelFill)
                                : "") +
      "|" + (rs.surface ? std::to_string(rs.surfaceValue) + "," + std::to_string(rs.surfaceSmooth) : "") + "|";
  for (const auto& f : render::renderFields()) key += fields::formatValue(f, f.get(rs.render)) + ';';
  char buf[160];
  for (const auto& p : rs.tfPoints) {
    std::snprintf(buf, sizeof buf, "|%.9g,%.9g,%.9g,%.9g,%.9g", p.value, p.rgba.x, p.rgba.y, p.rgba.z, p.rgba.w);
    key += buf;
  }
  for (const auto& w : rs.tf2dWidgets) {
    std::snprintf(buf, sizeof buf, "|%.9g,%.9g,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", w.intensity, w.radius,
                  static_cast<int>(w.shape), w.gradientLo, w.gradientHi, w.secondLo, w.secondHi, w.color.x, w.color.y,
                  w.color.z, w.color.w);
    key += buf;
  }
  return key;
}

std::pair<float, float> rangeOfSeries(const std::string& spec) {
  const io::SeriesValues v = io::seriesValues(io::openSeries(spec));
  return {v.lo, v.hi};
}

volume::Volume readSceneVolume(const SceneInputs& o, const app::RaycasterSettings& rs, const render::RenderSettings& s,
                               io::LoadProgress& progress) {
  const NeedsOf needs = needsOf(s, rs, tf2dOf(o, rs));
  progress.available = util::availableMemory();
  progress.helperBytes = [least = needs.least](glm::ivec3 dims, size_t bytesPerVoxel) {
    return render::helperBytes(dims, render::withoutCompactCopies(least), bytesPerVoxel);
  };
  VolumeArgs read = o.read;  // a session's frame of its series, unless the line picks one
  if (read.frame < 0 && !read.time && rs.frame > 0) read.frame = rs.frame;
  volume::Volume v = readVolumeWith(rs.volume, read, &progress);
  volume::floatWhereSmall(v);
  if (v.empty()) throw Error(rs.volume, "the volume is empty");
  if (rs.seriesRange) {
    const auto range = o.seriesRange ? *o.seriesRange : rangeOfSeries(rs.volume);
    v.minValue = range.first, v.maxValue = range.second;
  }
  return v;
}

namespace {
// The segmentation of the settings: its labels' surfaces (unless it is a mask alone) and, on the volume's grid, the
// labels shown as a mask (Scene::keep) and over the slicer's plane (Scene::sliceLabels).
void addLabels(const app::RaycasterSettings& rs, SceneData& d, ProgressLine& line) {
  line.step("labels");
  // Over the slicer the labels show on its plane instead of as surfaces (which would hide it).
  const bool mask = app::labelsMask(rs), slice = app::labelsOverSlice(rs);
  const bool surfaces = rs.labelsAs != app::LabelsAs::Mask && !slice;
  surface::IsosurfaceSettings is;
  is.smooth = rs.surfaceSmooth;  // a label's mask is binary: smoothing takes its voxel steps away
  auto sg = surface::readSegmentation(rs.labels, surfaces || slice ? rs.labelTable : "", rs.labelsShown, surfaces,
                                      mask || slice ? &d.voxels() : nullptr, is);
  d.labelGrid = std::move(sg.onGrid);
  if (mask) d.scene.keep = &d.labelGrid;
  if (slice) {
    d.sliceLabels = {&d.labelGrid, render::labelColors(sg.gridLabels), rs.labelOverlay, rs.labelFill};
    d.scene.sliceLabels = &d.sliceLabels;
  }
  if (surfaces) d.labelMeshes = std::move(sg.surfaces);
  for (const int l : sg.missing) std::fprintf(stderr, "note: label %d is not in %s\n", l, rs.labels.c_str());
  if (!sg.gridNote.empty()) std::fprintf(stderr, "note: %s\n", sg.gridNote.c_str());
}

// The meshes of the settings (the mesh file, the iso-surface) in the settings' colour and opacity.
void addMeshes(const app::RaycasterSettings& rs, const render::RenderSettings& s, SceneData& d, ProgressLine& line) {
  d.fileMesh = {}, d.surfaceMesh = {}, d.labelMeshes = {}, d.labelGrid = {}, d.sliceLabels = {};
  d.meshes.reset();
  d.scene.keep = nullptr;
  d.scene.sliceLabels = nullptr;
  if (!rs.meshFile.empty()) {
    line.step("mesh");
    d.fileMesh = io::readMesh(rs.meshFile);
  }
  if (rs.surface) {
    line.step("surface");
    std::string note;
    d.surfaceMesh = surface::viewSurface(d.voxels(), rs.surfaceValue, rs.surfaceSmooth, nullptr, nullptr, &note);
    if (!note.empty()) std::fprintf(stderr, "note: %s\n", note.c_str());
  }
  if (!rs.labels.empty()) addLabels(rs, d, line);
  if (rs.meshFile.empty() && !rs.surface && d.labelMeshes.empty()) return;
  std::vector<render::SceneMesh> list = {{&d.fileMesh, s.meshColor, s.meshOpacity},
                                         {&d.surfaceMesh, s.meshColor, s.meshOpacity}};
  for (const auto& ls : d.labelMeshes)  // in the table's colour and opacity; hidden ones left out
    if (ls.label.visible) list.push_back({&ls.mesh, ls.label.color, ls.label.opacity});
  d.meshes = std::make_unique<render::SceneMeshes>(std::move(list));
  d.scene.meshes = d.meshes.get();
}
}  // namespace

void deriveScene(const SceneInputs& o, const app::RaycasterSettings& rs, render::RenderSettings& s, SceneData& d,
                 uint64_t available, ProgressLine& line) {
  d.gradients = {}, d.second = {}, d.occlusion = {}, d.bricks = {}, d.bound = {}, d.compact = {};
  d.compactGradients = {};
  d.scene = render::Scene{};
  render::Scene& sc = d.scene;
  sc.tf2d = tf2dOf(o, rs);
  const NeedsOf both = needsOf(s, rs, sc.tf2d);
  const auto& v = d.voxels();
  const render::SceneNeeds needs = shadingNeeds(rs.volume, v, both.full, both.least, o.manyFrames, available);
  if (std::isnan(s.isoValue)) s.isoValue = 0.5f * (v.minValue + v.maxValue);
  const tf::TransferFunction1D tf1 = !o.tf.empty() ? tfArgument(o.tf)
                                     : !rs.tfPoints.empty()
                                         ? tf::TransferFunction1D(rs.tfPoints)
                                         : tf::TransferFunction1D::courseDefault(v.minValue, v.maxValue);
  sc.volume = &v;
  sc.tf = tf::makeTable(tf1, v.minValue, v.maxValue);
  addDerived(s, needs, o.reportTimes, d, line);
  line.step("bricks");
  d.bricks = render::buildBricks(v);
  render::classifyBricks(d.bricks, sc.tf);
  sc.bricks = &d.bricks;
  addMeshes(rs, s, d, line);
  if (rs.gpu || !needs.skipBound) return;  // the GPU builds its own bound, per voxel
  line.step("skip bound");
  d.bound = volume::boundGrid(v);
  sc.skipBound = &d.bound;
  addCompactCopies(rs.volume, needs, available, d, line);
}

void buildScene(const SceneInputs& o, const app::RaycasterSettings& rs, render::RenderSettings& s, SceneData& d,
                io::LoadProgress& progress, ProgressLine& line) {
  d.volume = readSceneVolume(o, rs, s, progress);
  deriveScene(o, rs, s, d, progress.available, line);
}

void writeImage(const std::string& path, const render::Image& img) {
  const std::string ext = io::detail::extensionOf(path);
  const int w = img.width, h = img.height;
  if (ext == ".npy") {
    io::writeNpy(path, {static_cast<size_t>(h), static_cast<size_t>(w), 4}, &img.pixels[0].x);
  } else if (ext == ".png") {
    const auto px = render::toRgba8(img);
    io::writePng(path, w, h, 4, px.data());
  } else {
    throw Error("--out " + path, "write .png or .npy");
  }
}

}  // namespace vislab::cli
