#pragma once
// One ImGui panel per task, each a free function over plain settings (the imgui_demo shape). Panels
// never call OpenGL; what they cannot do themselves they return as a request.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gl/shader_log.h"
#include "model/shader_editor.h"
#include "settings/state.h"
#include "vislab/field/grid2d.h"
#include "vislab/filters/image_metrics.h"
#include "vislab/glsl/annotations.h"
#include "vislab/io/volume_series.h"
#include "vislab/render/ray_trace.h"
#include "vislab/render/scene_memory.h"
#include "vislab/render/visibility_histogram.h"
#include "vislab/surface/cube_cell.h"
#include "widgets/preset_picker.h"

namespace vislab::app {

// What the Simulation panel shows besides settings.
// What the Timeline plays: the series of the view shown, a volume series in the volume view (the playhead is
// RaycasterSettings::frame), the recorded 2D series in the 2D views (SimulationSettings::replayFrame). No frames:
// nothing to play (the panel says how to open one).
struct TimelineStatus {
  bool volume = true;         // a volume series (else a 2D recording)
  std::string source;         // what plays
  std::vector<double> times;  // each frame's time, in `unit` ("" : the frames' numbers)
  std::string unit;
  int shown = -1;           // the frame on screen
  std::vector<int> cached;  // frames read and held
  float rangeScan = -1.0f;  // the range over the series being scanned: the fraction read (-1: not scanning)
};
// The transport (first, back, play / pause, on, last), the frame slider over the frames, the strip of the frames held
// and the time shown: the Timeline panel and the Simulation panel's replay share it.
void drawTimelineStrip(TimelineSettings& t, int& frame, const TimelineStatus& st);
struct SimulationStatus {
  long steps = 0;                // steps since reset
  float stepsPerSecond = 0.0f;   // measured simulation rate
  float framesPerSecond = 0.0f;  // measured frame rate
  int replayFrames = 0;          // a replay's frames (0: the simulation runs live)
};
// Buttons the Simulation panel pressed this frame.
struct SimulationRequests {
  bool reset = false;       // clear the fields
  bool singleStep = false;  // one step while paused
};
SimulationRequests drawSimulationPanel(SimulationSettings& s, const SimulationStatus& status);
// The same panel while a recorded series replays (SimulationSettings::replay): its frames played by the Timeline's
// play, rate and end mode, the frame slider, the step shown, and Live (the simulation goes on from the frame shown).
SimulationRequests drawReplayPanel(SimulationSettings& s, TimelineSettings& t, const SimulationStatus& status,
                                   const TimelineStatus& timeline);

void drawPreprocessingPanel(filters::PreprocessOptions& p);

// dataRange: range of the shown field (for the auto button); forced: quantization's [0, L], if any;
// shownRange: this frame's effective clamp range (shown while auto or forced).
// ParaView presets (widgets/preset_picker.h) import as the map and the map exports as one.
void drawColormapPanel(ColormapSettings& c, field::Range dataRange, bool rangeForced, field::Range shownRange,
                       PresetBrowser& presets, std::string& message);

void drawHeightplotPanel(HeightplotSettings& h);
// What the Isolines panel shows and asks for.
struct IsolineStatus {
  size_t segments = 0;         // segments drawn this frame
  float extractMs = 0.0f;      // time of the extraction
  field::Range colormapRange;  // for "use colormap range"
};
struct IsolineRequests {
  bool exportFile = false;  // write settings.exportPath (.svg or .json)
};
IsolineRequests drawIsolinesPanel(IsolineSettings& s, const IsolineStatus& status);
// What the volume panels show and ask for (the view owns the volume; panels only read these).
struct VolumeInfo {
  bool loaded = false;
  std::string path;  // loaded volume
  glm::ivec3 dims{0};
  volume::Geometry geometry;
  std::vector<std::string> arrays, warnings;  // the file's scalar arrays (.vtk); what the reader changed
  std::string arrayName;                      // the array read
  std::string arrayKind = "array";            // "series" for DICOM
  std::string type;
  float minValue = 0.0f, maxValue = 1.0f;
  float maxGradient = 1.0f;                        // largest gradient magnitude (2D TF axis)
  const std::vector<double>* histogram = nullptr;  // 256 bins over [min, max]
  bool loading = false;
  float progress = 0.0f;
  std::string loadStep;  // what the load does now
  std::string error;
  std::vector<render::MemoryItem> memory;  // bytes of the voxels and of each helper, voxels first
  uint64_t memoryAvailable = 0;            // what a new volume may use (util::availableMemory)
  float renderMs = 0.0f;
  glm::ivec2 renderSize{0};
  std::string command;    // the equivalent `vislab render ...`
  bool probeHit = false;  // first hit under the cursor
  glm::vec3 probePos{0.0f};
  float probeValue = 0.0f;
  std::string probeLabel;                      // the segmentation's label there (SurfaceModel::labelAt), or ""
  std::optional<surface::CubeCell> probeCell;  // with the surface on: the marching cubes cell there, at its value
  std::shared_ptr<const render::VisibilityHistogram> visibility;  // the last render's, where asked for
  void* histogram2dTexture = nullptr;                             // ImTextureID of the value x gradient histogram
  void* histogramSecondTexture = nullptr;  // ImTextureID of the value x second-derivative histogram
  float maxSecond = 0.0f;                  // largest |f''| (third axis runs over [-maxSecond, maxSecond])
  bool aoComputing = false;                // the ambient-occlusion grid is being computed
  float aoProgress = 0.0f;
  float aoMs = 0.0f;     // time of the last AO computation
  glm::ivec3 aoDims{0};  // its grid points
};
// Ray panel: the recorded rays of one view pixel (A's, and B's while comparing), filled by the shell while Ctrl
// is held over the volume view.
struct RayInspector {
  bool valid = false;
  glm::ivec2 pixel{0};  // view pixel, row 0 at the top
  glm::ivec2 size{0};   // the view (side) size the rays were cast for
  std::array<render::RayTrace, 2> traces;
  bool hasB = false;     // traces[1] is B's ray
  render::RayTrace gpu;  // A's ray through the GPU ray caster (when A renders on the GPU)
  bool hasGpu = false;
  float maxValue = 1.0f, maxGradient = 1.0f;  // plot normalisation (the volume's)
  glm::ivec3 dims{0};                         // the volume's, for the inset
  float azimuth = 0.0f, elevation = 0.0f;     // the view's camera (the inset looks from 90 degrees beside it)
  int cursor = -1;                            // index of A's sample under the plot cursor (-1: none); the view marks it
  std::array<bool, 8> shown = {true, false, true, true, true, false, false, false};  // plotSeries()' order
  std::string csvPath = "ray.csv", jsonPath = "ray.json";
  std::string message;  // what the last export did
};
void drawRayPanel(RayInspector& st);
// Vector field: glyphs of the velocity over the 2D view; Streamlines: its streamlines, pathlines and streaklines;
// frame: this frame's lines and speed.
struct FieldFrame;
void drawVectorPanel(VectorSettings& s, const FieldFrame& frame);
// Streamlines panel: streamlines (seeds, integrator, step, stopping), pathlines and streaklines.
void drawStreamlinesPanel(VectorSettings& s, const FieldFrame& frame);
// LIC: the velocity's line integral convolution shading the 2D view; frame: this frame's LIC and its cost.
void drawLicPanel(VectorSettings& s, const FieldFrame& frame);
// A raw file's layout, given by the user in the raw dialog.
struct RawLayout {
  std::string path;
  int dims[3] = {256, 256, 256};
  int type = 3;  // index into uint8, int8, uint16, int16, uint32, int32, float32, float64
  bool bigEndian = false;
  int headerBytes = 0;  // bytes to skip before the voxels
};
struct VolumeRequests {
  std::string load;  // path to load (file or builtin:NAME)
  bool cancelLoad = false;
  bool loadRaw = false;  // load rawLayout
};
// Compare panel: A/B comparison of the current view.
struct CompareRequests {
  bool start = false;  // the user turned the comparison on: B = A
  bool copyAToB = false;
  bool swap = false;  // exchange A and B
};
// The numbers of the two pictures shown (the shell measures them twice a second while comparing).
struct CompareNumbers {
  bool valid = false;
  filters::ImageDifference d;
  int width = 0, height = 0;  // the pictures' size
  std::string note;           // why there are none (pictures of different sizes)
};
CompareRequests drawComparePanel(CompareSettings& c, const std::vector<std::string>& differences,
                                 const CompareNumbers& numbers);
// Raycaster: the volume, the back end, interpolation, camera, crop and clipping, resolution.
VolumeRequests drawRaycasterPanel(RaycasterSettings& s, const VolumeInfo& info, RawLayout& raw);
// Timeline: the strip, the frame being read, the rate and the end's mode; for a volume series the range switch (rs).
void drawTimelinePanel(TimelineSettings& t, int& frame, const TimelineStatus& st, RaycasterSettings* rs);
// Keyframes: the animation's time and transport, Add key, the presets, every track with its interpolation and keys.
// The sweep preset's choice is the panel's own (KeyframesEditor, owned by the lab); what the buttons ask for comes
// back as requests.
struct KeyframesEditor {
  int sweepRow = -1;                   // which numeric setting a sweep animates (keyframeSweepKeys()); -1: the zoom
  float sweepRange[2] = {0.5f, 2.0f};  // from, to
};
struct KeyframesRequests {
  bool addKey = false, orbit = false, clear = false, sweep = false;
  int removeTrack = -1, removeKey = -1;  // a key to delete (the track goes with its last key)
};
// The settings a sweep can animate: the volume view's numeric rows, as (session key, label).
std::vector<std::pair<std::string, std::string>> keyframeSweepKeys();
KeyframesRequests drawKeyframesPanel(AnimationSettings& a, KeyframesEditor& e);
// Compositing: what a ray computes and how its samples combine (shared by the CPU and GPU ray casters).
void drawCompositingPanel(render::RenderSettings& g, const VolumeInfo& info);
// Surface: the iso-surface mesh shown in the volume view, a mesh file beside it, their look, numbers and export.
struct SurfaceStatus;
struct SurfacePanelState {
  std::string meshFile, exportPath = "surface.ply";
  std::string labels, labelTable, labelsShown;  // the label fields as typed, taken by Show
  bool filled = false;                          // the fields were filled from the settings (a session's files)
  std::string message;                          // what the last export did
  std::optional<surface::CubeCell> cell;        // the case inspector's cell: the last under the cursor
  float cellValue = 0.0f;                       // the value it was cut at
};
struct SurfaceRequests {
  std::string exportPath;  // write the surface there
  bool cancel = false;     // stop the build running
};
SurfaceRequests drawSurfacePanel(RaycasterSettings& s, const VolumeInfo& info, const SurfaceStatus& st,
                                 SurfacePanelState& ps);
// Lighting: the gradient, the shading model and its terms, the light, ambient occlusion.
void drawLightingPanel(render::RenderSettings& g, const VolumeInfo& info);
// Editing state of the Transfer function panel (owned by the lab): undo stack, presets, selection.
struct TfPreset {
  std::vector<tf::ControlPoint> points;  // the TF
  render::Mode mode;                     // stored with it
  render::Shading shading;
};
struct TfEditorState {
  std::vector<std::vector<tf::ControlPoint>> undo;  // earlier TFs, newest last
  std::vector<TfPreset> presets;
  int selected = -1;  // point edited by the colour picker
};
// ParaView presets apply as the TF's colours (and opacities, where the preset has them); the TF exports as one.
void drawTransferFunctionPanel(RaycasterSettings& s, const VolumeInfo& info, TfEditorState& st, PresetBrowser& presets,
                               std::string& message);
void drawTf2dPanel(RaycasterSettings& s, const VolumeInfo& info, std::string& message);

// Requests of the ShaderToy panel.
struct ShadertoyRequests {
  bool loadFile = false;        // (re)load settings.file
  bool resetTime = false;       // set time to 0
  bool togglesChanged = false;  // a @toggle checkbox changed: rebuild
};
// What the ShaderToy panel shows besides settings.
struct ShadertoyStatus {
  std::string error;                                           // the current program's error (last good keeps running)
  const std::vector<glsl::Annotation>* annotations = nullptr;  // widgets to draw
  bool inspected = false;                                      // pixel under the cursor
  glm::vec4 pixel{0.0f};
  std::string generatedSource;                           // what the compiler gets
  const std::vector<std::string>* webglNotes = nullptr;  // where shadertoy.com's WebGL would draw otherwise
  std::string shaderRoot;                                // the folder relative file names start from
  // The pass inspector: every pass's float value under the cursor, and the shown pass's invalid pixels.
  struct PassValue {
    std::string pass;
    glm::vec4 value{0.0f};
  };
  std::vector<PassValue> passValues;
  size_t nanPixels = 0, infPixels = 0, belowPixels = 0, abovePixels = 0;
  std::array<size_t, 4> nanIn{};  // the shown pass's NaN pixels per channel (r, g, b, a)
};
// `time` is the ShaderToy clock (the lab's frame state; iTime): the panel steps and sets it.
ShadertoyRequests drawShadertoyPanel(ShadertoySettings& s, const ShadertoyStatus& status, ShaderEditorState& editor,
                                     float& time);

// Returns true when the user asked to rebuild every program.
bool drawShaderLogPanel(const std::vector<gl::ShaderLogEntry>& log, const std::vector<std::string>& failing);

// A "(?)" marker with a tooltip, for parameters whose meaning is not obvious.
void helpMarker(const char* text);
// A collapsed "How it works" section with the method's formula and source.
void howItWorks(const char* text);

}  // namespace vislab::app
