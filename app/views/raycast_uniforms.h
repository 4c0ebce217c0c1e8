#pragma once
// The uniforms every volume-view shader reads the same way: the render table's rows and the camera (the ray caster,
// and the mesh layers it composites).
#include "gl/program.h"
#include "vislab/render/settings.h"
#include "vislab/render/volume_camera.h"
#include "vislab/volume/geometry.h"

namespace vislab::app {

// Every kGpu row of the render table as the uniform of its name (bools and enums as int); a program skips the names
// it does not declare.
void setFieldUniforms(const gl::Program& P, const render::RenderSettings& s);
// The camera as the shaders' pixelRay reads it (VolumeCamera::ray), and the volume's geometry as raycast.frag's
// marchRay does.
void setCameraUniforms(const gl::Program& P, const render::VolumeCamera& cam, const volume::Geometry& g, int w, int h);

}  // namespace vislab::app
