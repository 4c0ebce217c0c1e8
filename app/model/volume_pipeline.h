#pragma once
// The volume view's pipeline without OpenGL: load -> derive (bricks, bound, 16-bit copies; gradients when a setting
// first needs them) -> drag preview -> occlusion grid -> CPU render, each a background job that a newer request
// cancels, and the drag budget that picks the render's scale from measured times on an injected clock. The view
// (views/volume_view.h) uploads what it finishes and draws with the GPU ray caster; tests drive it headless.
#include <atomic>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/background_job.h"
#include "model/clock.h"
#include "model/surface_model.h"
#include "model/view_input.h"
#include "settings/state.h"
#include "vislab/io/volume_io.h"
#include "vislab/io/volume_series.h"
#include "vislab/render/ambient_occlusion.h"
#include "vislab/render/ray_trace.h"
#include "vislab/render/raycaster.h"
#include "vislab/render/scene_memory.h"
#include "vislab/render/visibility_histogram.h"
#include "vislab/volume/compact_volume.h"
#include "vislab/volume/histogram.h"

namespace vislab::app {

// The gradients of a volume and what derives from them, built in the background when a setting first needs
// them (shading, the 2D TF, illustration, ambient occlusion, the GPU: render::sceneNeeds) and rebuilt when the
// scheme changes; shared with the renders that read them, so a new set never changes one under a render.
struct GradientSet {
  volume::GradientScheme scheme = volume::GradientScheme::Central;
  volume::GradientVolume gradients;
  volume::CompactGradients compactGradients;  // gradients in 16 bits where exact and where they fit (CPU Phong)
  bool withSecond = false;                    // the 2D TF mode asked for the second derivative too
  volume::SecondDerivativeVolume second;      // f'' along the gradient (the 2D TF's third axis), where asked
  volume::Histogram2D histogram2d;            // 256 x 128 bins, value x gradient magnitude
  volume::Histogram2D histogramSecond;        // 256 x 128 bins, value x f'', where asked

  const volume::SecondDerivativeVolume* secondOrNull() const { return withSecond ? &second : nullptr; }
};

// A loaded volume with what the renderers and editors derive from it (built on the loading thread; the
// gradients when something needs them).
struct VolumeScene {
  std::string path;  // what was loaded
  volume::Volume volume;
  render::BrickGrid bricks;       // min/max per brick for empty-space skipping
  volume::Histogram1D histogram;  // 256 bins
  volume::BoundGrid skipBound;    // volume::boundGrid: CPU MIP and compositing skip ahead by it
  // The voxels in 16 bits where exact (faster CPU packets); dropped where the gradients need the room.
  std::shared_ptr<const volume::CompactVolume> compact;
  std::shared_ptr<const GradientSet> gradients;  // null until needed (main thread only; renders hold a copy)
  // The preview marched while a drag cannot keep up: half resolution (volume::halfResolution), halved again while
  // above kPreviewLargest voxels, with its own helpers (its gradients, in the settings' scheme, once they shade),
  // for volumes of at least kPreviewVoxels where it fits; null until built.
  std::shared_ptr<VolumeScene> preview;
  // A series' frame: its own value range, kept while the volume's range is the series'
  // (RaycasterSettings::seriesRange).
  std::optional<std::pair<float, float>> ownRange;
};
constexpr size_t kPreviewVoxels = size_t{1} << 23;  // 8.4 million voxels: about 200^3
// A drag's rays are sparse: through a 512^3 preview each sample waits on memory (18-20 images a second at 1024^3),
// so a preview stays at most 256^3.
constexpr size_t kPreviewLargest = size_t{1} << 24;

// Status of the ambient-occlusion grid (computed in the background when the TF or its parameters change).
struct OcclusionStatus {
  bool computing = false;
  float progress = 0.0f;  // 0..1
  float ms = 0.0f;        // time of the last computation
  glm::ivec3 dims{0};     // grid points of the grid in use
};

// Status of the background loading, for the Raycaster panel.
struct VolumeLoadStatus {
  bool loading = false;   // a load is running
  float progress = 0.0f;  // 0..1
  std::string step;       // what the load does now ("reading", "gradients", ...)
  std::string error;      // last failure (the previous volume stays loaded)
  std::string loaded;     // path of the volume shown
};

// The series being shown (VolumePipeline::series): its frames and times, the frame on screen, the one being read
// (-1: none) and those held in the cache (read ahead of the playhead, within the memory limit).
struct SeriesStatus {
  const io::VolumeSeries* series = nullptr;  // null: a single volume
  int shown = -1, reading = -1;
  int imaged = -1;  // the frame whose picture is on screen: the playhead steps on from it, so no frame goes unseen
  bool onScreen(int frame) const { return shown == frame && imaged == frame; }
  std::vector<int> cached;
  float rangeScan = -1.0f;  // the range over the series being scanned: the fraction read (-1: not scanning)
};

// What a frame of the view draws (VolumePipeline::update): on the GPU, the render of size w x h whose picture
// depends on `key` (the view adds its program's hash); on the CPU, the pipeline renders and hands images over.
struct VolumeFrame {
  bool gpu = false;
  int w = 0, h = 0;
  size_t key = 0;
};

// Renders collected while dragging (for VISLAB_FRAME_STATS): their render times and the time since the previous
// one collected in the same drag (0 for a drag's first).
struct DragRender {
  float ms, intervalMs;
  glm::ivec2 size;
  bool preview;  // the half-resolution preview was marched
};

// The first image collected of each series frame (for VISLAB_FRAME_STATS: the rate a series plays at).
struct FrameImage {
  int frame;
  TimePoint at;
};

class VolumePipeline {
 public:
  VolumePipeline() = default;
  ~VolumePipeline();
  VolumePipeline(const VolumePipeline&) = delete;
  VolumePipeline& operator=(const VolumePipeline&) = delete;

