#include "model/volume_pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <initializer_list>

#include <glm/gtc/quaternion.hpp>

#include "settings/raycaster_fields.h"
#include "vislab/render/scene_memory.h"
#include "vislab/util/error.h"
#include "vislab/util/memory.h"
#include "vislab/util/pixel_hash.h"
#include "vislab/volume/half_resolution.h"

namespace vislab::app {

namespace {
// The bytes a vector holds.
template <typename V>
uint64_t bytesOf(const V& v) {
  return static_cast<uint64_t>(v.capacity()) * sizeof(typename V::value_type);
}

// The bytes held by a scene's voxels and by each of its helpers, voxels first (render::sceneMemory's blocks; the
// occlusion opacity is transient, held only while the occlusion grid is computed).
std::vector<render::MemoryItem> memoryOf(const VolumeScene& s) {
  const GradientSet none;
  const GradientSet& g = s.gradients ? *s.gradients : none;
  using B = render::SceneBlock;
  return render::sceneMemory([&](B b) -> uint64_t {
    switch (b) {
      case B::Voxels:
        return s.volume.voxelBytes();
      case B::Bricks:
        return bytesOf(s.bricks.minV) + bytesOf(s.bricks.maxV) + bytesOf(s.bricks.empty);
      case B::Gradients:
        return bytesOf(g.gradients.data);
      case B::SecondDerivative:
        return bytesOf(g.second.data);
      case B::SkipBound:
        return bytesOf(s.skipBound.max);
      case B::Compact:
        return s.compact ? bytesOf(s.compact->value) : 0;
      case B::CompactGradients:
        return bytesOf(g.compactGradients.twice);
      case B::OcclusionOpacity:
        return 0;
      case B::Histograms:
        return bytesOf(s.histogram.counts) + bytesOf(g.histogram2d.counts) + bytesOf(g.histogramSecond.counts);
    }
    return 0;
  });
}

// Runs named steps in order as a job's progress (step name and fraction); cancel is checked between them.
void runSteps(const std::string& what, io::LoadProgress& p,
              std::initializer_list<std::pair<const char*, std::function<void()>>> steps) {
  const float n = static_cast<float>(steps.size());
  float i = 0;
  for (const auto& [name, step] : steps) {
    if (p.cancel) throw Error(what, "cancelled");
    p.step = name;
    p.fraction = i++ / n;
    step();
  }
}

// What a lab scene holds beside its voxels from the start (the gradients come when something needs them).
render::SceneNeeds sceneBaseNeeds() {
  render::SceneNeeds n;
  n.skipBound = n.compact = n.histograms = true;
  return n;
}

std::shared_ptr<VolumeScene> loadScene(const std::string& path,
                                       const std::function<volume::Volume(io::LoadProgress*)>& read, bool frame,
                                       io::LoadProgress& p) {
  auto s = std::make_shared<VolumeScene>();
  s->path = path;
  const render::SceneNeeds needs = sceneBaseNeeds();
  p.available = util::availableMemory();  // refused before the voxels are allocated when the rest will not fit
  p.helperBytes = [needs](glm::ivec3 d, size_t bytesPerVoxel) {
    return render::helperBytes(d, render::withoutCompactCopies(needs), bytesPerVoxel);
  };
  s->volume = read(&p);
  // A series' frame of 16-bit voxels stays as read: the packets march those bits, as they would its 16-bit copy,
  // and the float copy would cost a frame's time and twice its memory (a third of the frames cached).
  const bool sixteen = s->volume.isNative() && s->volume.bytesPerVoxel() == 2;
  if (!(frame && sixteen)) volume::floatWhereSmall(s->volume);
  if (s->volume.empty()) throw Error(path, "the volume is empty");
  // The 16-bit copies only speed the CPU packets up: left out where they would not fit.
  const bool room =
      render::totalBytes(render::memoryEstimate(s->volume.dims, needs, s->volume.bytesPerVoxel())) <= p.available;
  if (!room) s->volume.warnings.push_back("the 16-bit copies are left out (no room in memory): slower CPU renders");
  runSteps(path, p,
           {{"bricks", [&] { s->bricks = render::buildBricks(s->volume); }},
            {"histogram", [&] { s->histogram = volume::histogram1D(s->volume, 256); }},
            {"skip bound", [&] { s->skipBound = volume::boundGrid(s->volume); }},
            {"16-bit copies", [&] {
               if (room) s->compact = std::make_shared<volume::CompactVolume>(volume::compactVolume(s->volume));
             }}});
  return s;
}

// The bytes of a gradient set with or without its 16-bit copy and second derivative (render::memoryEstimate's).
uint64_t gradientSetBytes(glm::ivec3 dims, bool compact, bool second) {
  render::SceneNeeds g;
  g.gradients = true;
  g.secondDerivative = second;
  g.compactGradients = compact;
  return render::totalBytes(render::memoryEstimate(dims, g)) - render::totalBytes(render::memoryEstimate(dims, {}));
}

// The gradient set of sc's volume (on a job's thread): refused when it would not fit beside what sc holds.
std::shared_ptr<const GradientSet> buildGradientSet(std::shared_ptr<const VolumeScene> sc,
                                                    volume::GradientScheme scheme, bool second, uint64_t held,
                                                    io::LoadProgress& p) {
  const glm::ivec3 d = sc->volume.dims;
  const uint64_t available = util::availableBeside(held);
  util::requireMemory(sc->path + ": gradients", gradientSetBytes(d, false, second), available);
  const bool room = gradientSetBytes(d, true, second) <= available;
  auto g = std::make_shared<GradientSet>();
  g->scheme = scheme;
  g->withSecond = second;
  runSteps(sc->path, p,
           {{"gradients", [&] { g->gradients = volume::computeGradients(sc->volume, scheme); }},
            {"16-bit gradients",
             [&] {
               if (room) g->compactGradients = volume::compactGradients(g->gradients, sc->volume);
             }},
            {"second derivative",
             [&] {
               if (second) g->second = volume::computeSecondDerivative(g->gradients, sc->volume.geometry);
             }},
            {"histograms", [&] {
               g->histogram2d = volume::histogram2D(sc->volume, g->gradients, 256, 128);
               if (second) g->histogramSecond = volume::histogramValueSecond(sc->volume, g->second, 256, 128);
             }}});
  return g;
}

// The drag preview of `full` and its helpers (on a job's thread), without gradients (built for it when the settings
// shade: VolumePipeline::updatePreview): refused when it would not fit beside what `full` holds.
std::shared_ptr<VolumeScene> buildPreview(std::shared_ptr<const VolumeScene> full, uint64_t held, io::LoadProgress& p) {
  const glm::ivec3 hd = VolumePipeline::previewDims(full->volume.dims);
  render::SceneNeeds n = sceneBaseNeeds();
  n.histograms = false;
  const uint64_t available = util::availableBeside(held);
  util::requireMemory(full->path + ": drag preview", render::totalBytes(render::memoryEstimate(hd, n)), available);
  auto s = std::make_shared<VolumeScene>();
  s->path = full->path;
  runSteps(full->path, p,
           {{"preview",
             [&] {
               s->volume = volume::halfResolution(full->volume);
               while (s->volume.dims != hd) s->volume = volume::halfResolution(s->volume);
             }},
            {"preview bricks", [&] { s->bricks = render::buildBricks(s->volume); }},
            {"preview skip bound", [&] { s->skipBound = volume::boundGrid(s->volume); }},
            {"preview 16-bit copy",
             [&] { s->compact = std::make_shared<volume::CompactVolume>(volume::compactVolume(s->volume)); }}});
  return s;
}

// A CPU render's volume and gradients: the set where one is built, else, for Phong, the voxels' differences.
void setVolumeAndGradients(render::Scene& scene, const VolumeScene& sc, const GradientSet* g,
                           const render::RenderSettings& s) {
  scene.volume = &sc.volume;
  scene.gradients = g ? &g->gradients : nullptr;
  scene.gradientsFromVoxels = !g && render::shadesFromVoxels(s, false);
  scene.second = g ? g->secondOrNull() : nullptr;
}

// The preview can stand in for the volume under these settings: the CPU, no 2D TF, no occlusion grid.
bool previewApplies(const RaycasterSettings& rs) {
  return !rs.gpu && rs.render.mode != render::Mode::Tf2d && rs.render.aoStrength <= 0.0f;
}

// A hash of what the occlusion grid depends on: the classification (TF or 2D TF), radius and samples.
size_t occlusionKey(const RaycasterSettings& rs, const VolumeScene* sc, unsigned gradientRevision) {
  const auto& g = rs.render;
  size_t k = std::hash<const void*>{}(sc) ^ gradientRevision * 7919u;
  auto mix = [&](auto v) { k = k * 1000003u ^ std::hash<decltype(v)>{}(v); };
  const bool twoD = g.mode == render::Mode::Tf2d;
  mix(static_cast<int>(g.mode == render::Mode::Iso ? 1 : twoD ? 2 : 0)), mix(g.aoRadius), mix(g.aoSamples);
  if (g.mode == render::Mode::Iso) {
    mix(g.isoValue);
  } else if (twoD) {
    for (const auto& w : rs.tf2dWidgets)
      mix(w.intensity), mix(w.radius), mix(w.color.w), mix(static_cast<int>(w.shape)), mix(w.gradientLo),
          mix(w.gradientHi), mix(w.secondLo), mix(w.secondHi);
  } else {
    for (const auto& p : rs.tfPoints) mix(p.value), mix(p.rgba.w);
  }
  return k;
}

// The labels' mask and the slicer's labels into a scene whose volume is set, where they lie on its grid.
void attachLabels(render::Scene& scene, const volume::Volume* keep, const render::SliceLabels* sliceLabels) {
  const glm::ivec3 dims = scene.volume->dims;
  scene.keep = keep && keep->dims == dims ? keep : nullptr;
  scene.sliceLabels = sliceLabels && sliceLabels->indices->dims == dims ? sliceLabels : nullptr;
}

// A hash of everything that changes the picture: the settings (raycaster_fields.h), the scene and the size.
size_t renderKey(const RaycasterSettings& rs, const VolumeScene* sc, int w, int h, unsigned revision) {
  size_t k = std::hash<const void*>{}(sc) ^ revision * 2654435761u;
  auto mix = [&](auto v) { k = k * 1000003u ^ std::hash<decltype(v)>{}(v); };
  mix(w), mix(h), mix(renderSettingsKey(rs));
  return k;
}
}  // namespace

VolumePipeline::~VolumePipeline() {
  stopRender();
  loading_.drop();
  ahead_.drop();
  if (occlusionCancel_) occlusionCancel_->store(true);
  if (occlusionJob_.valid()) occlusionJob_.wait();
  deriving_.drop();
  previewing_.drop();
  previewDeriving_.drop();
}

void VolumePipeline::updatePreview(const RaycasterSettings& rs) {
  if (previewing_.done(blocking_)) {
    try {
      scene_->preview = previewing_.take();
    } catch (const std::exception& e) {  // no room (or cancelled): the drags render the volume itself
      scene_->volume.warnings.push_back(std::string("no half-resolution drag preview: ") + e.what());
    }
  }
  if (previewDeriving_.done(blocking_)) {
    try {
      scene_->preview->gradients = previewDeriving_.take();  // renders hold the set they started with
    } catch (const std::exception& e) {                      // the shaded drags render the volume itself
      scene_->volume.warnings.push_back(std::string("no gradients for the drag preview: ") + e.what());
    }
  }
  // One job at a time, after the volume's own gradients (every job counts the memory the others hold).
  if (!previewApplies(rs) || previewing_.running() || deriving_.running() || previewDeriving_.running()) return;
  if (!scene_->preview) {  // one try per volume
    // Not while a series plays: each frame would start one that the next frame drops (built once it stops).
    if (playing_ || previewFor_ == sceneSerial_ || scene_->volume.voxelCount() < kPreviewVoxels) return;
    previewFor_ = sceneSerial_;
    const uint64_t held = render::totalBytes(memoryInUse());
    previewing_.start([full = std::shared_ptr<const VolumeScene>(scene_), held](io::LoadProgress& p) {
      return buildPreview(full, held, p);
    });
  } else {  // its gradients once the settings shade, in their scheme: one try per volume and scheme
    const volume::GradientScheme scheme = rs.render.gradientScheme;
    const auto& have = scene_->preview->gradients;
    const size_t key = sceneSerial_ * 8u + static_cast<size_t>(scheme) + 1;
    const render::SceneNeeds needs = render::sceneNeeds(rs.render, false, false);
    if (!needs.gradients || (have && have->scheme == scheme) || previewDeriveFor_ == key) return;
    previewDeriveFor_ = key;
    const uint64_t held = render::totalBytes(memoryInUse());
    // Phong drags can differentiate the preview's voxels: gradients only where they fit, and no note otherwise.
    const glm::ivec3 pd = scene_->preview->volume.dims;
    if (needs.gradientsFromVoxels &&
        (!render::storedGradientsPay(pd) || gradientSetBytes(pd, false, false) > util::availableBeside(held)))
      return;
    previewDeriving_.start([pv = std::shared_ptr<const VolumeScene>(scene_->preview), scheme,
                            held](io::LoadProgress& p) { return buildGradientSet(pv, scheme, false, held, p); });
  }
  if (blocking_) updatePreview(rs);
}

std::shared_ptr<const VolumeScene> VolumePipeline::usablePreview(const RaycasterSettings& rs) const {
  const auto& p = scene_->preview;
  const render::RenderSettings& g = rs.render;
  // The labels' mask and the slicer's labels are on the volume's grid
  if (!p || !previewApplies(rs) || surfaces_.keep(rs) || surfaces_.sliceLabels(rs)) return nullptr;
  const render::SceneNeeds needs = render::sceneNeeds(g, false, false);
  if (needs.gradients && !needs.gradientsFromVoxels && (!p->gradients || p->gradients->scheme != g.gradientScheme))
    return nullptr;
  return p;
}

// The 16-bit copy only speeds the CPU packets up; gradients that a setting needs come first: where they would not fit
// beside it but would without it, it goes (after the running render that reads it).
void VolumePipeline::yieldCompactCopy(bool second) {
  if (!scene_->compact || scene_->gradients) return;
  const uint64_t held = render::totalBytes(memoryInUse()), need = gradientSetBytes(scene_->volume.dims, false, second);
  const uint64_t copy = bytesOf(scene_->compact->value);
  const uint64_t available = util::availableBeside(held);  // the copy's bytes come back to it either way
  if (need <= available || need > available + copy) return;
  stopRender();  // after the running render that reads it
  scene_->compact.reset();
  scene_->volume.warnings.push_back("the 16-bit copies made room for the gradients: slower CPU renders");
}

// Whether a gradient set fits beside what the view holds. Where Phong can differentiate the voxels instead, one
// that does not is no error: the view notes it once and shades from the voxels (slower frames, no gradient volume).
bool VolumePipeline::gradientSetFits(bool second) {
  const uint64_t need = gradientSetBytes(scene_->volume.dims, false, second);
  if (need <= util::availableBeside(render::totalBytes(memoryInUse()))) return true;
  failedDeriveKey_ = deriveKey_;
  scene_->volume.warnings.push_back("no room for gradients (" + util::formatBytes(need) +
                                    "): Phong differentiates the voxels where it samples, slower frames");
  return false;
}

void VolumePipeline::updateGradients(const RaycasterSettings& rs) {
  if (deriving_.done(blocking_)) {
    try {
      scene_->gradients = deriving_.take();  // running renders keep the set they started with
      ++gradientRevision_;
    } catch (const std::exception& e) {
      error_ = std::string("error: ") + e.what();
      failedDeriveKey_ = deriveKey_;
    }
  }
  const volume::GradientScheme scheme = rs.render.gradientScheme;
  // The lab's 2D TF editor always offers the third axis (f''): the 2D TF mode asks for the second derivative.
  const render::SceneNeeds needs = render::sceneNeeds(rs.render, rs.gpu, true);
  if (!needs.gradients || deriving_.running() || previewing_.running()) return;
  const bool second = needs.secondDerivative;
  if (scene_->gradients && scene_->gradients->scheme == scheme && (scene_->gradients->withSecond || !second)) return;
  // What asked for the set: a refused or cancelled one is asked for again once one of these changes (not the camera).
  const render::RenderSettings& g = rs.render;
  size_t key = std::hash<const void*>{}(scene_.get());
  for (int x : std::initializer_list<int>{static_cast<int>(scheme), second, static_cast<int>(g.shading),
                                          static_cast<int>(g.mode), rs.gpu, g.aoStrength > 0.0f, g.boundaryK > 0.0f,
                                          g.silhouetteK > 0.0f})
    key = key * 1000003u ^ static_cast<size_t>(x + 1);
  if (key == failedDeriveKey_) return;
  deriveKey_ = key;
  if (needs.gradientsFromVoxels && !render::storedGradientsPay(scene_->volume.dims)) return;  // the voxels are faster
  if (needs.gradientsFromVoxels && !gradientSetFits(second)) return;
  if (!needs.gradientsFromVoxels) yieldCompactCopy(second);
  const uint64_t held = render::totalBytes(memoryInUse());  // an old set stays until the new one is done
  deriving_.start([sc = std::shared_ptr<const VolumeScene>(scene_), scheme, second, held](io::LoadProgress& p) {
    p.step = "gradients";
    return buildGradientSet(sc, scheme, second, held, p);
  });
  if (blocking_) updateGradients(rs);
}

void VolumePipeline::dropOcclusionJob() {
  if (!occlusionJob_.valid()) return;
  occlusionCancel_->store(true);
  occlusionJob_.wait();
  occlusionJob_ = {};
}

OcclusionStatus VolumePipeline::occlusionStatus() const {
  OcclusionStatus st;
  st.computing = occlusionJob_.valid();
  st.progress = occlusionProgress_ ? occlusionProgress_->load() : 0.0f;
  st.ms = occlusionMs_;
  if (occlusion_) st.dims = occlusion_->dims;
  return st;
}

std::vector<render::MemoryItem> VolumePipeline::memoryInUse() const {
  if (!scene_) return {};
  std::vector<render::MemoryItem> items = memoryOf(*scene_);
  items.push_back({"occlusion grid", occlusion_ ? bytesOf(occlusion_->data) : 0});
  if (scene_->preview) items.push_back({"drag preview", render::totalBytes(memoryOf(*scene_->preview))});
  uint64_t cached = 0;  // a series' frames read besides the shown one
  for (const auto& [k, sc] : cache_)
    if (sc != scene_) cached += render::totalBytes(memoryOf(*sc));
  items.push_back({"cached frames", cached});
  std::erase_if(items, [](const render::MemoryItem& m) { return m.bytes == 0; });
  return items;
}

void VolumePipeline::updateOcclusion(const RaycasterSettings& rs) {
  if (occlusionJob_.valid() &&
      (blocking_ || occlusionJob_.wait_for(std::chrono::seconds(0)) == std::future_status::ready)) {
    auto grid = occlusionJob_.get();
    if (grid && !grid->empty()) {
      occlusion_ = std::move(grid);
      occlusionKey_ = occlusionJobKey_;
      ++occlusionRevision_;
      occlusionMs_ = millisecondsBetween(occlusionStart_, clock_());
    }
  }
  if (!scene_ || rs.render.aoStrength <= 0.0f || !scene_->gradients) return;  // the hemispheres face the gradients
  const size_t key = occlusionKey(rs, scene_.get(), gradientRevision_);
  if (key == occlusionKey_ || (occlusionJob_.valid() && occlusionJobKey_ == key)) return;
  if (occlusionJob_.valid()) {  // outdated: stop it, start the newest when it has returned
    occlusionCancel_->store(true);
    return;
  }
  auto sc = scene_;
  auto grads = scene_->gradients;
  const render::RenderSettings settings = rs.render;
  const auto table = tfTable(rs, sc->volume);
  const tf::TransferFunction2D tf2{rs.tf2dWidgets};
  const float radius = rs.render.aoRadius;
  const int samples = std::clamp(rs.render.aoSamples, 1, 256);
  occlusionCancel_ = std::make_shared<std::atomic<bool>>(false);
  occlusionProgress_ = std::make_shared<std::atomic<float>>(0.0f);
  occlusionJobKey_ = key;
  occlusionStart_ = clock_();
  occlusionJob_ = std::async(std::launch::async,
                             [sc, grads, settings, table, tf2, radius, samples, cancel = occlusionCancel_,
                              progress = occlusionProgress_]() -> std::shared_ptr<const render::OcclusionVolume> {
                               const auto opacity = render::occlusionOpacity(settings, sc->volume, table, tf2,
                                                                             &grads->gradients, grads->secondOrNull());
                               auto grid = std::make_shared<render::OcclusionVolume>(render::computeOcclusion(
                                   sc->volume.dims, opacity, radius, samples, 0, &grads->gradients, cancel.get(),
                                   progress.get(), sc->volume.geometry));
                               return grid;
                             });
  if (blocking_) updateOcclusion(rs);
}

void VolumePipeline::startLoad(const std::string& label, std::function<volume::Volume(io::LoadProgress*)> read,
                               bool frame) {
  cancelLoad();
  if (loading_.done(true)) finishLoad();  // the cancelled load reports "cancelled"; the newer request follows
  loadingPath_ = label;
  error_.clear();
  loading_.start(
      [label, read = std::move(read), frame](io::LoadProgress& p) { return loadScene(label, read, frame, p); });
}

void VolumePipeline::requestLoad(const std::string& path, const std::string& array) {
  io::ReadOptions options;
  options.array = array;
  ahead_.drop();  // a frame of the series before
  aheadFrame_ = -1;
  cache_.clear();
  series_.reset();
  frameShape_.reset();
  rangeScan_.drop();
  seriesValues_.reset();
  rangeHistogram_.reset();
  readAny_ = false;
  shownFrame_ = readingFrame_ = failedFrame_ = imagedFrame_ = -1;
  wantedFrame_ = 0;
  if (path.rfind("builtin:", 0) != 0) {
    try {
      auto series = std::make_shared<io::VolumeSeries>(io::openSeries(path));
      if (series->size() > 1) {
        cancelLoad();  // a volume still loading would otherwise replace the series' first frame
        if (loading_.done(true)) finishLoad();  // collected (cancelled) before the series starts
        error_.clear();
        series_ = std::move(series);
        return;  // update() reads the frame the settings ask for
      }
    } catch (const std::exception& e) {
      if (io::namesSeries(path)) {  // a single file's problems are the reader's to say
        cancelLoad();
        error_ = std::string("error: ") + e.what();
        return;
      }
    }
  }
  startLoad(path, [path, options](io::LoadProgress* p) { return io::readVolume(path, p, options); });
}

SeriesStatus VolumePipeline::seriesStatus() const {
  SeriesStatus st;
  st.series = series_.get();
  st.shown = shownFrame_;
  st.imaged = imagedFrame_;
  st.reading = readingFrame_;
  if (rangeScan_.running()) st.rangeScan = rangeScan_.progress() ? rangeScan_.progress()->fraction.load() : 0.0f;
  for (const auto& [k, scene] : cache_) st.cached.push_back(k);
  return st;
}

std::function<volume::Volume(io::LoadProgress*)> VolumePipeline::frameReader(int k) const {
  return [series = series_, shape = frameShape_, k](io::LoadProgress* p) {
    return io::readFrame(*series, static_cast<size_t>(k), p, {}, shape.get());
  };
}

void VolumePipeline::startFrameLoad(int k) {
  startLoad(series_->source, frameReader(k), true);
  readingFrame_ = k;  // after startLoad, which collects the job it cancels
}

void VolumePipeline::startAheadLoad(int k) {
  ahead_.start([label = series_->source, read = frameReader(k)](io::LoadProgress& p) {
    return loadScene(label, read, true, p);
  });
  aheadFrame_ = k;
}

uint64_t VolumePipeline::cacheBytes() const {
  uint64_t held = 0;
  for (const auto& [f, scene] : cache_) held += render::totalBytes(memoryOf(*scene));
  return held;
}

bool VolumePipeline::roomForSecondRead() const {
  if (!scene_) return false;
  const uint64_t held = cacheBytes();
  // A frame's need as its load reckons it (loadScene refuses a frame by the same estimate).
  const uint64_t frame =
      render::totalBytes(render::memoryEstimate(scene_->volume.dims, sceneBaseNeeds(), scene_->volume.bytesPerVoxel()));
  try {
    return 2 * frame <= util::availableBeside(held) / 2;
  } catch (const std::exception&) {
    return false;
  }
}

void VolumePipeline::finishAhead() {
  if (!ahead_.done(false)) return;
  const int frame = aheadFrame_;
  aheadFrame_ = -1;
  try {
    auto s = ahead_.take();
    storeFrame(frame, s);
    if (frame == wantedFrame_ && frame != shownFrame_) {
      shownFrame_ = frame;
      error_.clear();
      show(std::move(s));
    }
  } catch (const std::exception&) {
    // Not said here: the frame is read again when it is wanted, and that read reports its error.
  }
}

void VolumePipeline::storeFrame(int k, const std::shared_ptr<VolumeScene>& s) {
  if (!frameShape_) {
    auto shape = std::make_shared<volume::Volume>();
    shape->dims = s->volume.dims;
    shape->geometry = s->volume.geometry;
    frameShape_ = std::move(shape);
  }
  s->ownRange = std::pair{s->volume.minValue, s->volume.maxValue};
  readRange_ = readAny_ ? std::pair{std::min(readRange_.first, s->volume.minValue),
                                    std::max(readRange_.second, s->volume.maxValue)}
                        : *s->ownRange;
  readAny_ = true;
  keepInCache(k, s);
}

void VolumePipeline::keepInCache(int k, std::shared_ptr<VolumeScene> s) {
  cache_[k] = std::move(s);
  // At most 8 frames, and the ones besides the shown within half of what the memory limit leaves.
  uint64_t held = cacheBytes();
  uint64_t room = 0;
  try {
    room = util::availableBeside(held) / 2;
  } catch (const std::exception&) {
  }
  auto far = [&] {
    auto worst = cache_.end();
    for (auto it = cache_.begin(); it != cache_.end(); ++it)
      if (it->first != shownFrame_ && it->first != k &&
          (worst == cache_.end() || std::abs(it->first - wantedFrame_) > std::abs(worst->first - wantedFrame_)))
        worst = it;
    return worst;
  };
  while (cache_.size() > 8 || (cache_.size() > 2 && room < held / cache_.size())) {
    const auto it = far();
    if (it == cache_.end()) break;
    held -= render::totalBytes(memoryOf(*it->second));
    cache_.erase(it);
  }
  if (held > cachePeak_) cachePeak_ = held, cacheRoom_ = room;
}

void VolumePipeline::selectFrame(RaycasterSettings& rs) {
  if (!series_) return;
  const int last = static_cast<int>(series_->size()) - 1;
  rs.frame = std::clamp(rs.frame, 0, last);
  if (rs.frame != wantedFrame_) failedFrame_ = -1;
  wantedFrame_ = rs.frame;
  auto inFlight = [&](int f) {
    return (loading_.running() && readingFrame_ == f) || (ahead_.running() && aheadFrame_ == f);
  };
  if (wantedFrame_ == shownFrame_) {
    // The next frame ahead of the playhead (not when blocking: each frame would wait), and while playing the one
    // after it beside (once a frame has given the series' shape).
    const int next = wantedFrame_ == last ? 0 : wantedFrame_ + 1, after = next == last ? 0 : next + 1;
    if (blocking_ || !error_.empty()) return;
    for (const int f : {next, after}) {
      if (f == after && !playing_) break;
      if (cache_.count(f) || inFlight(f) || f == wantedFrame_) continue;
      if (!loading_.running())
        startFrameLoad(f);
      else if (playing_ && frameShape_ && !ahead_.running() && roomForSecondRead())
        startAheadLoad(f);
    }
    return;
  }
  if (const auto it = cache_.find(wantedFrame_); it != cache_.end()) {
    shownFrame_ = wantedFrame_;
    error_.clear();  // a refused frame's message belongs to that frame
    show(it->second);
    return;
  }
  if (wantedFrame_ != failedFrame_ && !inFlight(wantedFrame_)) startFrameLoad(wantedFrame_);
}

void VolumePipeline::requestLoadRaw(const std::string& path, glm::ivec3 dims, io::VoxelType type, bool big,
                                    size_t header) {
  startLoad(path, [=](io::LoadProgress* p) { return io::readRaw(path, dims, type, big, header, p); });
}

void VolumePipeline::cancelLoad() {
  loading_.cancel();
  deriving_.cancel();
}

VolumeLoadStatus VolumePipeline::loadStatus() const {
  VolumeLoadStatus s;
  s.loading = loading_.running() || deriving_.running();
  const io::LoadProgress* p = loading_.progress() ? loading_.progress() : deriving_.progress();  // the load first
  s.progress = p ? p->fraction.load() : 0.0f;
  s.step = p ? p->step.load() : "";
  s.error = error_;
  s.loaded = scene_ ? scene_->path : "";
  return s;
}

tf::TransferFunction1D VolumePipeline::transferFunction(const RaycasterSettings& rs, const volume::Volume& v) {
  if (rs.tfPoints.empty()) return tf::TransferFunction1D::courseDefault(v.minValue, v.maxValue);
  return tf::TransferFunction1D(rs.tfPoints);
}

tf::TfTable VolumePipeline::tfTable(const RaycasterSettings& rs, const volume::Volume& v, int n) {
  return tf::makeTable(transferFunction(rs, v), v.minValue, v.maxValue, n);
}

void VolumePipeline::finishLoad() {
  if (!loading_.done(blocking_)) return;
  const int frame = readingFrame_;
  readingFrame_ = -1;
  try {
    auto s = loading_.take();
    if (series_ && frame >= 0) {  // a series' frame: into the cache, and shown when it is the one wanted
      storeFrame(frame, s);
      if (frame != wantedFrame_) return;
      shownFrame_ = frame;
    }
    show(std::move(s));
  } catch (const std::exception& e) {
    error_ = std::string("error: ") + e.what();                     // the previous volume (or frame) stays
    if (frame >= 0 && frame == wantedFrame_) failedFrame_ = frame;  // not read again until another is wanted
  }
}

void VolumePipeline::show(std::shared_ptr<VolumeScene> s) {
  stopRender();        // a render that still reads the old scene ends before it is replaced
  deriving_.drop();    // the old scene's gradients: no longer wanted
  previewing_.drop();  // nor its preview
  previewDeriving_.drop();
  scene_ = std::move(s);
  ++sceneSerial_;
  dropOcclusionJob();
  occlusion_.reset();
  occlusionKey_ = 0;
  ++gradientRevision_;
  shownKey_ = 0;
}

void VolumePipeline::startRender(const RaycasterSettings& rs, int w, int h, size_t key,
                                 std::shared_ptr<const VolumeScene> sc) {
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  auto cancel = cancel_;
  const render::RenderSettings s = rs.render;
  // The volume's TF, range and camera, whichever scene (the volume or its preview) is marched.
  const auto tfn = transferFunction(rs, scene_->volume);
  const float lo = scene_->volume.minValue, hi = scene_->volume.maxValue;
  const tf::TransferFunction2D tf2{rs.tf2dWidgets};
  const auto cam = volumeCamera(rs, scene_->volume.geometry, scene_->volume.dims, w, h);
  auto occlusion = s.aoStrength > 0.0f ? occlusion_ : nullptr;
  auto grads = sc->gradients;  // null until built: unshaded meanwhile, or Phong from the voxels' differences
  auto compact = sc->compact;
  auto meshes = surfaces_.meshes(rs);
  auto keep = surfaces_.keep(rs);
  auto sliceLabels = surfaces_.sliceLabels(rs);
  job_ = std::make_unique<Job>();
  job_->key = key;
  job_->preview = sc != scene_;
  job_->frame = series_ ? shownFrame_ : -1;
  job_->start = clock_();
  job_->dragging = dragging_;
  auto renderMs = job_->renderMs;
  auto visibility = job_->visibility;
  const bool wantVisibility =
      rs.visibilityHistogram && render::accumulatesOpacity(s.mode) && sc == scene_ && !dragging_;
  job_->result =
      std::async(std::launch::async,
                 [sc, grads, compact, meshes, keep, sliceLabels, cancel, s, tfn, lo, hi, tf2, cam, w, h, occlusion,
                  renderMs, visibility, wantVisibility, clock = clock_]() -> std::shared_ptr<render::Image> {
                   const auto t0 = clock();
                   render::Scene scene;
                   setVolumeAndGradients(scene, *sc, grads.get(), s);
                   scene.occlusion = occlusion.get();
                   scene.meshes = meshes.get();
                   attachLabels(scene, keep.get(), sliceLabels.get());
                   scene.tf = tf::makeTable(tfn, lo, hi);
                   scene.tf2d = tf2;
                   render::BrickGrid bricks = sc->bricks;  // the TF decides which bricks are empty: classify a copy
                   render::classifyBricks(bricks, scene.tf);
                   scene.bricks = &bricks;
                   scene.skipBound = &sc->skipBound;
                   scene.compact = compact.get();
                   scene.compactGradients = grads ? &grads->compactGradients : nullptr;
                   auto img = std::make_shared<render::Image>();
                   if (!render::renderImage(scene, s, cam, w, h, *img, cancel.get())) return nullptr;
                   *renderMs = millisecondsBetween(t0, clock());
                   if (wantVisibility)  // the same scene's rays again, recorded into the bins
                     *visibility = std::make_shared<const render::VisibilityHistogram>(
                         render::visibilityHistogram(scene, s, cam, w, h, 256));
                   return img;
                 });
}

glm::ivec3 VolumePipeline::previewDims(glm::ivec3 d) {
  do d = (d + 1) / 2;
  while (static_cast<size_t>(d.x) * d.y * d.z > kPreviewLargest);
  return d;
}

float VolumePipeline::dragScale(float current, float interactive, float msPerPixel, int w, int h, float budgetMs) {
  if (!(budgetMs > 0.0f) || !(msPerPixel > 0.0f) || w <= 0 || h <= 0) return interactive;
  constexpr float kLowest = 0.05f;
  const float fit = std::sqrt(budgetMs / (msPerPixel * static_cast<float>(w) * static_cast<float>(h)));
  const float target = std::clamp(fit, std::min(kLowest, interactive), interactive);
  // Down at once when renders got slower; up only by more than 15%.
  if (current > 0.0f && current <= interactive && target >= 0.95f * current && target <= 1.15f * current)
    return current;
  return target;
}

namespace {
// The ParaView-style camera moved as VTK's interactor does: azimuth about the view-up through the focal point,
// elevation about the right vector, dolly towards the focal point (parallel projections scale instead).
void orbitExplicitCamera(RaycasterSettings& rs, const ViewInput& in) {
  const glm::vec3 up = glm::normalize(rs.viewUp);
  glm::vec3 offset = rs.cameraPosition - rs.focalPoint;
  if (in.leftDown) {
    offset = glm::angleAxis(glm::radians(-0.4f * in.mouseDelta.x), up) * offset;
    const glm::vec3 right = glm::normalize(glm::cross(-offset, up));
    const glm::vec3 turned = glm::angleAxis(glm::radians(0.4f * in.mouseDelta.y), right) * offset;
    if (std::fabs(glm::dot(glm::normalize(turned), up)) < 0.995f) offset = turned;  // stop short of the poles
  }
  float dolly = 1.0f;
  if (in.rightDown) dolly *= std::pow(1.01f, in.mouseDelta.y);
  if (in.wheel != 0.0f) dolly *= std::pow(1.1f, -in.wheel);
  if (rs.ortho)
    rs.parallelScale = std::max(rs.parallelScale * dolly, 1e-6f);
  else
    offset *= dolly;
  if (glm::length(offset) > 1e-6f) rs.cameraPosition = rs.focalPoint + offset;
}
}  // namespace

void VolumePipeline::orbit(RaycasterSettings& rs, const ViewInput& in) {
  // Trackball-style orbit: left drag rotates, right drag zooms, wheel zooms (ImGui keeps its own input).
  const bool drag = in.hovered && (in.leftDown || in.rightDown) && (in.mouseDelta.x != 0 || in.mouseDelta.y != 0);
  // A series or keyframes playing render as a drag does, at the drag target's scale (offline runs render each frame
  // whole); the full picture follows once they stop.
  const bool playing = playing_ = in.playing && !blocking_;
  if (in.hovered && rs.cameraPosition != rs.focalPoint) {
    orbitExplicitCamera(rs, in);
    dragging_ = drag || in.leftDown || in.rightDown || playing;
    return;
  }
  if (in.hovered && in.leftDown) {
    rs.azimuth -= 0.4f * in.mouseDelta.x;
    rs.elevation = std::clamp(rs.elevation + 0.4f * in.mouseDelta.y, -89.0f, 89.0f);
  }
  if (in.hovered && in.rightDown) rs.zoom = std::clamp(rs.zoom * std::pow(1.01f, -in.mouseDelta.y), 0.05f, 50.0f);
  if (in.hovered && in.wheel != 0.0f) rs.zoom = std::clamp(rs.zoom * std::pow(1.1f, in.wheel), 0.05f, 50.0f);
  dragging_ = drag || (in.hovered && (in.leftDown || in.rightDown)) || playing;
}

// A render made while dragging: its time and the interval since the last one (the drag statistics and the
// frame's overhead that the drag scale plans with).
void VolumePipeline::noteDragRender(float renderMs) {
  const auto now = clock_();
  if (!job_->dragging) {
    lastDragImage_ = {};
    return;
  }
  const bool first = dragRenders_.empty() || lastDragImage_ == TimePoint{};
  const float interval = first ? 0.0f : millisecondsBetween(lastDragImage_, now);
  if (dragRenders_.size() < kStatsRecords) dragRenders_.push_back({renderMs, interval, lastSize_, job_->preview});
  if (interval > 0.0f) {  // what a drag frame costs besides the render, smoothed
    const float overhead = std::max(0.0f, interval - renderMs);
    overheadMs_ = overheadMs_ < 0.0f ? overhead : 0.7f * overheadMs_ + 0.3f * overhead;
  }
  lastDragImage_ = now;
}

// Shows a finished CPU render.
void VolumePipeline::collectRender() {
  if (blocking_ && job_ && job_->result.valid()) job_->result.wait();
  if (!job_ || !job_->result.valid() || job_->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return;
  if (auto img = job_->result.get()) {
    lastMs_ = millisecondsBetween(job_->start, clock_());
    lastSize_ = {img->width, img->height};
    shownKey_ = job_->key;
    (job_->preview ? previewMsPerPixel_ : msPerPixel_) =
        *job_->renderMs / static_cast<float>(std::max(1, img->width * img->height));
    noteDragRender(*job_->renderMs);
    if (job_->frame >= 0 && frameImages_.size() < kStatsRecords &&
        (frameImages_.empty() || frameImages_.back().frame != job_->frame))
      frameImages_.push_back({job_->frame, clock_()});
    imagedFrame_ = job_->frame;
    image_ = std::move(img);
    if (*job_->visibility) visibility_ = *job_->visibility;
  }
  job_.reset();
}

void VolumePipeline::stopRender() {
  if (!job_) return;
  cancel_->store(true);
  if (job_->result.valid()) job_->result.wait();
  job_.reset();
}

void VolumePipeline::noteGpuFrame(float ms, glm::ivec2 size) {
  lastMs_ = ms;
  lastSize_ = size;
  shownKey_ = 0;  // the CPU's next picture is rendered anew
  imagedFrame_ = shownFrame_;
}

const render::OcclusionVolume* VolumePipeline::occlusion(const RaycasterSettings& rs) const {
  return rs.render.aoStrength > 0.0f ? occlusion_.get() : nullptr;
}

// While dragging: the interactive scale, and on the CPU the drag target's scale below it and twice the step
// (opacity-corrected, so as bright; VTK's interactive renders do the same): half the samples for a finer
// preview. The render key covers both (size and step).
// The render's share of the interval between images while dragging: what the frame around it (collection, upload,
// the panels) leaves, with a 10% margin, and never below 30% of the interval.
float VolumePipeline::dragBudgetMs(const RaycasterSettings& rs) const {
  const float interval = rs.dragFps > 0.0f ? 1000.0f / rs.dragFps : 0.0f;
  return std::max(0.3f * interval, 0.9f * (interval - std::max(0.0f, overheadMs_)));
}

RaycasterSettings VolumePipeline::dragSettings(const RaycasterSettings& rs, int w, int h, float& scale) {
  RaycasterSettings shown = rs;
  scale = rs.resolutionScale;
  if (!dragging_) return shown;
  scale = std::min(rs.interactiveScale, rs.resolutionScale);
  if (rs.gpu) return shown;
  scale = dragScale_ = dragScale(dragScale_, scale, msPerPixel_, w, h, dragBudgetMs(rs));
  if (rs.dragCoarseStep) shown.render.step = 2.0f * render::marchStep(rs.render);
  return shown;
}

RaycasterSettings VolumePipeline::frameSettings(const RaycasterSettings& rs, int w, int h, float& scale,
                                                std::shared_ptr<const VolumeScene>& marched) {
  RaycasterSettings shown = dragSettings(rs, w, h, scale);
  marched = scene_;
  // The drag target not met at full resolution: the half-resolution preview, at the scale its own renders allow.
  if (auto preview = dragging_ ? usablePreview(rs) : nullptr;
      preview && scale < std::min(rs.interactiveScale, rs.resolutionScale)) {
    marched = preview;
    shown = rs;                                    // its samples are already twice as far apart: no coarser step on top
    if (shown.render.opacityUnitDistance <= 0.0f)  // the opacity of the volume's spacing, not the preview's
      shown.render.opacityUnitDistance = static_cast<float>(scene_->volume.geometry.minSpacing());
    scale = previewScale_ = dragScale(previewScale_, std::min(rs.interactiveScale, rs.resolutionScale),
                                      previewMsPerPixel_, w, h, dragBudgetMs(rs));
  }
  return shown;
}

VolumeFrame VolumePipeline::update(RaycasterSettings& rs, const ViewInput& in, int w, int h) {
  finishAhead();
  finishLoad();  // waits for a running load when blocking
  selectFrame(rs);
  finishLoad();  // the frame just asked for, when blocking
  orbit(rs, in);
  collectRender();
  if (!scene_) return {};
  applySeriesRange(rs);
  updateGradients(rs);
  updatePreview(rs);
  updateOcclusion(rs);
  surfaces_.update(rs, scene_, blocking_);
  if (!rs.visibilityHistogram) visibility_.reset();
  float scale = 1.0f;
  std::shared_ptr<const VolumeScene> marched;
  const RaycasterSettings shown = frameSettings(rs, w, h, scale, marched);
  const int rw = std::max(8, static_cast<int>(w * scale)), rh = std::max(8, static_cast<int>(h * scale));
  const unsigned revision = gradientRevision_ * 31u + (rs.render.aoStrength > 0.0f ? occlusionRevision_ : 0u) +
                            surfaces_.revision() * 131071u;
  const size_t key = renderKey(shown, marched.get(), rw, rh, revision);
  if (rs.gpu) return {true, rw, rh, key};  // the view renders on its thread (a frame of a real GPU)
  const VolumeFrame frame{false, rw, rh, key};
  if (key == shownKey_ || (job_ && job_->key == key)) return frame;
  if (job_) {
    cancel_->store(true);  // outdated: stop it (tiles check the flag), the newest request wins
    if (job_->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return frame;
    job_.reset();
  }
  startRender(shown, rw, rh, key, marched);
  if (blocking_) {
    // Wait for it and take it now; a held button stays a drag (the same scale, so the same render).
    ViewInput still;
    still.hovered = in.hovered;
    still.leftDown = in.leftDown;
    still.rightDown = in.rightDown;
    return update(rs, still, w, h);
  }
  return frame;
}

void VolumePipeline::applySeriesRange(const RaycasterSettings& rs) {
  if (!series_ || !scene_->ownRange) return;
  if (rs.seriesRange && !seriesValues_ && !rangeScan_.running()) {
    auto series = series_;
    rangeScan_.start([series](io::LoadProgress& p) { return io::seriesValues(*series, &p); });
  }
  if (rangeScan_.done(blocking_)) {
    try {
      seriesValues_ = rangeScan_.take();
    } catch (const std::exception& e) {
      seriesValues_ = io::SeriesValues{readRange_.first, readRange_.second, {}};  // the frames read so far
      error_ = std::string("error: ") + e.what();
    }
  }
  const std::pair<float, float> want = !rs.seriesRange ? *scene_->ownRange
                                       : seriesValues_ ? std::pair{seriesValues_->lo, seriesValues_->hi}
                                                       : readRange_;
  updateRangeHistogram(rs.seriesRange, want);
  auto holds = [&](const VolumeScene* sc) {
    return !sc || (sc->volume.minValue == want.first && sc->volume.maxValue == want.second);
  };
  if (holds(scene_.get()) && holds(scene_->preview.get())) return;  // the preview too, once it is built
  stopRender();  // a render reads the range: it ends before the range changes
  for (VolumeScene* sc : {scene_.get(), scene_->preview.get()})
    if (sc) sc->volume.minValue = want.first, sc->volume.maxValue = want.second;
  ++gradientRevision_;  // the views take the volume again (the GPU's range, the histogram) and render anew
  shownKey_ = 0;
}

void VolumePipeline::updateRangeHistogram(bool seriesRange, std::pair<float, float> range) {
  if (!seriesRange) return rangeHistogram_.reset();
  if (seriesValues_ && !seriesValues_->histogram.counts.empty()) {
    if (!rangeHistogram_ || rangeHistogram_->counts != seriesValues_->histogram.counts)
      rangeHistogram_ = seriesValues_->histogram;
    return;
  }
  volume::Histogram1D h{range.first, range.second, std::vector<double>(scene_->histogram.counts.size(), 0.0)};
  volume::addRebinned(scene_->histogram, h);
  rangeHistogram_ = std::move(h);
}

const volume::Histogram1D* VolumePipeline::valueHistogram() const {
  if (!scene_) return nullptr;
  return rangeHistogram_ ? &*rangeHistogram_ : &scene_->histogram;
}

bool VolumePipeline::trace(const RaycasterSettings& rs, glm::ivec2 px, int w, int h, render::RayTrace& out) const {
  if (!scene_ || w <= 0 || h <= 0) return false;
  const VolumeScene& sc = *scene_;
  render::Scene scene;
  setVolumeAndGradients(scene, sc, sc.gradients.get(), rs.render);  // as the render
  scene.occlusion = occlusion(rs);
  scene.tf = tfTable(rs, sc.volume);
  scene.tf2d = tf::TransferFunction2D{rs.tf2dWidgets};
  render::BrickGrid bricks = sc.bricks;  // classified by this TF, as a render does
  render::classifyBricks(bricks, scene.tf);
  scene.bricks = &bricks;
  scene.skipBound = &sc.skipBound;
  const auto meshes = surfaces_.meshes(rs);  // the surfaces and labels as the render has them
  const auto keep = surfaces_.keep(rs);
  const auto sliceLabels = surfaces_.sliceLabels(rs);
  scene.meshes = meshes.get();
  attachLabels(scene, keep.get(), sliceLabels.get());
  const auto cam = volumeCamera(rs, sc.volume.geometry, sc.volume.dims, w, h);
  const render::Ray ray = cam.ray(static_cast<float>(px.x), static_cast<float>(px.y), w, h);
  const render::RenderSettings& s = rs.render;
  out = render::traceRay(scene, s, ray, s.jitter ? util::pixelHash(px.x, px.y, s.jitterSeed) : 0.0f);
  return true;
}

bool VolumePipeline::probe(const RaycasterSettings& rs, glm::vec2 px, int w, int h, glm::vec3& pos,
                           float& value) const {
  if (!scene_ || w <= 0 || h <= 0) return false;
  render::Scene sc;
  sc.volume = &scene_->volume;
  sc.tf = tfTable(rs, scene_->volume, 256);
  const auto cam = volumeCamera(rs, scene_->volume.geometry, scene_->volume.dims, w, h);
  const render::Ray ray = cam.ray(px.x, px.y, w, h);
  float t;
  if (!render::firstHit(sc, rs.render, ray, t, value)) return false;
  const render::Ray march = render::marchRay(ray, scene_->volume.geometry);  // t is along the march ray
  pos = march.origin + t * march.direction;
  return true;
}

}  // namespace vislab::app
