#pragma once
#include <atomic>
#include <functional>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "gl/shader_watcher.h"
#include "gl/texture.h"
#include "model/clock.h"
#include "state.h"
#include "views/background_job.h"
#include "views/gpu_raycaster.h"
#include "views/view.h"
#include "vislab/io/volume_io.h"
#include "vislab/render/ray_trace.h"
#include "vislab/render/raycaster.h"
#include "vislab/render/scene_memory.h"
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

// The volume view: renders the loaded volume with the core's CPU ray caster on a background thread,
// tile-parallel, at a reduced resolution while the user drags and at full resolution when the user
// stops; the window never waits for a render or a load.
class VolumeView : public LabView {
 public:
  // shaderRoot: where shaders/raycast.frag is (the GPU backend; hot-reloaded through the watcher).
  VolumeView(std::string shaderRoot, gl::ShaderWatcher* watcher) : root_(std::move(shaderRoot)), watcher_(watcher) {}
  ~VolumeView();
  VolumeView(const VolumeView&) = delete;
  VolumeView& operator=(const VolumeView&) = delete;

  // Starts loading a file or builtin:NAME in the background (a running load is cancelled first).
  void requestLoad(const std::string& path, const std::string& array = "");
  // Starts loading a raw file with a layout the user gave.
  void requestLoadRaw(const std::string& path, glm::ivec3 dims, io::VoxelType type, bool bigEndian, size_t headerBytes);
  // Offline frames (--frames): every update waits for the load and the full-resolution render, so a
  // screenshot shows the finished picture.
  void setBlocking(bool b) { blocking_ = b; }
  // The time source of render times and the drag budget (tests give their own, so that "the drag cannot keep up"
  // does not depend on the machine's speed).
  void setClock(Clock c) { clock_ = std::move(c); }
  void cancelLoad();
  // Finishes a load that is done (waits for it when blocking), without rendering: for other views' use.
  void poll() { finishLoad(); }
  VolumeLoadStatus loadStatus() const;
  // Once a frame: finishes loads, applies the mouse to the camera settings (left drag rotates, right
  // drag pans the zoom... wheel zooms), starts and collects renders, uploads the newest image.
  void update(RaycasterSettings& rs, const ViewInput& in, int w, int h);
  GLuint texture() const;
  // The GPU backend's image is a framebuffer (row 0 at the bottom): the view flips it.
  bool textureFlipped() const { return showingGpu_; }
  // The GPU variants are watched by the view itself (it builds them on demand).
  SidePicture picture() override { return {texture(), textureFlipped()}; }
  const VolumeScene* scene() const { return scene_.get(); }
  float lastRenderMs() const { return lastMs_; }
  // The render scale while dragging: `interactive`, lowered where the last render's cost per pixel (ms) says
  // a w x h view would take longer than budgetMs, never below 0.05. The previous scale `current` is kept while
  // the new one is within -5% and +15% of it, so holding the mouse still does not start render after render.
  // No budget or no cost yet: `interactive`.
  static float dragScale(float current, float interactive, float msPerPixel, int w, int h, float budgetMs);
  // The drag preview's dims for a volume of dims d: halved (rounding up), and halved again while above
  // kPreviewLargest voxels.
  static glm::ivec3 previewDims(glm::ivec3 d);
  // Renders collected while dragging (for VISLAB_FRAME_STATS): their render times and the time since the
  // previous one collected in the same drag (0 for a drag's first).
  struct DragRender {
    float ms, intervalMs;
    glm::ivec2 size;
    bool preview;  // the half-resolution preview was marched
  };
  const std::vector<DragRender>& dragRenders() const { return dragRenders_; }
  glm::ivec2 lastRenderSize() const { return lastSize_; }
  // The TF table the renderer uses for settings rs (the course default when rs has no points).
  static tf::TransferFunction1D transferFunction(const RaycasterSettings& rs, const volume::Volume& v);
  // First hit under the cursor (view pixels, origin top-left): position and value, for the probe.
  bool probe(const RaycasterSettings& rs, glm::vec2 px, int w, int h, glm::vec3& pos, float& value) const;
  // The CPU ray of view pixel px (w x h, as `vislab render --size WxH --trace-pixel` casts it) recorded sample
  // by sample with this render's scene; false without a volume.
  bool trace(const RaycasterSettings& rs, glm::ivec2 px, int w, int h, render::RayTrace& out) const;
  // The same pixel's ray through the GPU ray caster's TRACE variant (after it rendered once); false otherwise.
  bool traceGpu(const RaycasterSettings& rs, glm::ivec2 px, int w, int h, render::RayTrace& out);
  // The 2D histogram (log) as a texture for the 2D TF editor; 0 when no volume is loaded.
  GLuint histogram2dTexture() const { return hist2d_ ? hist2d_->id() : 0; }
  // The value x second-derivative histogram (log) as a texture: the third projection.
  GLuint histogramSecondTexture() const { return hist2dSecond_ ? hist2dSecond_->id() : 0; }
  OcclusionStatus occlusionStatus() const;
  // The bytes held now by the volume's voxels and by each helper (the arrays' sizes), voxels first; empty
  // without a volume.
  std::vector<render::MemoryItem> memoryInUse() const;

