#pragma once
// The meshes of the volume view on the GPU: uploaded once per scene, then peeled into up to
// render::kMaxMeshLayers layers per frame (Everitt 2001, depth peeling): layer k is the nearest surface beyond
// layer k - 1 by more than the scene's separation, as render::SceneMeshes::trace finds them on the CPU. Each layer
// holds the distance along the pixel's ray and the lit, premultiplied colour, for raycast.frag's MESH_LAYERS.
#include <string>
#include <vector>

#include "gl/program.h"
#include "vislab/render/scene_meshes.h"

namespace vislab::app {

class MeshLayers {
 public:
  explicit MeshLayers(const std::string& shaderRoot);
  ~MeshLayers();
  MeshLayers(const MeshLayers&) = delete;
  MeshLayers& operator=(const MeshLayers&) = delete;

  // The meshes to draw (null or empty: none); their geometry is uploaded when `revision` changes (a recoloured copy,
  // SceneMeshes::withLooks, keeps it). m must live as long as it is drawn.
  void setMeshes(const render::SceneMeshes* m, unsigned revision);
  // How many layers a render peels: 0 without meshes, else SceneMeshes::layersNeeded.
  int layers() const;
  // Peels layers() layers at w x h for the camera; false when the program is not valid (error() says why).
  bool peel(const render::RenderSettings& s, const render::VolumeCamera& cam, int w, int h);
  // Binds layer k's depth and colour textures to the units given.
  void bind(int k, int depthUnit, int colorUnit) const;
  const std::string& error() const { return program_.error(); }
  gl::Program& program() { return program_; }  // for the shader watcher's hot reload

 private:
  struct Buffers {
    unsigned vao = 0, vbo = 0, ebo = 0;
    int indices = 0;
  };
  void release();
  void resize(int w, int h);
  gl::Program program_;
  const render::SceneMeshes* meshes_ = nullptr;
  unsigned revision_ = ~0u;
  std::vector<Buffers> buffers_;  // per mesh of meshes_
  unsigned fbo_ = 0, depthBuffer_ = 0;
  unsigned depthTex_[render::kMaxMeshLayers] = {}, colorTex_[render::kMaxMeshLayers] = {};
  int w_ = 0, h_ = 0;
  bool built_ = false;
};

}  // namespace vislab::app
