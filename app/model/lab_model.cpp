#include "model/lab_model.h"

#include <algorithm>
#include <filesystem>
#include <string_view>

#include "settings/animation.h"
#include "settings/raycaster_fields.h"
#include "settings/session.h"

#include <cstdio>

#include "vislab/io/npy.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

namespace vislab::app {

FileKind fileKind(const std::string& path) {
  const std::string ext = io::detail::extensionOf(path);
  if (ext == ".json") {  // a session, or a shadertoy.com export (its shaders have "renderpass" lists)
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) < (64u << 20) && !ec) {
      try {
        const auto bytes = io::readFileBytes(path);
        if (std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()).find("\"renderpass\"") !=
            std::string_view::npos)
          return FileKind::Shader;
      } catch (const std::exception&) {  // unreadable: openSession reports it
      }
    }
    return FileKind::Session;
  }
  if (ext == ".glsl" || ext == ".frag") return FileKind::Shader;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))  // the frames of `vislab smoke --every K --out DIR/`
    for (const auto& e : std::filesystem::directory_iterator(path, ec))
      if (e.path().filename().string().rfind("velocity_", 0) == 0 && e.path().extension() == ".npy")
        return FileKind::Replay;
  return FileKind::Volume;
}

void LabModel::simulate(double dt) {
  auto& sim = state.simulation;
  solver.setParams(sim.params);
  if (!sim.running) return;
  simAccumulator += dt * sim.stepsPerSecond;
  int n = 0;
  while (simAccumulator >= 1.0 && n < 8) {
    if (sim.autoStir) smoke::scriptedStir(solver, solver.steps());
    solver.step();
    simAccumulator -= 1.0;
    ++n;
  }
  if (simAccumulator > 1.0) simAccumulator = 0.0;
  stepsTaken += n;
}

void LabModel::advanceReplay(double dt) {
  SimulationSettings& sim = state.simulation;
  auto stop = [&](const std::string& why) {
    message = why;
    std::fprintf(stderr, "error: %s\n", why.c_str());
    sim.replay.clear(), replayOpened.clear(), replayShown = -1;
  };
  if (sim.replay != replayOpened) {
    try {
      replay = openFieldSeries(sim.replay);
    } catch (const Error& e) {
      return stop(e.what());
    }
    replayOpened = sim.replay, replayShown = -1;
    message = "replaying " + sim.replay + " (" + std::to_string(replay.size()) + " frames)";
  }
  const int n = static_cast<int>(replay.size());
  sim.replayFrame = std::clamp(sim.replayFrame, 0, n - 1);
  sim.replayFrame = advancePlayhead(state.timeline, replayPlayhead, sim.replayFrame, n, dt, true);
  if (sim.replayFrame == replayShown) return;
  try {
    loadFieldFrame(replay, static_cast<size_t>(sim.replayFrame), solver);
    replayShown = sim.replayFrame;
  } catch (const Error& e) {
    stop(e.what());
  }
}

void LabModel::updateFields() {
  for (Side side : {Side::A, Side::B}) {
    if (side == Side::B && !state.compare.enabled) break;
    const ViewSettings& vs = state.side(side);
    FieldFrame& f = frames[static_cast<size_t>(side)];
    updateShownField(solver, state.simulation.field, vs, f);
    updateIsolines(solver, vs, f);
    updateVectors(solver, vs, clock, f);
  }
}

void LabModel::advance(double dt) {
  clock += dt;
  if (!state.a().shadertoy.paused) shadertoyTime += static_cast<float>(dt);
  advanceAnimation(state, keyframes, dt);
  if (!state.simulation.replay.empty()) {
    advanceReplay(dt);
  } else {
    replayOpened.clear(), replayShown = -1;
    simulate(dt);
  }
  const int frame = advancePlayhead(state.timeline, playhead, state.a().raycaster.frame, seriesFrames, dt, frameShown);
  state.a().raycaster.frame = state.b().raycaster.frame = frame;
  keys.beginFrame();
  if (!keyTrack.empty()) {  // a frame at time t sees the events up to t
    glsl::applyKeyTrack(keyTrack, keyTrackTime, shadertoyTime, keys);
    keyTrackTime = shadertoyTime;
  }
  updateFields();
}

