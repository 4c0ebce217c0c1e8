#pragma once
// File > Export for ParaView and `vislab paraview-export`: the volume view's data and a pvbatch script of it.
#include <string>
#include <vector>

#include "settings/state.h"
#include "vislab/io/volume_series.h"
#include "vislab/render/paraview_script.h"
#include "vislab/volume/volume.h"

namespace vislab::app {

// The volume view of rs on v at w x h as ParaView states it: blend mode or filter, the TFs in data units, the
// camera, background, Phong terms, and the settings ParaView has no counterpart for (view.skipped).
render::ParaViewView paraViewViewOf(const RaycasterSettings& rs, const volume::Volume& v, int w, int h);

// What to write where: into `dir` (created), volume.vti (pieces 1) or volume.pvti with its pieces, and view.py; a
// series as volume.pvd over volume_0000.vti (.pvti) ..., each frame with its data time.
struct ParaViewExport {
  std::string dir;
  int pieces = 1;
  int width = 512, height = 512;
  std::string madeBy;                        // a comment in the script: the command or session
  const io::VolumeSeries* series = nullptr;  // the session's series (more than one frame), or null
  io::ReadOptions read;                      // how its frames are read
  // The lab's movie: the volume view at each frame k (the session at t_k = seconds k / n); empty: a still.
  std::vector<RaycasterSettings> movie;
  double seconds = 0.0;
  int fps = 25;
};
// The session's movie into e (e.fps as set): the volume view of `side` at each frame of its keyframes and series
// (prepareAnimation's), over `duration` seconds (0: the keys' or the series' own). Left a still where nothing moves
// (no keys, no series in e, no duration). A refused animation throws as prepareAnimation does, its messages in
// `more`; source and durationHint name the session and the way to give a duration in them.
void addParaViewMovie(const AppState& state, Side side, double duration, const std::string& source,
                      const std::string& durationHint, std::vector<std::string>& more, ParaViewExport& e);
// Writes the files; returns the view written (its skipped list is what the user should be told). A movie becomes
// ParaView's animation (render::ParaViewAnimation): the camera and the series' time step move with it; other
// settings the lab animates are held at the session's values there, and listed in skipped.
render::ParaViewView exportForParaView(const RaycasterSettings& rs, const volume::Volume& v, const ParaViewExport& e);

}  // namespace vislab::app
