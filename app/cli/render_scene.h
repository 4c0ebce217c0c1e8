#pragma once
// The scene `vislab render` and `vislab animate` draw: the volume read as the settings say, and every helper the
// settings need (gradients, occlusion, bricks, the skip bound, the 16-bit copies) built beside it.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/progress_line.h"
#include "settings/state.h"
#include "vislab/render/ambient_occlusion.h"
#include "vislab/render/raycaster.h"
#include "vislab/render/scene_meshes.h"
#include "vislab/surface/label_surfaces.h"
#include "vislab/surface/mesh.h"
#include "vislab/volume/bound_grid.h"

namespace vislab::cli {

// What the command line adds to a session's settings: --tf, --tf2d (a file or the JSON itself), the volume's read
// options and --repeat (which decides whether stored gradients pay).
struct SceneInputs {
  std::string tf, tf2d;
  VolumeArgs read;
  // The scene serves many renders (render --repeat, animate, the Python module's kept scene): gradients are stored
  // where that pays (render::storedGradientsPay); a single picture differentiates the voxels where it samples.
  bool manyFrames = false;
  bool reportTimes = false;  // print the helpers' build times (the occlusion grid's) beside the frames' (--repeat)
  std::optional<std::pair<float, float>> seriesRange;  // with rs.seriesRange: the range over the series, if known
};

// The volume and every helper a render of these settings reads, and the scene that points at them.
struct SceneData {
  volume::Volume volume;                   // what readSceneVolume read
  const volume::Volume* source = nullptr;  // or a volume held elsewhere (Python's), rendered without a copy
  const volume::Volume& voxels() const { return source ? *source : volume; }
  volume::GradientVolume gradients;
  volume::SecondDerivativeVolume second;
  render::OcclusionVolume occlusion;
  render::BrickGrid bricks;
  volume::BoundGrid bound;
  volume::CompactVolume compact;
  volume::CompactGradients compactGradients;
  surface::Mesh fileMesh, surfaceMesh;             // the settings' mesh file and iso-surface (empty: none)
  std::vector<surface::LabelSurface> labelMeshes;  // the settings' label surfaces
  volume::Volume labelGrid;  // the labels shown on the volume's grid (Scene::keep, the slicer's labels), when asked
  render::SliceLabels sliceLabels;              // the labels over the slicer's plane (Scene::sliceLabels)
  std::unique_ptr<render::SceneMeshes> meshes;  // both, ready to intersect (null: neither)
  render::Scene scene;
};

// What decides a derived scene besides the camera (render, animate and the Python module's kept scene): the volume,
// its array and frame, the TF arguments and their files as they are now (a rewritten file derives anew), the
// session's TFs, the back end and every render row. Equal keys: the same scene.
std::string sceneKey(const SceneInputs& in, const app::RaycasterSettings& rs);
// The value range over every frame of the series spec names (io::seriesValues): what --series-range maps over.
std::pair<float, float> rangeOfSeries(const std::string& spec);
// Reads the volume of rs (a series' frame: the read options', else rs.frame), refusing one whose voxels and helpers
// would not fit in memory before allocating it. With rs.seriesRange its value range is the series' (in.seriesRange,
// else every frame scanned).
volume::Volume readSceneVolume(const SceneInputs& in, const app::RaycasterSettings& rs, const render::RenderSettings& s,
                               io::LoadProgress& progress);
// Builds what the settings need of d.voxels() (render::sceneNeeds): TFs, gradients, occlusion, bricks, the skip bound
// (both back ends) and on the CPU its compact copies, where they fit in `available` bytes. Replaces what d held.
// Sets an unset (NaN) iso value to the middle of the value range.
void deriveScene(const SceneInputs& in, const app::RaycasterSettings& rs, render::RenderSettings& s, SceneData& d,
                 uint64_t available, ProgressLine& line);
// Both, with a progress line on a terminal.
void buildScene(const SceneInputs& in, const app::RaycasterSettings& rs, render::RenderSettings& s, SceneData& d,
                io::LoadProgress& progress, ProgressLine& line);
// IMG.png (8-bit RGBA) or IMG.npy (float32 (H, W, 4), row 0 at the top).
void writeImage(const std::string& path, const render::Image& img);

}  // namespace vislab::cli
