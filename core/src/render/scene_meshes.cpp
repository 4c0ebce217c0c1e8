#include "vislab/render/scene_meshes.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "vislab/render/raycaster.h"
#include "vislab/surface/mesh_filters.h"
#include "vislab/util/error.h"

namespace vislab::render {

// Embree's device and scene, released in the reverse order.
struct SceneMeshes::Device {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Device() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {
// Uploads one mesh as an Embree triangle geometry (copied into Embree's padded buffers); its geometry ID is its
// index in the scene's list.
void attachMesh(RTCDevice device, RTCScene scene, const surface::Mesh& m, unsigned id) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
  auto* t = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.triangles.size()));
  if (!v || !t) {
    rtcReleaseGeometry(g);
    throw Error("mesh", "Embree could not allocate its buffers (" + std::to_string(m.triangles.size()) + " triangles)");
  }
  std::memcpy(v, m.vertices.data(), m.vertices.size() * sizeof(glm::vec3));
  std::memcpy(t, m.triangles.data(), m.triangles.size() * sizeof(m.triangles[0]));
  rtcCommitGeometry(g);
  rtcAttachGeometryByID(scene, g, id);
  rtcReleaseGeometry(g);
}

bool validTriangles(const surface::Mesh& m) {
  const size_t n = m.vertices.size();
  return std::all_of(m.triangles.begin(), m.triangles.end(),
                     [n](const auto& t) { return t[0] < n && t[1] < n && t[2] < n; });
}
}  // namespace

SceneMeshes::SceneMeshes(std::vector<SceneMesh> meshes) : meshes_(std::move(meshes)) {
  auto sh = std::make_shared<Shared>();
  sh->madeNormals.resize(meshes_.size());
  sh->lo = glm::vec3(1e30f), sh->hi = glm::vec3(-1e30f);
  for (size_t i = 0; i < meshes_.size(); ++i) {
    const surface::Mesh* m = meshes_[i].mesh;
    if (!m || m->empty()) continue;
    if (!validTriangles(*m)) throw Error("mesh " + std::to_string(i + 1), "a triangle names a vertex it does not have");
    for (const glm::vec3& p : m->vertices) sh->lo = glm::min(sh->lo, p), sh->hi = glm::max(sh->hi, p);
    sh->triangles += m->triangles.size();
    if (m->normals.size() != m->vertices.size()) {
      surface::Mesh copy;
      copy.vertices = m->vertices;
      copy.triangles = m->triangles;
      surface::faceWeightedNormals(copy);
      sh->madeNormals[i] = std::move(copy.normals);
    }
  }
  if (sh->triangles == 0) {
    sh->lo = sh->hi = glm::vec3(0.0f);
    shared_ = std::move(sh);
    return;
  }
  sh->separation = std::max(1e-6f, 1e-5f * glm::length(sh->hi - sh->lo));
  sh->device = std::make_shared<Device>();
  Device& d = *sh->device;
  d.device = rtcNewDevice(nullptr);
  if (!d.device) throw Error("mesh", "Embree could not start on this CPU");
  d.scene = rtcNewScene(d.device);
  rtcSetSceneFlags(d.scene, RTC_SCENE_FLAG_ROBUST);  // no ray slips through a shared edge
  for (size_t i = 0; i < meshes_.size(); ++i)
    if (meshes_[i].mesh && !meshes_[i].mesh->empty())
      attachMesh(d.device, d.scene, *meshes_[i].mesh, static_cast<unsigned>(i));
  rtcCommitScene(d.scene);
  if (rtcGetDeviceError(d.device) != RTC_ERROR_NONE) throw Error("mesh", "Embree could not build its BVH");
  shared_ = std::move(sh);
}

SceneMeshes::~SceneMeshes() = default;

SceneMeshes SceneMeshes::withLooks(std::span<const SceneMesh> looks) const {
  SceneMeshes out;
  out.shared_ = shared_;
  out.meshes_ = meshes_;
  for (size_t i = 0; i < looks.size() && i < out.meshes_.size(); ++i) {
    out.meshes_[i].color = looks[i].color;
    out.meshes_[i].opacity = looks[i].opacity;
  }
  return out;
}

const surface::MeshArray<glm::vec3>& SceneMeshes::normals(int i) const {
  const size_t k = static_cast<size_t>(i);
  return shared_->madeNormals[k].empty() ? meshes_[k].mesh->normals : shared_->madeNormals[k];
}

int SceneMeshes::layersNeeded() const {
  const bool translucent = std::any_of(meshes_.begin(), meshes_.end(), [](const SceneMesh& m) {
    return m.mesh && !m.mesh->empty() && m.opacity < 1.0f;
  });
  return translucent ? kMaxMeshLayers : 1;
}

int SceneMeshes::trace(const Ray& world, std::span<MeshHit> out) const {
  if (empty() || out.empty()) return 0;
  int n = 0;
  float from = world.tMin;
  while (n < static_cast<int>(out.size())) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = world.origin.x, rh.ray.org_y = world.origin.y, rh.ray.org_z = world.origin.z;
    rh.ray.dir_x = world.direction.x, rh.ray.dir_y = world.direction.y, rh.ray.dir_z = world.direction.z;
    rh.ray.tnear = std::max(0.0f, from);
    rh.ray.tfar = world.tMax;
    rh.ray.mask = ~0u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(shared_->device->scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;
    const int id = static_cast<int>(rh.hit.geomID);
    const auto& tri = mesh(id).triangles[rh.hit.primID];
    const auto& nv = normals(id);
    const float u = rh.hit.u, v = rh.hit.v;  // Embree's barycentrics: p = (1 - u - v) p0 + u p1 + v p2
    glm::vec3 nrm = (1.0f - u - v) * nv[tri[0]] + u * nv[tri[1]] + v * nv[tri[2]];
    const float len = glm::length(nrm);
    nrm = len > 1e-12f ? nrm / len : glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z) + 1e-30f);
    out[static_cast<size_t>(n++)] = {rh.ray.tfar, nrm, id};
    if (meshes_[static_cast<size_t>(id)].opacity >= 1.0f) break;  // nothing behind an opaque surface shows
    from = rh.ray.tfar + shared_->separation;
  }
  return n;
}

glm::vec4 shadeMeshHit(const SceneMesh& m, const MeshHit& hit, const RenderSettings& s, glm::vec3 direction) {
  const glm::vec3 view = -direction, l = s.lightAtEye ? view : -glm::normalize(s.lightDirection);
  glm::vec3 c;
  if (s.shading == Shading::Gooch)
    c = shadeGooch(m.color, hit.normal, l, view, s);
  else if (s.shading == Shading::BlinnPhong)
    c = shadeBlinnPhong(m.color, hit.normal, l, view, s.material);
  else
    c = shadePhong(m.color, hit.normal, l, view, s.material);
  const float a = std::clamp(m.opacity, 0.0f, 1.0f);
  return {c * a, a};
}

glm::vec4 volumeLayer(Mode m, glm::vec4 r, glm::vec3 bg) {
  if (m == Mode::Mip || m == Mode::Average) return {r.x, r.y, r.z, r.x};
  return {glm::vec3(r) - (1.0f - r.w) * bg, r.w};
}

}  // namespace vislab::render