  // Starts loading a file or builtin:NAME in the background (a running load is cancelled first). A series
  // (io/volume_series.h: a 4D NIfTI, a file pattern, a glob, a .pvd or .series) shows the frame the settings ask for
  // (RaycasterSettings::frame), each frame read on demand and the next one ahead of it into a bounded cache.
  void requestLoad(const std::string& path, const std::string& array = "");
  SeriesStatus seriesStatus() const;
  // The value histogram over the range the shown frame maps: its own, or with RaycasterSettings::seriesRange the
  // series' (the scan's histogram of every frame once done, until then the frame's own over the range so far).
  const volume::Histogram1D* valueHistogram() const;
  // With RaycasterSettings::visibilityHistogram in a compositing mode: the last full render's visibility histogram
  // (render/visibility_histogram.h), made by the CPU's render job after its picture; null otherwise.
  std::shared_ptr<const render::VisibilityHistogram> visibility() const { return visibility_; }
  // Starts loading a raw file with a layout the user gave.
  void requestLoadRaw(const std::string& path, glm::ivec3 dims, io::VoxelType type, bool bigEndian, size_t headerBytes);
  void cancelLoad();
  // Offline frames (--frames): every update waits for the jobs and the full-resolution render, so a screenshot
  // shows the finished picture.
  void setBlocking(bool b) { blocking_ = b; }
  // The time source of render times and the drag budget (tests give their own, so that "the drag cannot keep up"
  // does not depend on the machine's speed).
  void setClock(Clock c) { clock_ = std::move(c); }
  const Clock& clock() const { return clock_; }
  // Finishes a load that is done (waits for it when blocking), without rendering: for other views' use.
  void poll() {
    finishAhead();
    finishLoad();
  }
  VolumeLoadStatus loadStatus() const;
  // Once a frame: finishes loads, applies the mouse to the camera settings (left drag rotates, right drag or the
  // wheel zooms), builds what the settings need, starts and collects CPU renders; says what the frame draws.
  VolumeFrame update(RaycasterSettings& rs, const ViewInput& in, int w, int h);
  // The newest CPU image collected and not yet taken, or null.
  std::shared_ptr<const render::Image> takeImage() { return std::move(image_); }
  // The GPU drew the frame: its time and size, as a CPU render's are reported.
  void noteGpuFrame(float ms, glm::ivec2 size);

  const VolumeScene* scene() const { return scene_.get(); }
  // The meshes in the view (the surface, the mesh file), kept up to date by update().
  SurfaceModel& surfaces() { return surfaces_; }
  const SurfaceModel& surfaces() const { return surfaces_; }
  // Counts every new gradient set and every load (what the GPU's textures and the histograms are made from).
  unsigned gradientRevision() const { return gradientRevision_; }
  // The occlusion grid where ambient occlusion is on and one is built, else null; its revision.
  const render::OcclusionVolume* occlusion(const RaycasterSettings& rs) const;
  unsigned occlusionRevision() const { return occlusionRevision_; }
  OcclusionStatus occlusionStatus() const;
  // The bytes held now by the volume's voxels and by each helper (the arrays' sizes), voxels first; empty
  // without a volume.
  std::vector<render::MemoryItem> memoryInUse() const;
  float lastRenderMs() const { return lastMs_; }
  glm::ivec2 lastRenderSize() const { return lastSize_; }
  // The drag renders and the series' first pictures of a sitting (VISLAB_FRAME_STATS reads them), the first
  // kStatsRecords of each: a lab left playing for days stays within a few MiB.
  static constexpr size_t kStatsRecords = size_t{1} << 16;
  const std::vector<DragRender>& dragRenders() const { return dragRenders_; }
  const std::vector<FrameImage>& frameImages() const { return frameImages_; }
  // The most bytes the series' cache held, and the room it had then (half what the memory limit left).
  std::pair<uint64_t, uint64_t> cachePeak() const { return {cachePeak_, cacheRoom_}; }

