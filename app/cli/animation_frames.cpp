// The frames of an animation (animation_frames.h).
#include "cli/animation_frames.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli/gpu_session.h"
#include "settings/animation.h"
#include "settings/raycaster_fields.h"
#include "vislab/io/png.h"
#include "vislab/io/volume_series.h"
#include "vislab/render/settings_fields.h"
#include "vislab/util/error.h"

namespace vislab::cli {

FrameSink::FrameSink(const std::string& out, int w, int h, int fps, const std::string& option) : out_(out) {
  namespace fs = std::filesystem;
  folder_ = !out.empty() && (out.back() == '/' || fs::is_directory(out));
  if (folder_) {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (!fs::is_directory(out)) throw Error(option + " " + out, "cannot create the folder");
  } else {
    const std::string ext = io::detail::extensionOf(out);
    if (ext != ".mp4" && ext != ".webm") throw Error(option + " " + out, "write a movie .mp4 or .webm, or a folder/");
    movie_.emplace(out, w, h, fps);
  }
}

void FrameSink::add(const render::Image& img, int k) {
  const auto px = render::toRgba8(img);
  if (movie_) {
    movie_->addFrame(px.data(), false);
    return;
  }
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", k);
  io::writePng((std::filesystem::path(out_) / name).string(), img.width, img.height, 4, px.data());
}

void FrameSink::finish() {
  if (movie_) movie_->finish();
}

// A movie is many frames of one scene while only the camera moves: gradients stored where that pays, as the module.
FrameRenderer::FrameRenderer() {
  in_.manyFrames = true;
}
FrameRenderer::~FrameRenderer() = default;

render::Image FrameRenderer::render(const app::RaycasterSettings& rs, int w, int h, io::LoadProgress& progress,
                                    ProgressLine& line) {
  render::RenderSettings s = rs.render;
  const std::string vkey =
      rs.volume + "|" + rs.volumeArray + "|" + std::to_string(rs.frame) + (rs.seriesRange ? "|series" : "");
  in_.read.frame = rs.frame;
  if (rs.seriesRange && rangeOf_ != rs.volume)  // scanned once per series
    in_.seriesRange = rangeOfSeries(rs.volume), rangeOf_ = rs.volume;
  if (vkey != volumeKey_) d_.volume = readSceneVolume(in_, rs, s, progress), volumeKey_ = vkey, key_.clear();
  if (sceneKey(in_, rs) != key_) {
    deriveScene(in_, rs, s, d_, progress.available, line);
    key_ = sceneKey(in_, rs);
    ++revision_;
  } else if (std::isnan(s.isoValue)) {
    s.isoValue = 0.5f * (d_.volume.minValue + d_.volume.maxValue);
  }
  const render::VolumeCamera cam = app::volumeCamera(rs, d_.volume.geometry, d_.volume.dims, w, h, "");
  if (rs.gpu) {
    if (!gpu_) gpu_ = std::make_unique<GpuSession>("--backend gpu");
    return renderOnGpu(*gpu_, d_, s, cam, w, h, revision_);
  }
  render::Image img;
  render::renderImage(d_.scene, s, cam, w, h, img);
  return img;
}

}  // namespace vislab::cli
