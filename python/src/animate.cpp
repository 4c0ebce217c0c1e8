// vislab.animate: a session's keyframes and series frame by frame, as `vislab animate` renders them (README: Python).
#include <cstring>

#include "bindings.h"
#include "cli/animation_frames.h"
#include "common.h"
#include "settings/animation.h"
#include "settings/session.h"
#include "vislab/util/error.h"
#include "vislab/util/format.h"
#include "vislab/util/memory.h"

namespace vislab::python {

namespace {
void warn(const std::string& text) {
  py::module_::import("warnings").attr("warn")(text);
}

// The animation of a session (a file, or its JSON text); its load warnings and later keyframe problems as Python
// warnings, the first problem raised.
app::Animation animationOf(const std::string& session, bool isText, int fps, double duration) {
  app::AppState s;
  std::vector<std::string> warnings, more;
  if (isText)
    app::sessionFromJson(session, "session", s, warnings);
  else
    app::loadSession(session, s, warnings);
  for (const auto& w : warnings) warn("session: " + w);
  try {
    return app::prepareAnimation(std::move(s), isText ? "session" : session, duration, fps, more, "duration=SECONDS");
  } catch (const Error&) {
    for (const auto& p : more) warn("session: " + p);
    throw;
  }
}

struct AnimateArgs {
  int w = 512, h = 512, fps = 25;
  double duration = 0.0;
  std::string backend, out;
};

// Renders every frame into sink (a movie or a folder) or into frames (n x h x w x 4 floats), stopping between frames
// where cancel is set.
void renderFrames(const app::Animation& a, const AnimateArgs& q, cli::FrameSink* sink, float* frames,
                  const std::atomic<bool>& cancel) {
  cli::FrameRenderer r;
  io::LoadProgress progress;
  cli::ProgressLine line("animate", progress);
  const size_t frameFloats = static_cast<size_t>(q.w) * q.h * 4;
  for (int k = 0; k < a.frames && !cancel; ++k) {
    std::vector<std::string> warnings;
    app::RaycasterSettings rs = app::stateAt(a.state, a.timeOf(k), warnings).a().raycaster;
    if (!q.backend.empty()) rs.gpu = q.backend == "gpu";
    const render::Image img = r.render(rs, q.w, q.h, progress, line);
    if (sink)
      sink->add(img, k);
    else
      std::memcpy(frames + k * frameFloats, &img.pixels[0].x, frameFloats * sizeof(float));
  }
  if (sink && !cancel) sink->finish();
}

py::object animate(const std::string& session, bool isText, const AnimateArgs& q) {
  if (q.w < 16 || q.h < 16 || q.w > 8192 || q.h > 8192)
    throw py::value_error("size: (" + std::to_string(q.w) + ", " + std::to_string(q.h) + ") must be within 16..8192");
  if (q.fps < 1 || q.fps > 240) throw py::value_error("fps: " + std::to_string(q.fps) + " must be within 1..240");
  if (q.backend != "" && q.backend != "cpu" && q.backend != "gpu")
    throw py::value_error("backend: '" + q.backend + "' is not a choice: choose cpu or gpu");
  const app::Animation a = animationOf(session, isText, q.fps, q.duration);
  const uint64_t bytes = uint64_t{16} * q.w * q.h * static_cast<uint64_t>(a.frames);
  if (q.out.empty() && bytes > util::availableMemory())
    throw py::value_error("frames: " + std::to_string(a.frames) + " frames take " + util::formatBytes(bytes) +
                          ", more than the memory left: give out='movie.mp4' or out='frames/'");
  std::optional<cli::FrameSink> sink;
  if (!q.out.empty()) sink.emplace(q.out, q.w, q.h, q.fps, "out");
  py::array_t<float> frames(q.out.empty() ? std::vector<py::ssize_t>{a.frames, q.h, q.w, 4}
                                          : std::vector<py::ssize_t>{0});
  float* dst = frames.mutable_data();
  std::atomic<bool> cancel{false};
  const bool gpu = q.backend == "gpu" || (q.backend.empty() && a.state.a().raycaster.gpu);
  if (gpu) {  // on this thread, whose GL context it makes current
    py::gil_scoped_release release;
    renderFrames(a, q, sink ? &*sink : nullptr, dst, cancel);
  } else {
    runInterruptible([&] { renderFrames(a, q, sink ? &*sink : nullptr, dst, cancel); }, cancel);
  }
  if (q.out.empty()) return std::move(frames);
  return py::int_(a.frames);
}
}  // namespace

void bindAnimate(py::module_& m) {
  m.def(
      "_animate",
      [](const std::string& session, bool isText, int w, int h, int fps, double duration, const std::string& backend,
         const std::string& out) {
        return animate(session, isText, {w, h, fps, duration, backend, out});
      },
      py::arg("session"), py::arg("is_text"), py::arg("width"), py::arg("height"), py::arg("fps"), py::arg("duration"),
      py::arg("backend"), py::arg("out"));
}

}  // namespace vislab::python
