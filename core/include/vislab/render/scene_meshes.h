#pragma once
// Triangle meshes inside the volume view (an iso-surface, a mesh file, one mesh per label): what a pixel's ray
// meets of them, nearest first, and how a hit is lit. The ray casters march the volume between the hits and
// composite each hit in depth order with it, so an opaque mesh stops the rays and a translucent one sits between
// the volume's samples; the GPU finds the same layers by depth peeling (app/views/mesh_layers.cpp).
#include <memory>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/render/render_modes.h"
#include "vislab/render/settings.h"
#include "vislab/render/volume_camera.h"
#include "vislab/surface/mesh.h"

namespace vislab::render {

// A mesh placed in the view, in world coordinates; it must outlive the SceneMeshes made of it.
struct SceneMesh {
  const surface::Mesh* mesh = nullptr;
  glm::vec3 color{0.92f, 0.86f, 0.76f};
  float opacity = 1.0f;
};

// The most mesh surfaces a ray composites (the GPU peels as many layers): behind the fourth, nothing is drawn.
constexpr int kMaxMeshLayers = 4;

// One surface a ray meets: its distance along the (unit) world ray, the unit normal there (the vertex normals
// interpolated), and which mesh.
struct MeshHit {
  float t = 0.0f;
  glm::vec3 normal{0.0f};
  int mesh = 0;
};

// The meshes of a scene, ready to intersect (Intel's Embree, Debian's libembree-dev: a BVH over every triangle).
// Meshes without normals get area-weighted vertex normals here. Copies share the BVH (withLooks recolours without
// building it again). Throws vislab::Error when Embree cannot start.
class SceneMeshes {
 public:
  explicit SceneMeshes(std::vector<SceneMesh> meshes);
  ~SceneMeshes();
  // The same geometry with other colours and opacities (looks[i] for mesh i; meshes beyond keep theirs).
  SceneMeshes withLooks(std::span<const SceneMesh> looks) const;

  bool empty() const { return !shared_ || shared_->triangles == 0; }
  std::span<const SceneMesh> meshes() const { return meshes_; }
  const surface::Mesh& mesh(int i) const { return *meshes_[static_cast<size_t>(i)].mesh; }
  // The normals a mesh is lit with: its own, or the ones made here.
  const surface::MeshArray<glm::vec3>& normals(int i) const;
  glm::vec3 lo() const { return shared_->lo; }  // the bounding box of every vertex
  glm::vec3 hi() const { return shared_->hi; }
  // Two surfaces closer than this along a ray count as one (the diagonal of the box x 1e-5): the GPU's depth
  // peeling and the CPU's layers skip alike past a hit.
  float separation() const { return shared_->separation; }
  // The layers a ray draws: every opaque mesh ends the list, so an all-opaque scene needs one.
  int layersNeeded() const;
  // The surfaces the ray meets in [tMin, tMax], nearest first, each beyond the previous by separation(); at most
  // out.size(). Thread-safe.
  int trace(const Ray& world, std::span<MeshHit> out) const;

 private:
  struct Device;
  struct Shared {
    std::shared_ptr<Device> device;
    std::vector<surface::MeshArray<glm::vec3>> madeNormals;  // per mesh; empty where the mesh has its own
    size_t triangles = 0;
    glm::vec3 lo{0.0f}, hi{0.0f};
    float separation = 1e-6f;
  };
  SceneMeshes() = default;
  std::shared_ptr<const Shared> shared_;
  std::vector<SceneMesh> meshes_;
};

// The premultiplied colour and opacity of a hit: the mesh's colour lit by the settings' model (Phong where the
// volume is unlit: a surface needs light to be read), two-sided, the light as the volume's; seen along `direction`.
glm::vec4 shadeMeshHit(const SceneMesh& m, const MeshHit& hit, const RenderSettings& s, glm::vec3 direction);

// What the volume part of a ray adds in front of a mesh: castRay returns C + (1 - A) background and A; MIP and
// average return an opaque grey g, taken as colour g with opacity g (where the projection is dark, the mesh shows).
glm::vec4 volumeLayer(Mode m, glm::vec4 castColor, glm::vec3 background);

}  // namespace vislab::render
