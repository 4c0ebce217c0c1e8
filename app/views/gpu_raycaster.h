#pragma once
#include <memory>
#include <vector>

#include "gl/framebuffer.h"
#include "gl/fullscreen_pass.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "views/mesh_layers.h"
#include "vislab/render/march_plan.h"
#include "vislab/render/ray_trace.h"
#include "vislab/render/raycaster.h"

namespace vislab::app {

// The GPU ray caster (shaders/raycast.frag): the volume and its gradients as 3D textures, the 1D TF as
// a 1D texture, the 2D TF widgets as uniforms; the same modes, settings and camera as the CPU core.
class GpuRaycaster {
 public:
  explicit GpuRaycaster(const std::string& shaderRoot);
  gl::Program& program() { return program_; }
  // Uploads a volume, its gradients and (optionally) the second derivative along them, packed with the
  // gradients as RGBA. Uploads again when the volume's address or `revision` changes (bump it when the
  // gradients are recomputed in place).
  // With boundSkip, MIP and compositing skip ahead by the bound per voxel (volume::voxelSkipBound of v): computed
  // and uploaded, packed with the values as an RG texture, the first time such a mode renders; without, by the
  // bricks alone. v must live as long as it is used.
  void setVolume(const volume::Volume& v, const volume::GradientVolume& g,
                 const volume::SecondDerivativeVolume* second = nullptr, unsigned revision = 0, bool boundSkip = true);
  // The empty-space-skipping bricks, classified for the TF being rendered (render::classifyBricks); null:
  // no skipping. Uploaded when `revision` changes.
  void setBricks(const render::BrickGrid* b, unsigned revision);
  // The ambient-occlusion grid (null: none; then aoStrength has no effect); uploaded when `revision` changes.
  void setOcclusion(const render::OcclusionVolume* o, unsigned revision);
  // A segmentation's labels on the volume's grid (volume::labelIndices, uint8 or uint16): `keep` as the voxels that
  // count (render::Scene::keep; null: all; the LABEL_MASK variant), `overlay` over the slicer's plane
  // (render::Scene::sliceLabels; null: none; LABEL_OVERLAY). Both name the same grid; its voxels are uploaded when
  // `revision` changes, the overlay's colours every call.
  void setLabels(const volume::Volume* keep, const render::SliceLabels* overlay, unsigned revision);
  // The meshes in the view (null: none), composited with the volume in depth order (MeshLayers); their geometry is
  // uploaded when `revision` changes.
  void setMeshes(const render::SceneMeshes* m, unsigned revision) { meshLayers_.setMeshes(m, revision); }
  // Renders into the internal framebuffer (w x h); false when the program is not valid.
  bool render(const render::RenderSettings& s, const render::VolumeCamera& cam, const tf::TfTable& tf,
              const tf::TransferFunction2D& tf2d, int w, int h);
  const gl::Framebuffer& target() const { return fbo_; }
  // Why the last render failed: the ray caster's or the mesh layers' build error.
  const std::string& error() const { return program_.valid() ? meshLayers_.error() : program_.error(); }
  // The last render as an image (row 0 at the top), for the CLI and the CPU/GPU comparison.
  render::Image readImage() const;
  // The ray of pixel px (row 0 at the top) of a w x h render through the shader's TRACE variant: its samples'
  // t, value, opacity and accumulation (the other fields stay 0), the stop and the pixel's colour, in every
  // mode. False when the variant does not build.
  bool trace(const render::RenderSettings& s, const render::VolumeCamera& cam, const tf::TfTable& tf,
             const tf::TransferFunction2D& tf2d, int w, int h, glm::ivec2 px, render::RayTrace& out);
  gl::Program& traceProgram() { return traceProgram_; }

 private:
  // Every uniform and texture a draw reads, for the render and for the trace variant.
  void setDrawUniforms(const gl::Program& P, const render::RenderSettings& s, const render::VolumeCamera& cam,
                       const tf::TfTable& tf, const tf::TransferFunction2D& tf2d, int w, int h, bool bound);
  gl::Program program_, traceProgram_;
  gl::Framebuffer traceFbo_{GL_RGBA32F};
  gl::Texture volumeTex_{GL_TEXTURE_3D}, gradientTex_{GL_TEXTURE_3D}, tfTex_{GL_TEXTURE_1D},
      occlusionTex_{GL_TEXTURE_3D}, brickTex_{GL_TEXTURE_3D}, boundTex_{GL_TEXTURE_3D}, keepTex_{GL_TEXTURE_3D};
  gl::Texture labelColorTex_{GL_TEXTURE_2D};
  bool hasKeep_ = false, hasOverlay_ = false;
  render::LabelOverlay overlay_ = render::LabelOverlay::None;
  float labelFill_ = 0.0f, labelScale_ = 255.0f;
  int labelCount_ = 0;
  unsigned keepRevision_ = ~0u;
  std::string variantDefines(const render::RenderSettings& s, const render::MarchPlan& plan) const;
  gl::Framebuffer fbo_;
  gl::FullscreenPass pass_;
  MeshLayers meshLayers_;
  const void* uploadedVolume_ = nullptr;
  const volume::Volume* volume_ = nullptr;  // what setVolume last named (for the lazy MIP texture)
  const void* boundUploaded_ = nullptr;     // the volume boundTex_ holds
  float voxelScale_ = 1.0f;                 // volumeTex_'s fetch times this is in data units (normalised textures)
  static float uploadVoxels(gl::Texture& tex, const volume::Volume& v);
  bool boundSkip_ = true;
  void uploadBoundTexture();
  unsigned revision_ = ~0u, occlusionRevision_ = ~0u;
  bool hasOcclusion_ = false, hasBricks_ = false;
  unsigned brickRevision_ = ~0u;
  glm::ivec3 brickCount_{1};
  glm::ivec3 dims_{0}, occlusionDims_{1};
  volume::Geometry geometry_;  // of the uploaded volume: world rays into index space
  int occlusionStride_ = 1;
  float minV_ = 0, maxV_ = 1, maxG_ = 1, maxSecond_ = 0;
};

}  // namespace vislab::app
