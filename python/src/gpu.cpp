// backend="gpu": shaders/raycast.frag in a hidden OpenGL context, as `vislab render --backend gpu` (gpu.h).
#include "gpu.h"

#include <cstdlib>

#include "cli/hidden_context.h"
#include "gl/gl.h"
#include "views/gpu_raycaster.h"
#include "vislab/util/error.h"

namespace vislab::python {

render::Image renderOnGpu(const cli::SceneData& d, const render::RenderSettings& s, const render::VolumeCamera& cam,
                          int w, int h) {
  cli::HiddenContext ctx("backend gpu");
  const char* root = std::getenv("VISLAB_ROOT");
  app::GpuRaycaster gpu(root ? root : VISLAB_SOURCE_DIR);
  if (!gpu.program().rebuild()) throw Error("shaders/raycast.frag", gpu.program().error());
  gpu.setVolume(d.voxels(), d.gradients, d.scene.second, 0);
  gpu.setOcclusion(d.scene.occlusion, 1);
  gpu.setBricks(&d.bricks, 1);
  gpu.render(s, cam, d.scene.tf, d.scene.tf2d, w, h);
  glFinish();
  return gpu.readImage();
}

}  // namespace vislab::python
