#pragma once
// The GPU ray caster from Python (backend="gpu"): a hidden OpenGL 3.3 context per render, where a display is.
#include "cli/render_scene.h"
#include "vislab/render/raycaster.h"

namespace vislab::python {

// Renders the scene d (derived with rs.gpu set) on the GPU; vislab::Error where there is no display, no 3.3 core
// context or the shader does not build. Runs on the calling thread (its context is current there).
render::Image renderOnGpu(const cli::SceneData& d, const render::RenderSettings& s, const render::VolumeCamera& cam,
                          int w, int h);

}  // namespace vislab::python
