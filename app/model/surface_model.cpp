#include "model/surface_model.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "model/volume_pipeline.h"
#include "vislab/io/mesh_io.h"
#include "vislab/io/volume_io.h"
#include "vislab/surface/isosurface.h"
#include "vislab/util/error.h"

namespace vislab::app {

namespace {
std::string surfaceKeyOf(const RaycasterSettings& rs, const VolumeScene* scene) {
  if (!rs.surface || !scene) return "";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%p|%.9g|%d", static_cast<const void*>(scene), rs.surfaceValue, rs.surfaceSmooth);
  return buf;
}

// The label surfaces' key: what they are made from.
std::string labelsKeyOf(const RaycasterSettings& rs) {
  if (rs.labels.empty() || rs.labelsAs == LabelsAs::Mask) return "";
  return rs.labels + "|" + rs.labelTable + "|" + rs.labelsShown + "|" + std::to_string(rs.surfaceSmooth);
}

// The labels on the grid of the volume shown: only where a mask or the slicer's overlay asks for them.
std::string gridKeyOf(const RaycasterSettings& rs, const VolumeScene* scene) {
  if (!scene || (!labelsMask(rs) && !labelsOverSlice(rs))) return "";
  char grid[64];
  std::snprintf(grid, sizeof grid, "|%p", static_cast<const void*>(scene));
  return rs.labels + "|" + rs.labelTable + "|" + rs.labelsShown + grid;
}

void throwIfCancelled(const io::LoadProgress& p) {
  if (p.cancel) throw Error("surface", "cancelled");
}
// The label surfaces and the labels on the volume's grid of a build: each kept from the previous one where it did
// not change, the rest read at once.
void addLabels(MeshBundle& b, const MeshBundle* previous, const std::string& labels, const std::string& table,
               const std::string& shown, int smooth, const VolumeScene* scene, io::LoadProgress& p) {
  const bool keepSurfaces = previous && previous->labelsKey == b.labelsKey,
             keepGrid = previous && previous->gridKey == b.gridKey;
  if (keepSurfaces) b.labels = previous->labels;
  if (keepGrid) b.labelGrid = previous->labelGrid, b.gridLabels = previous->gridLabels;
  if (keepSurfaces && keepGrid) b.segmentation = previous->segmentation, b.labelTable = previous->labelTable;
  if (!labels.empty() && (!keepSurfaces || !keepGrid)) {
    p.step = "label surfaces";
    surface::IsosurfaceSettings is;
    is.smooth = smooth;
    is.cancel = &p.cancel;
    const bool grid = !b.gridKey.empty() && !keepGrid;
    auto sg = surface::readSegmentation(labels, table, shown, !b.labelsKey.empty() && !keepSurfaces,
                                        grid ? &scene->volume : nullptr, is);
    if (grid) b.labelGrid = std::make_shared<volume::Volume>(std::move(sg.onGrid)), b.gridLabels = sg.gridLabels;
    b.labelTable = std::move(sg.table);
    b.segmentation = std::make_shared<volume::Volume>(std::move(sg.labels));
    for (const int m : sg.missing)
      b.note += (b.note.empty() ? "" : "; ") + ("label " + std::to_string(m) + " is not there");
    if (!sg.gridNote.empty()) b.note += (b.note.empty() ? "" : "; ") + sg.gridNote;
    if (!keepSurfaces) b.labels = std::make_shared<std::vector<surface::LabelSurface>>(std::move(sg.surfaces));
  }
}
}  // namespace

SurfaceModel::~SurfaceModel() {
  job_.drop();
}

void SurfaceModel::update(const RaycasterSettings& rs, const std::shared_ptr<const VolumeScene>& scene, bool blocking) {
  const std::string key =
      surfaceKeyOf(rs, scene.get()) + "#" + rs.meshFile + "#" + labelsKeyOf(rs) + "#" + gridKeyOf(rs, scene.get());
  if (job_.running()) {
    if (!job_.done(blocking)) return;  // the newest request starts when this one ends
    collect();
  }
  if (key == builtKey_ || key == failedKey_ || (key == "###" && !built_)) return;
  start(rs, scene, key);
  if (blocking && job_.done(true)) collect();
}

void SurfaceModel::start(const RaycasterSettings& rs, const std::shared_ptr<const VolumeScene>& scene,
                         const std::string& key) {
  jobKey_ = key;
  const std::string surfaceKey = surfaceKeyOf(rs, scene.get());
  const std::string file = rs.meshFile, labelsKey = labelsKeyOf(rs), gridKey = gridKeyOf(rs, scene.get());
  const float value = rs.surfaceValue;
  const int smooth = rs.surfaceSmooth;
  job_.start([previous = built_, scene, surfaceKey, file, labelsKey, gridKey, value, smooth, labels = rs.labels,
              table = rs.labelTable, shown = rs.labelsShown](io::LoadProgress& p) {
    const auto t0 = std::chrono::steady_clock::now();
    auto b = std::make_shared<MeshBundle>();
    b->surfaceKey = surfaceKey, b->fileKey = file, b->labelsKey = labelsKey, b->gridKey = gridKey;
    if (previous && previous->surfaceKey == surfaceKey) {  // the part that did not change is kept
      b->surface = previous->surface, b->surfaceStats = previous->surfaceStats;
    } else if (!surfaceKey.empty()) {
      p.step = "marching cubes";  // Cancel stops it mid-way
      b->surface = std::make_shared<surface::Mesh>(
          surface::viewSurface(scene->volume, value, smooth, &p.cancel, &b->surfaceStats, &b->note));
    }
    throwIfCancelled(p);
    if (previous && previous->fileKey == file) {
      b->file = previous->file, b->fileStats = previous->fileStats;
    } else if (!file.empty()) {
      p.step = "reading the mesh";
      auto m = std::make_shared<surface::Mesh>(io::readMesh(file));
      b->fileStats = surface::measure(*m);
      b->file = std::move(m);
    }
    throwIfCancelled(p);
    addLabels(*b, previous.get(), labels, table, shown, smooth, scene.get(), p);
    throwIfCancelled(p);
    p.step = "building the BVH";
    // Slots 0 and 1 always (the surface, the file: SceneMeshes passes over empty ones), so withLooks recolours them.
    std::vector<render::SceneMesh> list = {{b->surface.get()}, {b->file.get()}};
    size_t triangles = 0;
    if (b->labels)
      for (const auto& ls : *b->labels)
        if (ls.label.visible) {
          list.push_back({&ls.mesh, ls.label.color, ls.label.opacity});
          triangles += ls.mesh.triangles.size();
        }
    const size_t bare = (b->surface ? b->surface->triangles.size() : 0) + (b->file ? b->file->triangles.size() : 0);
    if (list.size() > 2 && bare > 0)  // the surface and the file alone, for the slicer while its labels show
      b->bareMeshes =
          std::make_unique<render::SceneMeshes>(std::vector<render::SceneMesh>(list.begin(), list.begin() + 2));
    if (triangles + bare > 0) b->meshes = std::make_unique<render::SceneMeshes>(std::move(list));
    b->ms = std::chrono::duration<float, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return std::shared_ptr<const MeshBundle>(std::move(b));
  });
}

void SurfaceModel::collect() {
  try {
    built_ = job_.take();
    builtKey_ = jobKey_;
    failedKey_.clear();
    error_.clear();
    looked_.reset();
    ++revision_;
  } catch (const std::exception& e) {
    failedKey_ = jobKey_;  // not tried again until a setting changes
    error_ = std::string("error: ") + e.what();
  }
}

std::shared_ptr<const render::SceneMeshes> SurfaceModel::meshes(const RaycasterSettings& rs) const {
  if (!built_) return nullptr;
  const bool labelled = built_->meshes && built_->meshes->meshes().size() > 2;
  const bool bare = labelled && labelsOverSlice(rs);
  const render::SceneMeshes* from = bare ? built_->bareMeshes.get() : built_->meshes.get();
  if (!from) return nullptr;
  const render::RenderSettings& s = rs.render;
  const glm::vec4 look(s.meshColor, s.meshOpacity);
  if (looked_ && look == look_ && bare == lookedBare_) return looked_;
  const std::vector<render::SceneMesh> looks(2, {nullptr, s.meshColor, s.meshOpacity});  // the labels keep theirs
  struct Looked {  // the recoloured copy and the bundle whose meshes it points at
    std::shared_ptr<const MeshBundle> bundle;
    render::SceneMeshes meshes;
  };
  auto l = std::make_shared<Looked>(Looked{built_, from->withLooks(looks)});
  looked_ = std::shared_ptr<const render::SceneMeshes>(l, &l->meshes);
  look_ = look;
  lookedBare_ = bare;
  return looked_;
}

std::shared_ptr<const volume::Volume> SurfaceModel::keep(const RaycasterSettings& rs) const {
  return built_ && labelsMask(rs) ? built_->labelGrid : nullptr;
}

std::shared_ptr<const render::SliceLabels> SurfaceModel::sliceLabels(const RaycasterSettings& rs) const {
  if (!built_ || !built_->labelGrid || !labelsOverSlice(rs)) return nullptr;
  struct Held {  // the overlay and the grid it points at
    std::shared_ptr<const volume::Volume> grid;
    render::SliceLabels overlay;
  };
  auto h = std::make_shared<Held>();
  h->grid = built_->labelGrid;
  h->overlay = {h->grid.get(), render::labelColors(built_->gridLabels), rs.labelOverlay, rs.labelFill};
  return std::shared_ptr<const render::SliceLabels>(h, &h->overlay);
}

SurfaceStatus SurfaceModel::status() const {
  SurfaceStatus st;
  st.working = job_.running();
  if (const io::LoadProgress* p = job_.progress()) st.step = p->step.load();
  st.error = error_;
  if (built_) {
    st.ms = built_->ms;
    st.note = built_->note;
    st.hasSurface = built_->surface && !built_->surface->empty();
    st.hasFile = built_->file && !built_->file->empty();
    st.surface = built_->surfaceStats;
    st.file = built_->fileStats;
    if (built_->labels)
      for (const auto& ls : *built_->labels)
        if (ls.label.visible) ++st.labels, st.labelTriangles += ls.mesh.triangles.size();
  }
  return st;
}

std::string SurfaceModel::labelAt(glm::vec3 p) const {
  if (!built_ || !built_->segmentation) return "";
  const volume::Volume& seg = *built_->segmentation;
  const glm::ivec3 i = glm::ivec3(glm::round(seg.geometry.toIndex(glm::dvec3(p))));  // the nearest voxel
  if (glm::any(glm::lessThan(i, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(i, seg.dims))) return "";
  const int value = static_cast<int>(seg.at(i.x, i.y, i.z));
  if (value == 0) return "no label";
  const volume::Label* l = built_->labelTable.find(value);
  return "label " + std::to_string(value) + (l && !l->name.empty() ? " (" + l->name + ")" : "");
}

std::string SurfaceModel::exportSurface(const std::string& path) const {
  if (!built_ || !built_->surface || built_->surface->empty()) return "error: export: there is no surface to write";
  try {
    io::writeMesh(path, *built_->surface);
    return "";
  } catch (const std::exception& e) {
    return std::string("error: ") + e.what();
  }
}

}  // namespace vislab::app