  // First hit under the cursor (view pixels, origin top-left): position and value, for the probe.
  bool probe(const RaycasterSettings& rs, glm::vec2 px, int w, int h, glm::vec3& pos, float& value) const;
  // The CPU ray of view pixel px (w x h, as `vislab render --size WxH --trace-pixel` casts it) recorded sample
  // by sample with this render's scene; false without a volume.
  bool trace(const RaycasterSettings& rs, glm::ivec2 px, int w, int h, render::RayTrace& out) const;

  // The TF table the renderer uses for settings rs (the course default when rs has no points).
  static tf::TransferFunction1D transferFunction(const RaycasterSettings& rs, const volume::Volume& v);
  // That TF as the renderers' table over v's value range (n entries).
  static tf::TfTable tfTable(const RaycasterSettings& rs, const volume::Volume& v, int n = 1024);
  // The render scale while dragging: `interactive`, lowered where the last render's cost per pixel (ms) says
  // a w x h view would take longer than budgetMs, never below 0.05. The previous scale `current` is kept while
  // the new one is within -5% and +15% of it, so holding the mouse still does not start render after render.
  // No budget or no cost yet: `interactive`.
  static float dragScale(float current, float interactive, float msPerPixel, int w, int h, float budgetMs);
  // The drag preview's dims for a volume of dims d: halved (rounding up), and halved again while above
  // kPreviewLargest voxels.
  static glm::ivec3 previewDims(glm::ivec3 d);

 private:
  struct Job {
    size_t key;
    bool preview = false;  // marched the half-resolution preview
    int frame = -1;        // the series frame shown when it started
    std::future<std::shared_ptr<render::Image>> result;
    TimePoint start;
    std::shared_ptr<float> renderMs = std::make_shared<float>(0.0f);  // written by the render itself
    // and its visibility histogram, where asked for
    std::shared_ptr<std::shared_ptr<const render::VisibilityHistogram>> visibility =
        std::make_shared<std::shared_ptr<const render::VisibilityHistogram>>();
    bool dragging = false;
  };
  // frame: a series' frame (16-bit voxels kept as read).
  void startLoad(const std::string& label, std::function<volume::Volume(io::LoadProgress*)> read, bool frame = false);
  void finishLoad();
  void show(std::shared_ptr<VolumeScene> s);  // the scene the view draws from now on
  // A series: shows the settings' frame from the cache or starts reading it; else reads the next one ahead.
  void selectFrame(RaycasterSettings& rs);
  std::function<volume::Volume(io::LoadProgress*)> frameReader(int k) const;  // reads the series' frame k
  void startFrameLoad(int k);
  void startAheadLoad(int k);  // a second frame ahead while playing, on ahead_
  // Whether two frames being read (each as a frame's load estimates its need) fit in half of what the memory limit
  // leaves beside the frames held, the share keepInCache gives them: else the second read waits (never the
  // out-of-memory killer).
  bool roomForSecondRead() const;
  uint64_t cacheBytes() const;  // what the series' cached frames hold (the shown one among them)
  void finishAhead();
  void storeFrame(int k, const std::shared_ptr<VolumeScene>& s);  // a frame read: its range and shape noted, cached
  void keepInCache(int k, std::shared_ptr<VolumeScene> s);        // evicts the frames farthest from the wanted one
  void orbit(RaycasterSettings& rs, const ViewInput& in);         // the mouse moves the camera
  // Collects a finished gradient set, or starts one where the settings need gradients the scene lacks.
  void updateGradients(const RaycasterSettings& rs);
  void yieldCompactCopy(bool second);
  bool gradientSetFits(bool second);
  // Collects a finished preview or its gradients, or starts building one for a large volume, or its gradients
  // where the settings shade.
  void updatePreview(const RaycasterSettings& rs);
  void startPreviewGradients(const RaycasterSettings& rs);
  // The preview where it can stand in for the volume under these settings (CPU, no 2D TF, no occlusion grid, its
  // gradients where they are needed); else null.
  std::shared_ptr<const VolumeScene> usablePreview(const RaycasterSettings& rs) const;
  // Starts (or collects) the occlusion grid for the current TF when ambient occlusion is on.
  void updateOcclusion(const RaycasterSettings& rs);
  void dropOcclusionJob();  // cancels a running occlusion computation and waits for it
  // The settings and the scene (the volume or its preview) a frame renders, and its scale.
  RaycasterSettings frameSettings(const RaycasterSettings& rs, int w, int h, float& scale,
                                  std::shared_ptr<const VolumeScene>& marched);
  RaycasterSettings dragSettings(const RaycasterSettings& rs, int w, int h, float& scale);
  float dragBudgetMs(const RaycasterSettings& rs) const;
  void startRender(const RaycasterSettings& rs, int w, int h, size_t key, std::shared_ptr<const VolumeScene> sc);
  void collectRender();                 // takes a finished CPU render
  void noteDragRender(float renderMs);  // drag statistics of the collected render
  void stopRender();                    // cancels the running render and waits for it

