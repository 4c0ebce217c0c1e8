#pragma once
// The meshes of the volume view in the lab (the Surface panel): the iso-surface of the volume shown at the settings'
// value and the mesh file, built together on a worker (marching cubes, smoothing, the file read, Embree's BVH) with
// their numbers. A request that arrives while one runs waits for it to end and then starts (the newest wins; the UI
// never waits). Renders take the meshes as render::SceneMeshes in the settings' colour and opacity.
#include <memory>
#include <string>

#include "model/background_job.h"
#include "settings/state.h"
#include "vislab/render/scene_meshes.h"
#include "vislab/surface/label_surfaces.h"
#include "vislab/surface/mesh.h"

namespace vislab::app {

struct VolumeScene;

// What the Surface panel shows.
struct SurfaceStatus {
  bool working = false;  // a build runs
  std::string step;      // what it does now
  float ms = 0.0f;       // how long the last build took
  std::string error;     // the last failure (the meshes before it stay)
  std::string note;      // e.g. no surface at that value
  bool hasSurface = false, hasFile = false;
  surface::MeshStats surface, file;
  size_t labels = 0, labelTriangles = 0;  // the label surfaces shown
};

// The geometry of one build: the meshes, their numbers and what they were made from.
struct MeshBundle {
  std::shared_ptr<const surface::Mesh> surface, file;
  std::shared_ptr<const std::vector<surface::LabelSurface>> labels;
  std::shared_ptr<const volume::Volume> segmentation;  // the label volume the label surfaces come from
  // The labels shown on the volume's grid (volume::labelIndices; null unless a mask or the slicer asks for it) and
  // each index's label.
  std::shared_ptr<const volume::Volume> labelGrid;
  std::vector<volume::Label> gridLabels;
  volume::LabelTable labelTable;
  surface::MeshStats surfaceStats, fileStats;
  std::string surfaceKey, fileKey, labelsKey, gridKey;  // what each was made from ("" : none)
  std::string note;
  float ms = 0.0f;
  // The surface, the file, then the visible labels in their own look; null when none has a triangle. bareMeshes: the
  // surface and the file alone (the slicer's labels show instead of their surfaces); null when the same or empty.
  std::unique_ptr<render::SceneMeshes> meshes, bareMeshes;
};

class SurfaceModel {
 public:
  SurfaceModel() = default;
  ~SurfaceModel();
  SurfaceModel(const SurfaceModel&) = delete;
  SurfaceModel& operator=(const SurfaceModel&) = delete;

  // Once a frame: collects a finished build (waits for it when blocking) and starts one where the settings or the
  // volume shown (null: none) ask for other meshes than the last build's.
  void update(const RaycasterSettings& rs, const std::shared_ptr<const VolumeScene>& scene, bool blocking);
  // The meshes in the look of rs (its mesh colour and opacity), or null: shared, so that a render keeps its own. The
  // label surfaces are left out where the labels show over the slicer's plane (labelsOverSlice) instead.
  std::shared_ptr<const render::SceneMeshes> meshes(const RaycasterSettings& rs) const;
  unsigned revision() const { return revision_; }  // counts every new geometry (and mask)
  // The labels shown as a mask of the volume shown (render::Scene::keep) where rs asks for one (labelsMask), or null.
  std::shared_ptr<const volume::Volume> keep(const RaycasterSettings& rs) const;
  // The labels over the slicer's plane in rs's overlay (render::Scene::sliceLabels; labelsOverSlice), or null: it
  // holds the grid it points at.
  std::shared_ptr<const render::SliceLabels> sliceLabels(const RaycasterSettings& rs) const;
  SurfaceStatus status() const;
  // The label of the segmentation shown at world point p, as "label 3 (Left kidney)"; "" outside it or without one.
  std::string labelAt(glm::vec3 p) const;
  // Stops the build running at its next step (marching cubes, the file, the labels, the BVH); the settings are not
  // built again until they change.
  void cancel() { job_.cancel(); }
  // Writes the surface mesh (PLY, STL, OBJ or VTP by the extension): "" when written, else the error.
  std::string exportSurface(const std::string& path) const;

 private:
  void start(const RaycasterSettings& rs, const std::shared_ptr<const VolumeScene>& scene, const std::string& key);
  void collect();
  BackgroundJob<std::shared_ptr<const MeshBundle>> job_;
  std::string jobKey_, builtKey_, failedKey_;
  std::shared_ptr<const MeshBundle> built_;
  // built_'s meshes in the last look asked for (a cache: meshes() stays const)
  mutable std::shared_ptr<const render::SceneMeshes> looked_;
  mutable glm::vec4 look_{-1.0f};
  mutable bool lookedBare_ = false;
  unsigned revision_ = 0;
  std::string error_;
};

}  // namespace vislab::app
