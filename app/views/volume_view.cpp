#include "views/volume_view.h"

#include <cmath>

#include "settings/raycaster_fields.h"

namespace vislab::app {

namespace {
// A 2D histogram as a grey texture (log counts, square root for contrast), row 0 at the bottom.
void uploadHistogram(std::unique_ptr<gl::Texture>& tex, const volume::Histogram2D& h2) {
  const auto norm = volume::logNormalized(h2.counts);
  std::vector<uint8_t> px(norm.size() * 4);
  for (int y = 0; y < h2.binsY; ++y)
    for (int x = 0; x < h2.binsX; ++x) {
      const uint8_t g = static_cast<uint8_t>(255.0f * std::sqrt(norm[static_cast<size_t>(y) * h2.binsX + x]));
      const size_t o = (static_cast<size_t>(h2.binsY - 1 - y) * h2.binsX + x) * 4;
      px[o] = px[o + 1] = px[o + 2] = g;
      px[o + 3] = 255;
    }
  if (!tex) tex = std::make_unique<gl::Texture>(GL_TEXTURE_2D);
  tex->upload(h2.binsX, h2.binsY, 1, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
}
}  // namespace

GLuint VolumeView::texture() const {
  if (showingGpu_ && gpu_) return gpu_->target().colorTexture();
  return image_ ? image_->id() : 0;
}

std::optional<tf::TfTable> VolumeView::prepareGpu(const RaycasterSettings& rs) {
  if (!gpu_) {
    gpu_ = std::make_unique<GpuRaycaster>(root_);
    if (watcher_)
      watcher_->watch(&gpu_->program(), 0.0);
    else
      gpu_->program().rebuild();
  }
  const VolumeScene* sc = pipeline_.scene();
  if (!sc || !sc->gradients) return std::nullopt;  // the GPU's textures carry them: wait for the set (update starts it)
  const GradientSet& g = *sc->gradients;
  gpu_->setVolume(sc->volume, g.gradients, g.secondOrNull(), pipeline_.gradientRevision());
  gpu_->setOcclusion(pipeline_.occlusion(rs), pipeline_.occlusionRevision());
  auto table = VolumePipeline::tfTable(rs, sc->volume);
  render::BrickGrid bricks = sc->bricks;  // which bricks the TF makes transparent (this render's TF)
  render::classifyBricks(bricks, table);
  gpu_->setBricks(&bricks, ++gpuBrickRevision_);
  gpuMeshes_ = pipeline_.surfaces().meshes(rs);  // held while the GPU draws them
  gpu_->setMeshes(gpuMeshes_.get(), pipeline_.surfaces().revision());
  gpuKeep_ = pipeline_.surfaces().keep(rs);  // held while the GPU reads them
  gpuSliceLabels_ = pipeline_.surfaces().sliceLabels(rs);
  gpu_->setLabels(gpuKeep_.get(), gpuSliceLabels_.get(), pipeline_.surfaces().revision());
  return table;
}

void VolumeView::renderGpu(const RaycasterSettings& rs, const VolumeFrame& f, size_t key) {
  const auto table = prepareGpu(rs);
  if (!table) return;
  const auto t0 = pipeline_.clock()();
  const volume::Volume& v = pipeline_.scene()->volume;
  const auto cam = volumeCamera(rs, v.geometry, v.dims, f.w, f.h);
  if (gpu_->render(rs.render, cam, *table, tf::TransferFunction2D{rs.tf2dWidgets}, f.w, f.h)) {
    glFinish();
    pipeline_.noteGpuFrame(millisecondsBetween(t0, pipeline_.clock()()), {f.w, f.h});
    gpuShownKey_ = key;
    showingGpu_ = true;
  }
}

bool VolumeView::traceGpu(const RaycasterSettings& rs, glm::ivec2 px, int w, int h, render::RayTrace& out) {
  if (!gpu_ || !pipeline_.scene() || w <= 0 || h <= 0) return false;
  const auto table = prepareGpu(rs);
  if (!table) return false;
  const volume::Volume& v = pipeline_.scene()->volume;
  const auto cam = volumeCamera(rs, v.geometry, v.dims, w, h);
  return gpu_->trace(rs.render, cam, *table, tf::TransferFunction2D{rs.tf2dWidgets}, w, h, px, out);
}

void VolumeView::uploadImage() {
  const auto img = pipeline_.takeImage();
  if (!img) return;
  const auto px = render::toRgba8(*img);
  if (!image_) image_ = std::make_unique<gl::Texture>(GL_TEXTURE_2D);
  image_->upload(img->width, img->height, 1, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  image_->setFilter(GL_LINEAR);
}

void VolumeView::uploadHistograms() {
  if (histogramRevision_ == pipeline_.gradientRevision()) return;
  histogramRevision_ = pipeline_.gradientRevision();
  const VolumeScene* sc = pipeline_.scene();
  const GradientSet* g = sc ? sc->gradients.get() : nullptr;
  if (g)
    uploadHistogram(hist2d_, g->histogram2d);
  else
    hist2d_.reset();
  if (g && g->withSecond)
    uploadHistogram(hist2dSecond_, g->histogramSecond);
  else
    hist2dSecond_.reset();
}

void VolumeView::poll() {
  pipeline_.poll();
  uploadHistograms();
}

void VolumeView::update(RaycasterSettings& rs, const ViewInput& in, int w, int h) {
  const VolumeFrame f = pipeline_.update(rs, in, w, h);
  uploadHistograms();
  uploadImage();
  if (!pipeline_.scene()) return;
  if (!f.gpu) {
    showingGpu_ = false;
    return;
  }
  // The GPU's program hot-reloads, so a rebuilt program (its hash) also asks for a new frame.
  const size_t key = f.key ^ (gpu_ ? gpu_->program().contentHash() * 31u : 0u) ^ 0x9e3779b9u;
  if (key != gpuShownKey_ || !showingGpu_) renderGpu(rs, f, key);
}

}  // namespace vislab::app
