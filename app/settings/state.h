#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "vislab/anim/keyframes.h"
#include "vislab/color/color_mapping.h"
#include "vislab/color/colormap.h"
#include "vislab/filters/pipeline.h"
#include "vislab/isolines/marching_squares.h"
#include "vislab/render/orbit_camera.h"
#include "vislab/render/settings.h"
#include "vislab/render/slice_labels.h"
#include "vislab/smoke/solver.h"
#include "vislab/tf/transfer_function.h"
#include "vislab/tf/transfer_function_2d.h"
#include "vislab/util/fields.h"
#include "vislab/vector/glyphs.h"
#include "vislab/vector/particles.h"
#include "vislab/vector/streamlines.h"

namespace vislab::app {

// What the main area shows.
enum class ViewKind { Field2D, HeightPlot, Volume, ShaderToy };
// The names ("field2d", "heightplot", "volume", "shadertoy") of ViewKind: menus, combos, sessions, --view.
const fields::EnumNames& viewNames();
const char* viewName(ViewKind v);  // viewNames()'s name of v
bool viewFromName(const std::string& s, ViewKind& out);
// The settings sections a view draws with ("colormap", "raycaster", ...): its A/B difference list.
std::vector<std::string> viewSections(ViewKind v);

// Simulation panel: the smoke solver's parameters and the shown field.
struct SimulationSettings {
  bool running = true;                                   // play / pause
  smoke::SmokeParams params;                             // dim 64, dt 0.4, viscosity 0.001, density 10
  smoke::SmokeField field = smoke::SmokeField::Density;  // field shown
  float stepsPerSecond = 60.0f;                          // simulation rate on the lab clock
  bool autoStir = true;                                  // demo stirring until the user drags the mouse
  // A recorded series replayed instead of the simulation (model/field_series.h: `vislab smoke --every K` frames, a
  // (T, H, W[, 2]) .npy); "": the live simulation. The Timeline plays it; replayFrame is the frame shown.
  std::string replay;
  int replayFrame = 0;
};

// Colormap panel: which map, how many colours, and how values map to it.
struct ColormapSettings {
  color::ColormapKind kind = color::ColormapKind::Turbo;  // Turbo first (the course's map)
  int numColors = 256;                                    // 2..256
  color::ColorMapping mapping{0.0f, 10.0f};               // clamp range 0..10, linear
  bool autoRange = true;                                  // follow the field's min/max every frame
  color::Rgb custom[3] = {{0.0f, 0.2f, 0.6f}, {1.0f, 1.0f, 1.0f}, {0.8f, 0.3f, 0.0f}};  // custom 3-colour map
  bool linearFilter = false;  // texture filtering of the 2D view
  // ColormapKind::Preset: a ParaView preset's name and 256 colours of it (saved in the session, so the session
  // does not need the preset file).
  std::string presetName;
  std::vector<color::Rgb> presetColors;
};
// The colours the 2D views use: numColors of the map (of presetColors for ColormapKind::Preset).
std::vector<color::Rgb> colormapTableOf(const ColormapSettings& c);

// Which field an overlay (isolines) or the height plot uses.
enum class IsolineSource { Shown, Density, VelocityMagnitude, ForceMagnitude };

// Height plot panel: the live field as a surface.
struct HeightplotSettings {
  float heightScale = 0.3f;                           // height of the colormap range, as a fraction of the grid width
  IsolineSource heightSource = IsolineSource::Shown;  // field that gives the height
  IsolineSource colorSource = IsolineSource::Shown;   // field that gives the colour
  int colorMode = 0;                                  // 0 colormap (clamped), 1 gradient |dx| |dy|, 2 bivariate
  float gradientScale = 1.0f;                         // gradients are multiplied by this before display / clamping
  bool shading = true;                                // Gouraud (Phong per vertex)
  float material[4] = {0.5f, 0.5f, 1.0f, 5.0f};       // k_a, k_d, k_s, alpha (original framework defaults)
  float light[3] = {300.0f, 300.0f, 200.0f};          // light position, original framework units (plot 500 wide)
  bool wireframe = false;                             // grid lines over the surface
  render::OrbitCamera camera{{0, 0, 0}, 0.0f, 45.0f, 1.6f, 45.0f};  // rotation (45, 0, 0) degrees
};

// Isolines panel: marching squares over the live field.
struct IsolineSettings {
  bool enabled = false;                                         // draw isolines
  int count = 5;                                                // 1..50 lines
  float rangeMin = 0.0f;                                        // first isovalue
  float rangeMax = 10.0f;                                       // last isovalue (original GUI: 0..10)
  bool useColormapRange = true;                                 // follow the colormap's clamp range
  isolines::Placement placement = isolines::Placement::Linear;  // edge midpoints or interpolated
  isolines::Decider decider = isolines::Decider::Asymptotic;    // saddle decider
  IsolineSource source = IsolineSource::Shown;                  // field the lines follow
  bool colorByValue = false;                                    // colour each line through the colormap
  color::Rgb color{1.0f, 1.0f, 1.0f};                           // single colour
  float lineWidth = 1.5f;                                       // pixels
  bool labels = false;                                          // value labels along the lines
  std::string exportPath = "isolines.svg";                      // .svg or .json
};

// Vector field and LIC panels: the smoke's velocity as glyphs and streamlines over the 2D view, and as line
// integral convolution shading it.
using vector::GlyphKind;
// Seeds on a grid, evenly spaced lines (Jobard and Lefer 1997), a rake (N seeds on a segment) or points clicked.
enum class SeedMode { Grid, Even, Rake, Points };
struct VectorSettings {
  bool glyphs = false;             // draw glyphs
  int glyphsX = 24, glyphsY = 24;  // a grid of glyphs, sampled (bilinear), independent of the simulation size
  GlyphKind glyphKind = GlyphKind::Arrows;
  vector::GlyphPlacement glyphPlacement = vector::GlyphPlacement::Grid;
  vector::GlyphLength glyphLength = vector::GlyphLength::Linear;
  float glyphScale = 1.0f;   // the fastest glyph's length, in glyph cells
  bool streamlines = false;  // draw streamlines (RK on the live velocity, periodic)
  SeedMode seeding = SeedMode::Grid;
  int seedsX = 8, seedsY = 8;                                           // seeds on a grid
  float separation = 4.0f;                                              // evenly spaced lines: cells between neighbours
  float rakeX0 = 8.0f, rakeY0 = 32.0f, rakeX1 = 56.0f, rakeY1 = 32.0f;  // a rake's ends, in cells (Shift+drag)
  int rakeSeeds = 16;                                                   // seeds on it, both ends included
  std::vector<glm::vec2> seedPoints;                                    // seeds clicked (Shift+click), in cells
  vector::Integrator integrator = vector::Integrator::RK4;
  float step = 0.5f;  // cells of arc length
  int maxSteps = 200;
  bool bothDirections = true;  // forward and backward from each seed
  float lineWidth = 1.0f;      // pixels: 1 is drawn on the CPU into the picture (thousands stay fast), wider: overlay
  bool speedColor = false;     // streamlines coloured by the speed through the colormap (else white)
  bool speedWidth = false;     // wide streamlines thinner where the flow is slow (width x (0.25 + 0.75 |v| / max))
  vector::ParticleMode particles = vector::ParticleMode::Off;  // pathlines or streaklines from the seed grid
  int trail = 40;                                              // points per pathline, particles per streakline
  int lifetime = 200;                                          // pathlines: steps before a particle restarts
  float streakGap = 1.0f;    // streaklines: cells between neighbours beyond which particles are inserted (0: never)
  bool lic = false;          // shade the 2D view with the LIC of the velocity
  float licLength = 10.0f;   // kernel half-length, cells each way
  float licStrength = 0.8f;  // 0: the colours alone, 1: the colours times the LIC texture
  float licContrast = 1.0f;  // 1: +-2.5 standard deviations of the LIC span black to white
  int licSeed = 1;           // the white noise's seed
  bool licAnimate = false;   // a rippled kernel whose phase follows the lab's clock: the streaks flow
  float licRipple = 8.0f;    // the ripple's wavelength, cells
  float licSpeed = 8.0f;     // how fast the picture flows downstream, cells per second of the lab's clock
};

// Raycaster, Transfer function and 2D transfer function panels: what the volume view renders.
// How a segmentation shows in the volume view: its labels' surfaces, a mask (the volume inside the labels shown
// alone: render::Scene::keep), or both.
enum class LabelsAs { Surfaces, Mask, Both };
const fields::EnumNames& labelsAsNames();      // "surfaces", "mask", "both"
const fields::EnumNames& labelOverlayNames();  // "none", "fill", "outline", "both"

struct RaycasterSettings {
  std::string volume = "builtin:ct-phantom:128";  // VOLUME path or builtin:NAME[:SIZE]
  std::string volumeArray;                        // the array of a file with several (.vtk); "": the first
  int frame = 0;             // the frame of a series shown (a 4D NIfTI, a file pattern, a .pvd: io/volume_series.h)
  bool seriesRange = false;  // a series' value range over all its frames (not each frame's own): TF default, MIP
  render::RenderSettings render;  // mode, interpolation, step, shading, ...
  float azimuth = 30.0f;          // camera, degrees about +z
  float elevation = 20.0f;        // degrees above the xy plane
  float zoom = 1.0f;              // 1: the whole volume in view (its bounding sphere fits)
  bool ortho = false;             // orthographic projection
  // The camera in ParaView's terms (world coordinates); used instead of the orbit angles while the position and
  // the focal point differ (render::CameraSpec).
  glm::vec3 cameraPosition{0.0f};
  glm::vec3 focalPoint{0.0f};
  glm::vec3 viewUp{0.0f, 0.0f, 1.0f};
  float viewAngle = 30.0f;     // vertical field of view of that camera, degrees
  float parallelScale = 0.0f;  // with ortho: half the image height in world units (0: fit the volume)
  float clipNear = 0.0f;       // clipping range, distances from the eye (0, 0: none)
  float clipFar = 0.0f;
  bool showOrientation = false;            // the orientation marker over the volume view (render --annotations)
  bool showScaleBar = false;               // a scale bar in world units over the volume view
  float resolutionScale = 1.0f;            // render resolution / view size, 0.25..2
  float interactiveScale = 0.35f;          // used while dragging
  float dragFps = 30.0f;                   // while dragging, the scale drops further to keep this rate (0: off)
  bool dragCoarseStep = true;              // while dragging, the CPU samples at twice the step
  std::vector<tf::ControlPoint> tfPoints;  // 1D TF in data units; empty: the course default
  bool tfAutoDefault = true;               // set the course default when a volume loads
  std::vector<tf::Widget2D> tf2dWidgets = {tf::Widget2D{}};  // the course's triangle
  bool histogramLog = true;                                  // log counts behind the TF editors
  bool visibilityHistogram = false;    // the visibility histogram over the 1D TF editor (render/visibility_histogram.h)
  std::string tfPath = "tf.json";      // load/save path of the 1D TF
  std::string tf2dPath = "tf2d.json";  // load/save path of the 2D TF
  std::string browseFolder = "/usr/share/mricron/templates";  // where the volume file browser opens
  bool gpu = false;                                           // backend: the CPU core (false) or shaders/raycast.frag
  // Meshes in the view: a mesh file (PLY, STL, OBJ, VTP in the volume's world frame) and the iso-surface of the
  // volume at surfaceValue (the Surface panel; render --surface V), Taubin-smoothed surfaceSmooth times.
  std::string meshFile;
  // A segmentation's labels as surfaces in the view (each label's mask at 0.5, in its table's colour and opacity):
  // the label volume, its table (ITK-SNAP or 3D Slicer; "": default colours) and the labels shown ("3,5"; "": all).
  std::string labels, labelTable, labelsShown;
  LabelsAs labelsAs = LabelsAs::Surfaces;  // the labels as surfaces, as a mask of the volume, or both
  // The labels shown over the slicer's plane: filled (at labelFill times each label's opacity), outlined, or both.
  render::LabelOverlay labelOverlay = render::LabelOverlay::Both;
  float labelFill = 0.4f;
  bool surface = false;
  float surfaceValue = 0.0f;
  int surfaceSmooth = 0;
};

// Whether rs shows its segmentation as a mask of the volume (render::Scene::keep), and over the slicer's plane
// (render::SliceLabels): both need the labels on the volume's grid.
bool labelsMask(const RaycasterSettings& rs);
bool labelsOverSlice(const RaycasterSettings& rs);

// What a ShaderToy iChannel reads (ShaderToy's inputs, plus the lab's own data).
enum class ChannelSource {
  None,
  Image,
  Colormap,
  Field,
  Volume,
  BufferA,
  BufferB,
  BufferC,
  BufferD,
  Keyboard,
  Audio,
  Cubemap,  // a samplerCube from a cross picture, six files, or shadertoy.com's name_1 .. name_5 (glsl/cubemap.h)
  CubeA,    // the Cube A pass (a samplerCube)
  Video     // a video file's frame at the ShaderToy time (looping; video/video_reader.h)
};
enum class ChannelFilter { Nearest, Linear, Mipmap };
// The names of ChannelSource ("none", "image", ..., "bufferD": sessions and the @iChannel hints) with the
// panel's labels, and of ChannelFilter.
const fields::EnumNames& channelSourceNames();
const fields::EnumNames& channelFilterNames();
// "volume" -> ChannelSource::Volume etc. by channelSourceNames(); false if unknown.
bool channelSourceFromName(const std::string& name, ChannelSource& out);
// One iChannel with ShaderToy's sampler settings.
struct ChannelSettings {
  ChannelSource source = ChannelSource::None;
  std::string file;                              // the picture of Image (or Cubemap), the sound of Audio, the video
  ChannelFilter filter = ChannelFilter::Linear;  // ShaderToy's filter
  bool repeat = false;                           // wrap: repeat, or clamp to the edge
  bool vflip = true;                             // images: row 0 at the bottom (ShaderToy's default)
};
// A ShaderToy "Buffer" pass: its own mainImage() shader, drawn before the image into a float target that
// any channel can read, its own included (the previous frame: feedback).
struct BufferPass {
  bool enabled = false;
  std::string file;
  std::array<ChannelSettings, 4> channels;
};

// ShaderToy panel.
struct ShadertoySettings {
  std::string file = "shaders/shadertoy/compositing.glsl";  // the mainImage() shader shown
  bool paused = false;                                      // time stopped
  float time = 0.0f;                                        // current iTime (seconds)
  std::map<std::string, std::vector<float>> uniforms;       // values of annotated uniforms (by name)
  std::map<std::string, bool> toggles;                      // @toggle defines switched on or off
  std::array<ChannelSettings, 4> channels;                  // iChannel0..3 of the image pass
  std::array<BufferPass, 4> buffers;                        // Buffer A..D
  BufferPass cubeA;       // Cube A: mainCubemap(out vec4, in vec2, in vec3 rayOri, in vec3 rayDir), after the buffers
  int cubeSize = 1024;    // Cube A's faces (n x n; shadertoy.com's 1024)
  std::string soundFile;  // a sound pass (vec2 mainSound(int samp, float time)): compiled and reported, not played
  int shownPass = 0;      // pass inspector: what the view shows, 0 the image, 1..4 Buffer A..D
  bool markInvalid = false;  // pass inspector: NaN, Inf and values outside 0..1 in loud colours
};

// The settings a view draws with (everything besides the view choice and the simulation): what an A/B
// comparison can vary. AppState holds one per side.
struct ViewSettings {
  filters::PreprocessOptions preprocessing;
  ColormapSettings colormap;
  HeightplotSettings heightplot;
  IsolineSettings isolines;
  VectorSettings vectors;
  RaycasterSettings raycaster;
  ShadertoySettings shadertoy;
  // Raycaster defaults that differ from the core's: jitter on in the GUI (off on the command line).
  ViewSettings() { raycaster.render.jitter = true; }
};

// How the view shows A and B.
enum class CompareLayout { SideBySide, Wipe, Difference, Flicker };

// A/B compare: B has its own view settings; the camera, the simulation and the time are shared.
struct CompareSettings {
  bool enabled = false;
  CompareLayout layout = CompareLayout::SideBySide;
  float wipe = 0.5f;         // wipe line position, fraction of the view width from the left (A left of it)
  float gain = 4.0f;         // difference image: |A - B| x gain
  float flickerRate = 2.0f;  // flicker: A and B alternate this many times a second (each shown half the period)
  bool editB = false;        // the panels edit B instead of A
};

// The two sides of an A/B comparison; A is the lab's own view (and the only one when not comparing).
enum class Side { A = 0, B = 1 };

// Every panel's settings; saved and loaded as a session (JSON): A's at the top level, B's as "compare.b".
// How a series plays (the Timeline panel): the frame shown is RaycasterSettings::frame.
enum class PlayMode { Once, Loop, Bounce };
struct TimelineSettings {
  bool playing = false;
  float framesPerSecond = 10.0f;  // at most: a frame still being read is waited for, not skipped
  PlayMode mode = PlayMode::Loop;
};

// Keyframes of session settings (the Keyframes panel, `vislab animate`; settings/animation.h): a track animates
// one session key, named by its dotted path in the session ("raycaster.azimuth", "raycaster.tf",
// "shadertoy.uniforms.speed", "compare.b.raycaster.step"); each key holds the JSON value at a time.
struct AnimationKey {
  double time = 0.0;  // seconds of the animation
  std::string value;  // the session key's value there, as JSON text ("30", "[1,0,0]")
};
struct AnimationTrack {
  std::string key;
  anim::Interp interp = anim::Interp::Linear;  // numbers only: other values (names, switches, text) step
  anim::Ease ease = anim::Ease::None;
  std::vector<AnimationKey> keys;  // by time
};
struct AnimationSettings {
  float duration = 0.0f;  // seconds; 0: up to the last key
  float time = 0.0f;      // the Keyframes panel's playhead
  bool playing = false;
  bool loop = true;  // start again at the end (else stop there)
  std::vector<AnimationTrack> tracks;
};

struct AppState {
  ViewKind view = ViewKind::Field2D;  // the view in the main area
  SimulationSettings simulation;
  CompareSettings compare;
  TimelineSettings timeline;
  AnimationSettings animation;
  std::array<ViewSettings, 2> sides;  // A and B

  ViewSettings& side(Side s) { return sides[static_cast<size_t>(s)]; }
  const ViewSettings& side(Side s) const { return sides[static_cast<size_t>(s)]; }
  ViewSettings& a() { return sides[0]; }
  const ViewSettings& a() const { return sides[0]; }
  ViewSettings& b() { return sides[1]; }
  const ViewSettings& b() const { return sides[1]; }
};

// Copies the shared parts (cameras, ShaderToy time) from A into B.
void shareCameraAndTime(const ViewSettings& a, ViewSettings& b);

// The recent-files list after opening `path`: it moves to the front, duplicates go, at most `cap` stay.
std::vector<std::string> addRecent(std::vector<std::string> list, const std::string& path, size_t cap = 8);

}  // namespace vislab::app
