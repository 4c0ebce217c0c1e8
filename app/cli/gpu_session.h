#pragma once
// The GPU ray caster of the headless commands (render and animate --backend gpu, the Python module's backend="gpu"):
// a hidden OpenGL context and shaders/raycast.frag built in it, one place for both.
#include <memory>

#include "cli/hidden_context.h"
#include "views/gpu_raycaster.h"

namespace vislab::cli {

// The context first, then the ray caster whose programs live in it; shaders from $VISLAB_ROOT, else the source tree.
// vislab::Error(what, why) when there is no display or 3.3 core context, or shaders/raycast.frag does not build.
class GpuSession {
 public:
  explicit GpuSession(const char* what);
  app::GpuRaycaster& raycaster() { return *gpu_; }

 private:
  HiddenContext ctx_;
  std::unique_ptr<app::GpuRaycaster> gpu_;
};

// The scene d on the GPU: its volume, gradients, bricks and occlusion uploaded when revision changes (count it from
// 1, one more for each scene derived anew).
void uploadScene(GpuSession& g, const struct SceneData& d, unsigned revision);
// One picture of the scene d on the GPU (its volume, gradients, bricks and occlusion uploaded when revision changes:
// count it from 1, one more for each scene derived anew).
render::Image renderOnGpu(GpuSession& g, const struct SceneData& d, const render::RenderSettings& s,
                          const render::VolumeCamera& cam, int w, int h, unsigned revision);

}  // namespace vislab::cli
