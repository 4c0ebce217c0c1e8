// The headless GPU ray caster (gpu_session.h).
#include "cli/gpu_session.h"

#include <cstdlib>

#include "cli/render_scene.h"
#include "gl/gl.h"
#include "vislab/util/error.h"

namespace vislab::cli {

GpuSession::GpuSession(const char* what) : ctx_(what) {
  const char* root = std::getenv("VISLAB_ROOT");
  gpu_ = std::make_unique<app::GpuRaycaster>(root ? root : VISLAB_SOURCE_DIR);
  if (!gpu_->program().rebuild()) throw Error("shaders/raycast.frag", gpu_->program().error());
}

void uploadScene(GpuSession& g, const SceneData& d, unsigned revision) {
  app::GpuRaycaster& gpu = g.raycaster();
  gpu.setVolume(d.voxels(), d.gradients, d.scene.second, revision);
  gpu.setOcclusion(d.scene.occlusion, revision);
  gpu.setBricks(&d.bricks, revision);
  gpu.setMeshes(d.scene.meshes, revision);
  gpu.setLabels(d.scene.keep, d.scene.sliceLabels, revision);
}

render::Image renderOnGpu(GpuSession& g, const SceneData& d, const render::RenderSettings& s,
                          const render::VolumeCamera& cam, int w, int h, unsigned revision) {
  uploadScene(g, d, revision);
  app::GpuRaycaster& gpu = g.raycaster();
  gpu.render(s, cam, d.scene.tf, d.scene.tf2d, w, h);
  glFinish();  // the whole frame, not its queueing (timed by render --repeat)
  return gpu.readImage();
}

}  // namespace vislab::cli
