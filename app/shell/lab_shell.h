#pragma once
// The lab's window around its model (model/lab_model.h): the GL views of both sides, dialogs, overlays and
// screenshots. lab.cpp owns one Lab and runs the frame loop; each concern has its file in app/shell/.
#include "gl/gl.h"  // glad before GLFW (GLFW must not pull in the system gl.h first)

// clang-format off
#include <GLFW/glfw3.h>
// clang-format on

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "audio/sound_player.h"
#include "gl/shader_watcher.h"
#include "model/lab_model.h"
#include "panels/panels.h"
#include "shell/lab.h"
#include "video/video_writer.h"
#include "views/compare_view.h"
#include "views/field2d_view.h"
#include "views/heightplot_view.h"
#include "views/shadertoy_view.h"
#include "views/view.h"
#include "views/volume_view.h"
#include "vislab/render/view_annotations.h"

namespace vislab::app {

constexpr float kPanelWidth = 380.0f;

// One side's views, one per entry of the view registry (shell/view_registry.h), by ViewKind; A's made at start,
// B's when a comparison starts. And the files they were asked to load.
struct SideViews {
  std::vector<std::unique_ptr<LabView>> views;
  std::string loadedVolume, loadedShader;
  bool made() const { return !views.empty(); }
  LabView& view(ViewKind k) const { return *views[static_cast<size_t>(k)]; }
  // The views the shell reaches beyond the registry: the cursor's cell, the volume panels, the ShaderToy panel.
  Field2DView& field2d() const { return static_cast<Field2DView&>(view(ViewKind::Field2D)); }
  HeightplotView& heightplot() const { return static_cast<HeightplotView&>(view(ViewKind::HeightPlot)); }
  VolumeView& volume() const { return static_cast<VolumeView&>(view(ViewKind::Volume)); }
  ShadertoyView& shadertoy() const { return static_cast<ShadertoyView&>(view(ViewKind::ShaderToy)); }
};

// The state of the dialogs and windows the menus open (none of it is saved).
struct Dialogs {
  bool showShortcuts = false;
  std::string screenshotPath = "screenshot.png";
  bool screenshot = false, screenshotViewOnly = false, screenshotPending = false, screenshotDouble = false;
  bool session = false, sessionSave = false;
  bool open = false;         // File > Open
  std::string browseFolder;  // where the dialogs' file browser was last (the working directory at first)
  std::string sessionPath = "session.json";
  bool paraview = false;                        // File > Export for ParaView
  std::string paraviewDir = "paraview_export";  // the folder it writes volume.vti|pvti and view.py into
  int paraviewPieces = 1;                       // > 1: a .pvti of that many slabs (for MPI ranks)
  std::string paraviewResult;                   // what the last export wrote and left out
  bool record = false;                          // File > Record video
  std::string recordPath = "recording.mp4";     // .mp4 (H.264), .webm (VP9), or a folder of PNGs
  int recordFps = 60;                           // frames per second of the video: the clock's step while recording
};

// A recording of the window (--record, File > Record): every frame, the lab clock stepping 1 / fps per frame so the
// video plays at the speed the lab ran at.
struct Recording {
  std::string path;  // DIR (one PNG per frame) | FILE.mp4 | FILE.webm; empty while not recording
  double step = 1.0 / 60.0;
  int frames = 0;                             // written so far
  std::unique_ptr<video::VideoWriter> video;  // for .mp4 / .webm
  int audioRate = 0;                          // the video's sound track (the ShaderToy view's music), 0 for none
  double audioClock = -1.0;                   // the ShaderToy time of the previous frame (silence while it stands)
  bool active() const { return !path.empty(); }
};

// Frame and simulation rates over half-second windows, for the Simulation panel.
struct FrameRates {
  float fps = 0.0f, sps = 0.0f;
  double windowStart = 0.0;
  int frames = 0;
};

// Everything that lives for one run of the GUI besides the model.
struct Lab {
  const LabOptions& opt;
  GLFWwindow* window = nullptr;
  LabModel model;
  gl::ShaderWatcher watcher;
  std::array<SideViews, 2> sides;        // A and B
  std::unique_ptr<CompareView> compare;  // composes A and B
  bool wipeDragging = false;
  bool cursorValid = false;    // one cursor shared by the 2D view and the height plot
  glm::vec2 cursorCell{0.0f};  // grid cell (fractional) last hovered in either
  TfEditorState tfEditor;
  KeyframesEditor keyframesEditor;  // the Keyframes panel's sweep choice
  PresetBrowser presets;            // the ParaView preset file of the Colormap and Transfer function panels
  ShaderEditorState shaderEditor;
  RawLayout rawLayout;
  SurfacePanelState surfacePanel;
  VolumeInfo volumeInfo;
  std::vector<std::string> dropped;  // files dropped on the window this frame
  Dialogs dialogs;
  int frame = 0;
  FrameRates rates;
  ViewInput viewInput;
  glm::ivec2 viewSize{640, 480};
  CompareNumbers compareNumbers;    // of A's and B's pictures (compare_numbers.cpp)
  RayInspector rayInspector;        // the rays under the cursor while Ctrl is held (sides.cpp)
  double compareNumbersAt = -1.0;   // lab time they were measured at
  std::vector<std::string> recent;  // recently opened files, newest first (File > Open recent)
  std::string recentPath;           // where the list is kept ("" for offline runs)
  Recording recording;
  std::unique_ptr<audio::SoundPlayer> player;  // the ShaderToy music, audible (made when music first plays)

