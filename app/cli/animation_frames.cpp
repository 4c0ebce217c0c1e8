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

namespace {
// What decides the scene besides the camera: the volume and frame, the TFs and the render settings.
std::string sceneKey(const app::RaycasterSettings& rs) {
  std::string key = rs.volume + "|" + rs.volumeArray + "|" + std::to_string(rs.frame) + (rs.gpu ? "|gpu" : "|cpu");
  for (const auto& a : render::renderArguments(rs.render)) key += " " + a;
  char buf[160];
  for (const auto& p : rs.tfPoints) {
    std::snprintf(buf, sizeof buf, "|%.9g,%.9g,%.9g,%.9g,%.9g", p.value, p.rgba.x, p.rgba.y, p.rgba.z, p.rgba.w);
    key += buf;
  }
  for (const auto& w : rs.tf2dWidgets) {
    std::snprintf(buf, sizeof buf, "|%.9g,%.9g,%d,%.9g,%.9g,%.9g,%.9g", w.intensity, w.radius,
                  static_cast<int>(w.shape), w.gradientLo, w.gradientHi, w.secondLo, w.secondHi);
    key += buf;
    std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.9g,%.9g", w.color.x, w.color.y, w.color.z, w.color.w);
    key += buf;
  }
  return key;
}

}  // namespace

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

FrameRenderer::FrameRenderer() = default;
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
  if (sceneKey(rs) != key_) {
    deriveScene(in_, rs, s, d_, progress.available, line);
    key_ = sceneKey(rs);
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
