// vislab paraview-export: a session's volume view as data ParaView reads and a pvbatch script of the same view.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "model/paraview_export.h"
#include "settings/session.h"
#include "settings/state.h"
#include "vislab/util/error.h"

namespace vislab::cli {

namespace {
struct ExportOpts {
  std::string session, volume, out, size = "512x512";
  int pieces = 1, fps = 25;
  double duration = 0.0;
  VolumeArgs read;
};

// The session's movie as `vislab animate` makes it (its keyframes, a series' frames), one volume view a frame; none
// where nothing moves.
void addMovie(const ExportOpts& o, const app::AppState& state, app::ParaViewExport& e) {
  std::vector<std::string> more;
  e.fps = o.fps;
  try {
    app::addParaViewMovie(state, app::Side::A, o.duration, o.session, "--duration SECONDS", more, e);
  } catch (const Error&) {
    for (const auto& m : more) std::fprintf(stderr, "error: %s: %s\n", o.session.c_str(), m.c_str());
    throw;
  }
  for (auto& rs : e.movie)
    if (!o.volume.empty()) rs.volume = o.volume;
}

void runExport(const ExportOpts& o) {
  int w = 0, h = 0;
  if (!parseSize(o.size, w, h, 1, 16384)) throw Error("--size " + o.size, "expected WxH, e.g. 512x512");
  app::AppState state;
  std::vector<std::string> warnings;
  app::loadSession(o.session, state, warnings);
  for (const auto& x : warnings) std::fprintf(stderr, "warning: %s: %s\n", o.session.c_str(), x.c_str());
  app::RaycasterSettings rs = state.a().raycaster;
  if (!o.volume.empty()) rs.volume = o.volume;
  VolumeArgs read = o.read;
  if (read.array.empty()) read.array = rs.volumeArray;
  if (read.frame < 0 && !read.time) read.frame = rs.frame;
  io::VolumeSeries series;
  const volume::Volume v = readVolumeWith(rs.volume, read, nullptr, &series);
  app::ParaViewExport e;
  e.dir = o.out, e.pieces = o.pieces, e.width = w, e.height = h;
  e.madeBy = "vislab paraview-export --session " + o.session;
  if (series.size() > 1) e.series = &series, e.read = readOptionsOf(read);
  addMovie(o, state, e);
  const auto pv = app::exportForParaView(rs, v, e);
  std::printf("wrote %s/%s and %s/view.py (run: pvbatch %s/view.py --screenshot out.png%s)\n", o.out.c_str(),
              pv.dataFile.c_str(), o.out.c_str(), o.out.c_str(),
              pv.animation.frames > 0 ? " or --animate frames/frame.png" : "");
  if (pv.animation.frames > 0)
    std::printf("the movie: %d frames over %.6g s (%s)\n", pv.animation.frames, pv.animation.seconds,
                pv.animation.series ? "camera and time step" : "camera");
  for (const auto& s : pv.skipped) std::printf("note: not in ParaView, left out: %s\n", s.c_str());
}
}  // namespace

void addParaViewExportCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<ExportOpts>();
  auto* sub =
      app.add_subcommand("paraview-export",
                         "Write a session's volume view for ParaView: the volume (.vti, .pvti in pieces, a series as "
                         ".pvd) and view.py, a pvbatch script of the same view and of its movie (camera keyframes, "
                         "the time step)");
  sub->add_option("--session", o->session, "the lab session (its volume view: volume, TFs, camera, mode)")->required();
  sub->add_option("volume", o->volume, "use this volume instead of the session's");
  sub->add_option("--out", o->out, "folder to write volume.vti | volume.pvti + pieces, and view.py")->required();
  sub->add_option("--pieces", o->pieces,
                  "N > 1: a .pvti of N slabs along z, which ParaView spreads over MPI ranks (default 1: one .vti)");
  sub->add_option("--size", o->size, "image size WxH the script renders (default 512x512; view.py --size overrides)");
  sub->add_option("--fps", o->fps,
                  "frames a second of the movie view.py --animate saves (default 25), as vislab animate makes it "
                  "from the session's keyframes and series")
      ->check(CLI::Range(1, 240));
  sub->add_option("--duration", o->duration,
                  "seconds of that movie (default: the session's animation, else a series' frames at the "
                  "Timeline's rate)");
  addVolumeReadOptions(sub, o->read);
  sub->callback([o, &run] { run = [o] { runExport(*o); }; });
}

}  // namespace vislab::cli
