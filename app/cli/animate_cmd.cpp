// vislab animate: a session's keyframes and series rendered frame by frame into a movie or numbered pictures
// (README: Time). Frame k is the still `vislab render --session` draws of the session at t_k = k D / n
// (--print-session K prints it).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/hidden_context.h"
#include "cli/render_scene.h"
#include "gl/gl.h"
#include "settings/animation.h"
#include "settings/raycaster_fields.h"
#include "settings/session.h"
#include "video/video_writer.h"
#include "views/gpu_raycaster.h"
#include "vislab/io/png.h"
#include "vislab/io/volume_series.h"
#include "vislab/render/settings_fields.h"
#include "vislab/util/error.h"
#include "vislab/util/format.h"

namespace vislab::cli {

namespace {
struct AnimateOpts {
  std::string session, out, size = "512x512", backend;
  double duration = 0.0;  // seconds; 0: the session's
  int fps = 25;
  int printSession = -1;  // K: print frame K's session and stop
};

// The frames of the session's series, if its volume names one of several frames (1 otherwise).
size_t seriesFrames(const app::AppState& s) {
  try {
    return io::openSeries(s.a().raycaster.volume).size();
  } catch (const Error&) {
    return 1;  // not a series (or unreadable: the first frame's read says why)
  }
}

// The session to animate: its keyframes checked (every problem on stderr, the first one thrown), and a series that no
// track plays given a step track that shows each frame for an equal share of the duration.
app::AppState animatedSession(const AnimateOpts& o, double& seconds) {
  app::AppState s;
  std::vector<std::string> warnings;
  app::loadSession(o.session, s, warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s: %s\n", o.session.c_str(), w.c_str());
  const auto problems = app::animationProblems(s);
  for (size_t i = 1; i < problems.size(); ++i)
    std::fprintf(stderr, "error: %s: %s\n", o.session.c_str(), problems[i].c_str());
  if (!problems.empty()) throw Error(o.session, problems[0]);
  const size_t frames = seriesFrames(s);
  bool framePlayed = false;
  for (const auto& tr : s.animation.tracks) framePlayed = framePlayed || tr.key == "raycaster.frame";
  seconds = o.duration > 0.0                          ? o.duration
            : app::animationLength(s.animation) > 0.0 ? app::animationLength(s.animation)
            : frames > 1                              ? static_cast<double>(frames) / s.timeline.framesPerSecond
                                                      : 0.0;
  if (seconds <= 0.0)
    throw Error(o.session,
                "nothing moves: no keyframes (add them in the Keyframes panel) and no series; give "
                "--duration SECONDS for a still movie");
  if (frames > 1 && !framePlayed) {
    app::AnimationTrack& tr = s.animation.tracks.emplace_back();
    tr.key = "raycaster.frame";
    tr.interp = anim::Interp::Step;
    for (size_t k = 0; k < frames; ++k)
      tr.keys.push_back({seconds * static_cast<double>(k) / static_cast<double>(frames), std::to_string(k)});
  }
  return s;
}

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

// Where the frames go: a movie (.mp4, .webm) or numbered PNGs in a folder (a path ending in / or an existing folder).
class FrameSink {
 public:
  FrameSink(const std::string& out, int w, int h, int fps) : out_(out) {
    namespace fs = std::filesystem;
    folder_ = !out.empty() && (out.back() == '/' || fs::is_directory(out));
    if (folder_) {
      std::error_code ec;
      fs::create_directories(out, ec);
      if (!fs::is_directory(out)) throw Error("--out " + out, "cannot create the folder");
    } else {
      const std::string ext = io::detail::extensionOf(out);
      if (ext != ".mp4" && ext != ".webm") throw Error("--out " + out, "write a movie .mp4 or .webm, or a folder/");
      movie_.emplace(out, w, h, fps);
    }
  }
  void add(const render::Image& img, int k) {
    const auto px = render::toRgba8(img);
    if (movie_) {
      movie_->addFrame(px.data(), false);
      return;
    }
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", k);
    io::writePng((std::filesystem::path(out_) / name).string(), img.width, img.height, 4, px.data());
  }
  void finish() {
    if (movie_) movie_->finish();
  }

 private:
  std::string out_;
  bool folder_ = false;
  std::optional<video::VideoWriter> movie_;
};

// The scene of each frame, rebuilt only when its key changes (a camera path reuses one scene, a sweep of the step
// rebuilds the helpers, a new frame of a series is read), and the GPU's copy of it.
struct FrameRenderer {
  SceneInputs in;
  SceneData d;
  std::string volumeKey, key, rangeOf;
  std::unique_ptr<HiddenContext> ctx;
  std::unique_ptr<app::GpuRaycaster> gpu;
  unsigned revision = 0;

  render::Image render(const app::RaycasterSettings& rs, int w, int h, io::LoadProgress& progress, ProgressLine& line) {
    render::RenderSettings s = rs.render;
    const std::string vkey =
        rs.volume + "|" + rs.volumeArray + "|" + std::to_string(rs.frame) + (rs.seriesRange ? "|series" : "");
    in.read.frame = rs.frame;
    if (rs.seriesRange && rangeOf != rs.volume)  // scanned once per series
      in.seriesRange = io::seriesValueRange(io::openSeries(rs.volume)), rangeOf = rs.volume;
    if (vkey != volumeKey) d.volume = readSceneVolume(in, rs, s, progress), volumeKey = vkey, key.clear();
    if (sceneKey(rs) != key) {
      deriveScene(in, rs, s, d, progress.available, line);
      key = sceneKey(rs);
      ++revision;
    } else if (std::isnan(s.isoValue)) {
      s.isoValue = 0.5f * (d.volume.minValue + d.volume.maxValue);
    }
    const render::VolumeCamera cam = app::volumeCamera(rs, d.volume.geometry, d.volume.dims, w, h, "");
    render::Image img;
    if (!rs.gpu) {
      render::renderImage(d.scene, s, cam, w, h, img);
      return img;
    }
    startGpu();
    gpu->setVolume(d.volume, d.gradients, d.scene.second, revision);
    gpu->setOcclusion(d.scene.occlusion, revision);
    gpu->setBricks(&d.bricks, revision);
    gpu->render(s, cam, d.scene.tf, d.scene.tf2d, w, h);
    return gpu->readImage();
  }
  void startGpu() {
    if (gpu) return;
    ctx = std::make_unique<HiddenContext>("--backend gpu");
    const char* root = std::getenv("VISLAB_ROOT");
    gpu = std::make_unique<app::GpuRaycaster>(root ? root : VISLAB_SOURCE_DIR);
    if (!gpu->program().rebuild()) throw Error("shaders/raycast.frag", gpu->program().error());
  }
};

// "animate: frame 12/100  12%  3.1 s, about 22 s left" on a terminal (or with VISLAB_PROGRESS=1, a line each).
void showProgress(int k, int n, std::chrono::steady_clock::time_point start) {
  const char* env = std::getenv("VISLAB_PROGRESS");
  const bool lines = env && *env == '1';
  if (!lines && !::isatty(STDERR_FILENO)) return;
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double left = k > 0 ? spent / k * (n - k) : 0.0;
  std::fprintf(stderr, "%sanimate: frame %d/%d  %d%%  %.1f s, about %.0f s left%s", lines ? "" : "\r", k, n,
               100 * k / n, spent, left, lines ? "\n" : "   ");
  if (!lines && k == n) std::fprintf(stderr, "\n");
}

void runAnimate(const AnimateOpts& o) {
  int w = 0, h = 0;
  if (!parseSize(o.size, w, h, 16, 8192)) throw Error("--size " + o.size, "expected WxH, e.g. 512x512");
  if (o.backend != "" && o.backend != "cpu" && o.backend != "gpu")
    throw Error("--backend " + o.backend, "choose cpu or gpu");
  double seconds = 0.0;
  app::AppState s = animatedSession(o, seconds);
  const int n = std::max(1, static_cast<int>(std::lround(seconds * o.fps)));
  auto timeOf = [&](int k) { return seconds * k / n; };
  if (o.printSession >= 0) {
    if (o.printSession >= n) throw Error("--print-session", "the movie has frames 0.." + std::to_string(n - 1));
    std::fputs(app::sessionJsonAt(s, timeOf(o.printSession)).c_str(), stdout);
    return;
  }
  if (o.out.empty()) throw Error("animate", "--out movie.mp4|movie.webm|frames/ is required");
  FrameSink sink(o.out, w, h, o.fps);
  FrameRenderer r;
  io::LoadProgress progress;
  ProgressLine line(o.session, progress);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) {
    std::vector<std::string> warnings;
    app::RaycasterSettings rs = app::stateAt(s, timeOf(k), warnings).a().raycaster;
    if (!o.backend.empty()) rs.gpu = o.backend == "gpu";
    sink.add(r.render(rs, w, h, progress, line), k);
    showProgress(k + 1, n, start);
  }
  sink.finish();
  std::printf("animate: %d frames (%.2f s at %d fps, %dx%d) to %s\n", n, seconds, o.fps, w, h, o.out.c_str());
}
}  // namespace

void addAnimateCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<AnimateOpts>();
  auto* sub = app.add_subcommand("animate", "Render a session's keyframes and series into a movie or numbered PNGs");
  sub->add_option("--session", o->session, "the lab session (its keyframes: the Keyframes panel)")->required();
  sub->add_option("--out", o->out, "movie.mp4 | movie.webm | a folder/ (frame_0000.png ...)");
  sub->add_option("--duration", o->duration,
                  "seconds (default: the session's animation; a series alone plays at "
                  "the Timeline's frames per second)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--fps", o->fps, "frames per second of the movie (default 25)")->check(CLI::Range(1, 240));
  sub->add_option("--size", o->size, "image size WxH (default 512x512)");
  sub->add_option("--backend", o->backend, "cpu | gpu (default: the session's)");
  sub->add_option("--print-session", o->printSession,
                  "K: print the session of frame K (a still: `vislab render --session` of it draws frame K) and exit")
      ->check(CLI::NonNegativeNumber);
  sub->callback([o, &run] { run = [o] { runAnimate(*o); }; });
}

}  // namespace vislab::cli