void LabModel::stir(glm::ivec2 cell, glm::vec2 delta) {
  if (delta.x == 0.0f && delta.y == 0.0f) return;
  state.simulation.autoStir = false;  // the user stirs now
  solver.stir(cell.x, cell.y, delta.x, delta.y);
}

void LabModel::openSession(const std::string& path) {
  AppState next = state;
  std::vector<std::string> warnings;
  loadSession(path, next, warnings);  // throws, leaving the state as it was
  state = next;
  shadertoyTime = state.a().shadertoy.time;  // the clock starts where the session says
  solver.setParams(state.simulation.params);
  keyframes = KeyframePlayer{};  // the session's animation starts where it says
  for (const auto& p : animationProblems(state)) warnings.push_back(p);
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s: %s\n", path.c_str(), w.c_str());
  message = "opened " + path;
  if (!warnings.empty())
    message += " (" + std::to_string(warnings.size()) + " warning" + (warnings.size() > 1 ? "s" : "") + ": " +
               warnings.front() + ")";
}

void LabModel::openFile(const std::string& path) {
  switch (fileKind(path)) {
    case FileKind::Session:
      openSession(path);
      break;
    case FileKind::Shader:
      state.a().shadertoy.file = path;  // the shell's file sync loads it
      state.view = ViewKind::ShaderToy;
      break;
    case FileKind::Replay:
      state.simulation.replay = path;
      if (state.view != ViewKind::HeightPlot) state.view = ViewKind::Field2D;
      break;
    case FileKind::Volume:
      state.a().raycaster.volume = path;
      state.view = ViewKind::Volume;
      isoFromVolume = path;
      break;
  }
}

void LabModel::volumeLoaded(const std::string& path, float lo, float hi) {
  if (path.empty() || path != isoFromVolume || !(hi >= lo)) return;
  for (ViewSettings* side : {&state.a(), &state.b()})
    if (side->raycaster.volume == path) side->raycaster.render.isoValue = 0.5f * (lo + hi);
  isoFromVolume.clear();
}

void LabModel::exportIsolines() {
  const std::string& path = state.a().isolines.exportPath;
  try {
    const std::string text = isolinesFileText(frames[0], state.a(), path);
    io::writeFileAtomic(path, text.data(), text.size());
    message = "wrote " + path;
  } catch (const std::exception& e) {
    message = std::string("error: ") + e.what();
  }
}

void LabModel::recordEdit() {
  // The demo stirring changes by itself: it is no edit (the clock is frame state, not in the settings).
  if (state.animation.playing) return;
  AppState snap = state;
  snap.simulation.autoStir = false;
  history.record(sessionToJson(snap));
}

void LabModel::restore(const std::string& snapshot) {
  AppState next = state;
  std::vector<std::string> ignored;  // snapshots are the lab's own JSON
  try {
    sessionFromJson(snapshot, "history", next, ignored);
  } catch (const Error&) {
    return;
  }
  next.simulation.autoStir = state.simulation.autoStir;
  state = next;
}

AppState LabModel::stateToSave() const {
  AppState s = state;
  s.a().shadertoy.time = s.b().shadertoy.time = shadertoyTime;
  return s;
}

void LabModel::undo() {
  if (history.canUndo()) restore(history.undo());
}
void LabModel::redo() {
  if (history.canRedo()) restore(history.redo());
}

void LabModel::resetCamera() {
  if (state.view == ViewKind::HeightPlot) state.a().heightplot.camera = HeightplotSettings{}.camera;
  if (state.view == ViewKind::Volume) resetVolumeCamera(state.a().raycaster);
}

}  // namespace vislab::app
