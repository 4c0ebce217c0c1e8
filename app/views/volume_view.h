#pragma once
#include <memory>
#include <optional>
#include <string>

#include "gl/shader_watcher.h"
#include "gl/texture.h"
#include "model/volume_pipeline.h"
#include "settings/state.h"
#include "views/gpu_raycaster.h"
#include "views/view.h"

namespace vislab::app {

// The volume view: shows what its pipeline (model/volume_pipeline.h: loading, derivation, the drag preview, the
// occlusion grid and the CPU renders, all in the background) finishes, as textures, and renders with the GPU ray
// caster where the settings ask for it; the window never waits for a render or a load.
class VolumeView : public LabView {
 public:
  // shaderRoot: where shaders/raycast.frag is (the GPU backend; hot-reloaded through the watcher).
  VolumeView(std::string shaderRoot, gl::ShaderWatcher* watcher) : root_(std::move(shaderRoot)), watcher_(watcher) {}
  VolumeView(const VolumeView&) = delete;
  VolumeView& operator=(const VolumeView&) = delete;

  VolumePipeline& pipeline() { return pipeline_; }
  const VolumePipeline& pipeline() const { return pipeline_; }
  // Finishes a load that is done (waits for it when blocking), without rendering: for other views' use.
  void poll();
  // Once a frame: the pipeline's update, then the GPU's render where the settings ask for it, and the uploads of
  // a finished CPU image and of new histograms.
  void update(RaycasterSettings& rs, const ViewInput& in, int w, int h);
  GLuint texture() const;
  // The GPU backend's image is a framebuffer (row 0 at the bottom): the view flips it.
  bool textureFlipped() const { return showingGpu_; }
  // The GPU variants are watched by the view itself (it builds them on demand).
  SidePicture picture() override { return {texture(), textureFlipped()}; }
  // The same pixel's ray through the GPU ray caster's TRACE variant (after it rendered once); false otherwise.
  bool traceGpu(const RaycasterSettings& rs, glm::ivec2 px, int w, int h, render::RayTrace& out);
  // The 2D histogram (log) as a texture for the 2D TF editor; 0 when no volume is loaded.
  GLuint histogram2dTexture() const { return hist2d_ ? hist2d_->id() : 0; }
  // The value x second-derivative histogram (log) as a texture: the third projection.
  GLuint histogramSecondTexture() const { return hist2dSecond_ ? hist2dSecond_->id() : 0; }

 private:
  void renderGpu(const RaycasterSettings& rs, const VolumeFrame& f, size_t key);
  // The GPU's textures (the volume, its gradients, the occlusion grid) and brick classification for this TF; the
  // TF's table, or none while the gradients are not built.
  std::optional<tf::TfTable> prepareGpu(const RaycasterSettings& rs);
  void uploadImage();       // a finished CPU render into the view's texture
  void uploadHistograms();  // the histograms of a new gradient set (or none after a load)
  std::string root_;
  gl::ShaderWatcher* watcher_ = nullptr;
  VolumePipeline pipeline_;
  std::unique_ptr<GpuRaycaster> gpu_;
  bool showingGpu_ = false;
  size_t gpuShownKey_ = 0;
  unsigned gpuBrickRevision_ = 0, histogramRevision_ = 0;
  std::shared_ptr<const render::SceneMeshes> gpuMeshes_;       // the meshes the GPU draws (VolumePipeline::surfaces)
  std::shared_ptr<const volume::Volume> gpuKeep_;              // the labels' mask it reads
  std::shared_ptr<const render::SliceLabels> gpuSliceLabels_;  // the labels over its slicer
  std::unique_ptr<gl::Texture> image_, hist2d_, hist2dSecond_;
};

}  // namespace vislab::app
