// vislab animate: a session's keyframes and series rendered frame by frame into a movie or numbered pictures
// (README: Time). Frame k is the still `vislab render --session` draws of the session at t_k = k D / n
// (--print-session K prints it).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "cli/animation_frames.h"
#include "cli/commands.h"
#include "cli/render_scene.h"
#include "settings/animation.h"
#include "settings/raycaster_fields.h"
#include "settings/session.h"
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

// The session to animate, its load warnings and keyframe problems on stderr (the first one thrown).
app::Animation animatedSession(const AnimateOpts& o) {
  app::AppState s;
  std::vector<std::string> warnings;
  app::loadSession(o.session, s, warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s: %s\n", o.session.c_str(), w.c_str());
  std::vector<std::string> more;
  try {
    return app::prepareAnimation(std::move(s), o.session, o.duration, o.fps, more, "--duration SECONDS");
  } catch (const Error&) {
    for (const auto& p : more) std::fprintf(stderr, "error: %s: %s\n", o.session.c_str(), p.c_str());
    throw;
  }
}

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
  const app::Animation a = animatedSession(o);
  const int n = a.frames;
  if (o.printSession >= 0) {
    if (o.printSession >= n) throw Error("--print-session", "the movie has frames 0.." + std::to_string(n - 1));
    std::fputs(app::sessionJsonAt(a.state, a.timeOf(o.printSession)).c_str(), stdout);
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
    app::RaycasterSettings rs = app::stateAt(a.state, a.timeOf(k), warnings).a().raycaster;
    if (!o.backend.empty()) rs.gpu = o.backend == "gpu";
    sink.add(r.render(rs, w, h, progress, line), k);
    showProgress(k + 1, n, start);
  }
  sink.finish();
  std::printf("animate: %d frames (%.2f s at %d fps, %dx%d) to %s\n", n, a.seconds, o.fps, w, h, o.out.c_str());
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