  Clock clock_ = steadyClock();
  bool blocking_ = false;
  std::shared_ptr<VolumeScene> scene_;
  // A series: its frames, the frame shown, wanted and being read (-1: none), the frames read (the shown one among
  // them) and the shape every frame must have (the first frame's dims and geometry, without voxels).
  std::shared_ptr<const io::VolumeSeries> series_;
  int shownFrame_ = -1, wantedFrame_ = 0, readingFrame_ = -1, failedFrame_ = -1;
  int imagedFrame_ = -1;  // the frame of the picture on screen
  bool playing_ = false;  // ViewInput::playing, live
  std::map<int, std::shared_ptr<VolumeScene>> cache_;
  std::shared_ptr<const volume::Volume> frameShape_;
  // The range over the series (RaycasterSettings::seriesRange): every frame scanned in the background, the union of
  // the frames read so far standing in until the scan is done; the histogram over the range shown (the scan's, else
  // the frame's own re-binned over the range so far).
  BackgroundJob<io::SeriesValues> rangeScan_;
  std::optional<io::SeriesValues> seriesValues_;
  std::optional<volume::Histogram1D> rangeHistogram_;
  std::pair<float, float> readRange_{0.0f, 0.0f};
  bool readAny_ = false;
  void applySeriesRange(const RaycasterSettings& rs);  // the shown frame (and its preview) take the range asked for
  void updateRangeHistogram(bool seriesRange, std::pair<float, float> range);
  BackgroundJob<std::shared_ptr<VolumeScene>> loading_;
  // While playing, the frame after the next one is read beside it: one frame's read waits on the disk while the
  // other's helpers take the cores.
  BackgroundJob<std::shared_ptr<VolumeScene>> ahead_;
  int aheadFrame_ = -1;
  std::string loadingPath_, error_;
  unsigned sceneSerial_ = 0;  // loads so far
  // The gradient set being built (Cancel stops it) and the key of one that failed (not retried until a setting
  // changes).
  BackgroundJob<std::shared_ptr<const GradientSet>> deriving_;
  size_t deriveKey_ = 0, failedDeriveKey_ = 0;
  unsigned gradientRevision_ = 0;
  BackgroundJob<std::shared_ptr<VolumeScene>> previewing_;
  BackgroundJob<std::shared_ptr<const GradientSet>> previewDeriving_;  // the preview's gradients
  unsigned previewFor_ = 0;                                            // the load a preview was tried for
  size_t previewDeriveFor_ = 0;  // the load and scheme its gradients were tried for
  // Ambient occlusion: the grid in use, its key (TF, radius, samples, gradients) and a running computation.
  std::shared_ptr<const render::OcclusionVolume> occlusion_;
  size_t occlusionKey_ = 0, occlusionJobKey_ = 0;
  unsigned occlusionRevision_ = 0;
  std::future<std::shared_ptr<const render::OcclusionVolume>> occlusionJob_;
  std::shared_ptr<std::atomic<float>> occlusionProgress_;
  std::shared_ptr<std::atomic<bool>> occlusionCancel_;
  TimePoint occlusionStart_;
  float occlusionMs_ = 0.0f;
  // The CPU render: the running one, its cancel flag, the key of the picture shown and the image not yet taken.
  std::unique_ptr<Job> job_;
  std::shared_ptr<std::atomic<bool>> cancel_ = std::make_shared<std::atomic<bool>>(false);
  size_t shownKey_ = 0;
  std::shared_ptr<const render::Image> image_;
  std::shared_ptr<const render::VisibilityHistogram> visibility_;
  // The drag: whether one is on, the last renders' cost, the scales and the frame's overhead it plans with.
  bool dragging_ = false;
  float lastMs_ = 0.0f;
  glm::ivec2 lastSize_{0};
  float msPerPixel_ = 0.0f, dragScale_ = 0.0f;            // the last CPU render's cost; the scale of the current drag
  float previewMsPerPixel_ = 0.0f, previewScale_ = 0.0f;  // the same for the preview's renders
  float overheadMs_ = -1.0f;                              // a drag frame's time besides its render (-1: not seen yet)
  std::vector<DragRender> dragRenders_;
  std::vector<FrameImage> frameImages_;
  uint64_t cachePeak_ = 0, cacheRoom_ = 0;
  TimePoint lastDragImage_{};
  SurfaceModel surfaces_;
};

}  // namespace vislab::app
