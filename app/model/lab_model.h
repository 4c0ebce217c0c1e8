#pragma once
// What the lab does, without a window: the settings, the simulation and its clock, both sides' 2D pipeline,
// undo, sessions and opened files. shell/lab.cpp is the window around it; tests/model/test_lab_model.cpp drives it.
#include <array>
#include <string>
#include <vector>

#include "model/field_frame.h"
#include "model/field_series.h"
#include "model/keyframe_player.h"
#include "model/playhead.h"
#include "settings/state.h"
#include "vislab/glsl/keyboard.h"
#include "vislab/smoke/solver.h"
#include "vislab/util/history.h"

namespace vislab::app {

// What a file opened in the lab (dropped, from the recent list, a panel) is taken for, by its extension (a folder of
// `vislab smoke --every` frames: a replay).
enum class FileKind { Session, Shader, Volume, Replay };
FileKind fileKind(const std::string& path);

struct LabModel {
  AppState state;
  smoke::SmokeSolver solver;
  std::array<FieldFrame, 2> frames;      // this frame's 2D pipeline results, A and B
  History<std::string> history;          // undo/redo over every settings change (session JSON snapshots)
  std::string message;                   // the last error or notice, for the status line
  double simAccumulator = 0.0;           // simulation steps owed to the clock
  long stepsTaken = 0;                   // steps since the rate was last read (the shell's frame statistics)
  double clock = 0.0;                    // seconds of the lab's clock (every frame's dt): the animated LIC's phase
  glsl::KeyboardState keys;              // ShaderToy's keyboard texture, this frame
  std::vector<glsl::KeyEvent> keyTrack;  // --keys: scripted presses on the ShaderToy clock (then the window's keys
                                         // are not read)
  double keyTrackTime = -1.0;            // the clock up to which the track has been applied
  float shadertoyTime = 0.0f;            // the ShaderToy clock (iTime), shared by A and B: frame state, set from a
                                         // session's "time" when one opens and written back when one is saved
  // The series the volume view shows (frames; whether the frame asked for is on screen), set by the shell each frame,
  // and the playhead that steps through it while the timeline plays.
  int seriesFrames = 0;
  bool frameShown = true;
  Playhead playhead;
  KeyframePlayer keyframes;  // the animation's playhead and the base of the next key (the Keyframes panel)
  // A recorded 2D series replayed instead of the simulation (SimulationSettings::replay), stepped by the Timeline's
  // rate and mode; the frame in the solver.
  FieldSeries replay;
  std::string replayOpened;  // the spec `replay` holds ("": the simulation runs live)
  int replayShown = -1;
  Playhead replayPlayhead;

  // One frame of the clock: the simulation's steps for dt seconds, the ShaderToy time, the keyframes, the series'
  // playhead (both sides), both 2D pipelines.
  void advance(double dt);
  // The simulation's steps for dt seconds (at most 8 a frame: a slow frame never snowballs).
  void simulate(double dt);
  // A replay instead: its series opened when the setting names a new one (a bad one: the message, and live again),
  // the frame stepped and put into the solver. The live simulation goes on from the last frame shown.
  void advanceReplay(double dt);
  // Both sides' shown fields and isolines (B only while comparing).
  void updateFields();
  // The user stirs the smoke at a grid cell (the demo stirring stops).
  void stir(glm::ivec2 cell, glm::vec2 delta);

  // The state as a session saves it: the settings, with the ShaderToy clock as its "time".
  AppState stateToSave() const;
  // Opens a session into the state: missing keys keep their values, each warning goes to stderr and the
  // status line says how many there were. Throws vislab::Error (the state unchanged) when the file is bad.
  void openSession(const std::string& path);
  // Opens a file by its kind: a session, a ShaderToy shader (shown in the ShaderToy view) or a volume.
  void openFile(const std::string& path);
  // A volume the user opens (File > Open, a drop, the panel's browser, --volume, the first start) takes the iso value
  // of the middle of its range once it has loaded, as the command line's default is; a session's iso stays.
  std::string isoFromVolume;  // the path whose load sets the iso value ("" : none pending)
  // Called when a volume has loaded: the iso value of each side showing `path` becomes the middle of [lo, hi] where
  // that path is pending.
  void volumeLoaded(const std::string& path, float lo, float hi);
  // Writes side A's isolines to its export path; the status line says what happened.
  void exportIsolines();

  // Records the settings as an undo step when they changed (called when no mouse button is held); not while the
  // keyframes play (the settings they move are no edit).
  void recordEdit();
  // Undo / redo: the settings as they were; the clock and the demo stirring are not part of an edit.
  void undo();
  void redo();
  // The camera of the shown view back to its default.
  void resetCamera();

 private:
  void restore(const std::string& snapshot);
};

}  // namespace vislab::app
