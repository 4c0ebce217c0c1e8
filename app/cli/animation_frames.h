#pragma once
// A session's keyframes and series frame by frame (README: Time): frame k is the still `vislab render --session`
// draws of the session at t_k = k D / n (app::Animation). What `vislab animate` and the Python module's
// vislab.animate share: the scene of each frame (rebuilt only when its key changes) and where the frames go.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/progress_line.h"
#include "cli/render_scene.h"
#include "settings/state.h"
#include "video/video_writer.h"

namespace vislab::cli {

class GpuSession;

// Where the frames go: a movie (.mp4, .webm) or numbered PNGs (frame_0000.png, ...) in a folder (a path ending in /
// or an existing folder); `option` names the path in errors ("--out").
class FrameSink {
 public:
  FrameSink(const std::string& out, int w, int h, int fps, const std::string& option = "--out");
  void add(const render::Image& img, int k);
  void finish();

 private:
  std::string out_;
  bool folder_ = false;
  std::optional<video::VideoWriter> movie_;
};

// The scene of each frame, rebuilt only when its key changes (a camera path reuses one scene, a sweep of the step
// rebuilds the helpers, a new frame of a series is read), and the GPU's copy of it. One thread renders with it (the
// GPU's context is current there).
class FrameRenderer {
 public:
  FrameRenderer();
  ~FrameRenderer();
  render::Image render(const app::RaycasterSettings& rs, int w, int h, io::LoadProgress& progress, ProgressLine& line);

 private:
  SceneInputs in_;
  SceneData d_;
  std::string volumeKey_, key_, rangeOf_;
  std::unique_ptr<GpuSession> gpu_;
  unsigned revision_ = 0;
};

}  // namespace vislab::cli
