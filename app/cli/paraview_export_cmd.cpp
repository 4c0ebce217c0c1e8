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
  int pieces = 1;
  VolumeArgs read;
};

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
  const volume::Volume v = readVolumeWith(rs.volume, read);
  const auto pv =
      app::exportForParaView(rs, v, {o.out, o.pieces, w, h, "vislab paraview-export --session " + o.session});
  std::printf("wrote %s/%s and %s/view.py (run: pvbatch %s/view.py --screenshot out.png)\n", o.out.c_str(),
              pv.dataFile.c_str(), o.out.c_str(), o.out.c_str());
  for (const auto& s : pv.skipped) std::printf("note: not in ParaView, left out: %s\n", s.c_str());
}
}  // namespace

void addParaViewExportCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<ExportOpts>();
  auto* sub =
      app.add_subcommand("paraview-export",
                         "Write a session's volume view for ParaView: the volume (.vti, or .pvti in pieces) and "
                         "view.py, a pvbatch script of the same view");
  sub->add_option("--session", o->session, "the lab session (its volume view: volume, TFs, camera, mode)")->required();
  sub->add_option("volume", o->volume, "use this volume instead of the session's");
  sub->add_option("--out", o->out, "folder to write volume.vti | volume.pvti + pieces, and view.py")->required();
  sub->add_option("--pieces", o->pieces,
                  "N > 1: a .pvti of N slabs along z, which ParaView spreads over MPI ranks (default 1: one .vti)");
  sub->add_option("--size", o->size, "image size WxH the script renders (default 512x512; view.py --size overrides)");
  addVolumeReadOptions(sub, o->read);
  sub->callback([o, &run] { run = [o] { runExport(*o); }; });
}

}  // namespace vislab::cli