  explicit Lab(const LabOptions& o) : opt(o) {}
  AppState& state() { return model.state; }
  const AppState& state() const { return model.state; }
  SideViews& views(Side s) { return sides[static_cast<size_t>(s)]; }
};

// sides.cpp: the views of both sides.
void makeSide(Lab& lab, Side side);   // the side's views (the registry's), their programs watched
void syncFiles(Lab& lab, Side side);  // loads what the side's settings name (volume, ShaderToy file)
bool comparing(const Lab& lab);
// The side whose settings the panels edit: B while comparing with "edit B", else A.
Side editedSide(const Lab& lab);
ViewInput sideInput(const Lab& lab, ViewInput in);  // the cursor mapped into one side's picture
SidePicture currentPicture(Lab& lab);               // A's picture, or the composition of A and B
void renderView(Lab& lab, float dt);                // renders the shown view (both sides while comparing)
void updateVolumeInfo(Lab& lab);                    // what the volume panels show of the edited side

// recent_files.cpp: the last session and the recent-files list, next to each other in the config folder.
std::string autosavePath(const LabOptions& opt);
void loadRecent(Lab& lab);
void rememberFile(Lab& lab, const std::string& path);

// screenshots.cpp
// A picture's pixels as RGBA8, row 0 at the top (w = h = 0 when it has none yet).
std::vector<unsigned char> readPicture(const SidePicture& pic, int& w, int& h);
// The orientation marker and scale bar the volume view shows over a w x h picture (Raycaster panel toggles);
// false when the view shows none.
bool volumeAnnotations(Lab& lab, int w, int h, render::Overlay& out);
void saveWindowPng(Lab& lab, const std::string& path);
void saveViewScaled(Lab& lab, const std::string& path, int scale);  // the view alone at scale x its size
void saveRequestedScreenshot(Lab& lab);                             // File > Save screenshot, after a frame

// compare_numbers.cpp: the Compare panel's numbers of A's and B's pictures, measured twice a second of the lab
// clock while comparing (and in the first frame of it), after the view rendered.
void updateCompareNumbers(Lab& lab);

// shadertoy_keys.cpp: the window's keys into the model's ShaderToy keyboard texture (not with a --keys track).
void readShadertoyKeys(Lab& lab);

// recording.cpp: --record DIR | FILE.mp4 | FILE.webm, and File > Record.
bool recordsVideo(const std::string& record);
// vislab::Error where the folder of a PNG recording cannot be made.
void startRecording(Lab& lab, const std::string& path, double step);
void recordFrame(Lab& lab);    // the window's frame just drawn
void stopRecording(Lab& lab);  // the video finished and renamed into place; the message says where

// sound.cpp: the ShaderToy view's music played while the view is shown (interactive runs; offline runs only with
// VISLAB_AUDIO_DEVICE set), following its clock.
void updateSound(Lab& lab);
void stopSound(Lab& lab);  // at the end of the run: stops it (offline runs say how much was played)

// menus.cpp: the menu bar, its dialogs and the keyboard shortcuts.
void drawMenuBar(Lab& lab);
void drawDialogs(Lab& lab);
void handleKeys(Lab& lab);

// panel_column.cpp: every panel of the panel table (shell/panel_table.h) in the left column.
void drawPanels(Lab& lab);

// overlays.cpp: the view window with what is drawn over the picture (isolines, probe, wipe, labels).
void drawViewWindow(Lab& lab);

// frame_stats.cpp
void updateFrameRates(Lab& lab, double now);
// VISLAB_FRAME_STATS: the median frame time (and the drag renders) printed when the lab ends.
void printFrameStats(const Lab& lab, const std::vector<double>& frameTimes);

}  // namespace vislab::app