 private:
  struct Job {
    size_t key;
    int w, h;
    bool preview = false;  // marched the half-resolution preview
    std::future<std::shared_ptr<render::Image>> result;
    TimePoint start;
    std::shared_ptr<float> renderMs = std::make_shared<float>(0.0f);  // written by the render itself
    bool dragging = false;
  };
  void startRender(const RaycasterSettings& rs, int w, int h, size_t key, std::shared_ptr<const VolumeScene> sc);
  // Collects a finished preview or its gradients, or starts building one for a large volume, or its gradients
  // where the settings shade.
  void updatePreview(const RaycasterSettings& rs);
  // The preview where it can stand in for the volume under these settings (CPU, no 2D TF, no occlusion grid, its
  // gradients where they are needed); else null.
  std::shared_ptr<const VolumeScene> usablePreview(const RaycasterSettings& rs) const;
  void finishLoad();
  void orbit(RaycasterSettings& rs, const ViewInput& in);  // the mouse moves the camera
  void collectRender();                                    // shows a finished CPU render
  void noteDragRender(float renderMs);                     // drag statistics of the collected render
  RaycasterSettings dragSettings(const RaycasterSettings& rs, int w, int h, float& scale);
  float dragBudgetMs(const RaycasterSettings& rs) const;
  void startLoad(const std::string& label, std::function<volume::Volume(io::LoadProgress*)> read);

  void renderGpu(const RaycasterSettings& rs, int w, int h, size_t key);
  // Starts (or collects) the occlusion grid for the current TF when ambient occlusion is on.
  void updateOcclusion(const RaycasterSettings& rs);
  // Collects a finished gradient set, or starts one where the settings need gradients the scene lacks.
  void updateGradients(const RaycasterSettings& rs);
  void yieldCompactCopy(bool second);
  bool gradientSetFits(bool second);
  void dropOcclusionJob();  // cancels a running occlusion computation and waits for it
  std::string root_;
  gl::ShaderWatcher* watcher_ = nullptr;
  Clock clock_ = steadyClock();
  std::unique_ptr<GpuRaycaster> gpu_;
  bool showingGpu_ = false;
  std::shared_ptr<VolumeScene> scene_;
  BackgroundJob<std::shared_ptr<VolumeScene>> loading_;
  std::string loadingPath_, error_;
  std::unique_ptr<Job> job_;
  std::shared_ptr<std::atomic<bool>> cancel_ = std::make_shared<std::atomic<bool>>(false);
  size_t shownKey_ = 0;
  bool dragging_ = false;
  bool blocking_ = false;
  std::unique_ptr<gl::Texture> image_, hist2d_, hist2dSecond_;
  unsigned gradientRevision_ = 0, gpuBrickRevision_ = 0;
  // Ambient occlusion: the grid in use, its key (TF, radius, samples, gradients) and a running computation.
  std::shared_ptr<const render::OcclusionVolume> occlusion_;
  size_t occlusionKey_ = 0, occlusionJobKey_ = 0;
  unsigned occlusionRevision_ = 0;
  std::future<std::shared_ptr<const render::OcclusionVolume>> occlusionJob_;
  std::shared_ptr<std::atomic<float>> occlusionProgress_;
  std::shared_ptr<std::atomic<bool>> occlusionCancel_;
  TimePoint occlusionStart_;
  float occlusionMs_ = 0.0f;
  float lastMs_ = 0.0f;
  float msPerPixel_ = 0.0f, dragScale_ = 0.0f;            // the last CPU render's cost; the scale of the current drag
  float previewMsPerPixel_ = 0.0f, previewScale_ = 0.0f;  // the same for the preview's renders
  BackgroundJob<std::shared_ptr<VolumeScene>> previewing_;
  BackgroundJob<std::shared_ptr<const GradientSet>> previewDeriving_;  // the preview's gradients
  unsigned sceneSerial_ = 0, previewFor_ = 0;                          // loads so far; the load a preview was tried for
  size_t previewDeriveFor_ = 0;  // the load and scheme its gradients were tried for
  float overheadMs_ = -1.0f;     // a drag frame's time besides its render (-1: not seen yet)
  std::vector<DragRender> dragRenders_;
  TimePoint lastDragImage_{};
  glm::ivec2 lastSize_{0};
  // The gradient set being built (Cancel stops it) and the key of one that failed (not retried until a setting
  // changes).
  BackgroundJob<std::shared_ptr<const GradientSet>> deriving_;
  size_t deriveKey_ = 0, failedDeriveKey_ = 0;
};

}  // namespace vislab::app
