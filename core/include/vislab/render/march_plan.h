#pragma once
// Where rays may skip, decided once per render for the CPU ray caster, its ray packets and the GPU shader's
// variant: one decision, so the three back ends skip alike.
#include <string>

#include "vislab/render/settings.h"
#include "vislab/tf/transfer_function.h"

namespace vislab::render {

struct Scene;

// The skipping of one render (at most one of boundJump and brickSkip), and whether the CPU's packets run.
struct MarchPlan {
  bool boundJump = false;         // jump volume::boundJumpSamples at a time where the bound volume allows it
  bool brickSkip = false;         // else skip whole 8^3 bricks (MIP: by their maximum; composite: TF-transparent)
  bool mipPackets = false;        // CPU: MIP rays eight at a time (ray_packets.h)
  bool compositePackets = false;  // CPU: compositing rays eight at a time
  float transparentBelow = 0.0f;  // the TF's leading transparent run ends here (TfTable::transparentBelow)
};

// True for the modes whose skipping can use a bound volume (volume::skipBound): worth building one for.
bool usesBoundVolume(Mode m);
// The plan where `hasBound` says a bound volume of the volume's size exists and `hasBricks` a brick grid:
// MIP jumps by the bound, compositing too where the TF has a leading transparent run (else the bricks do
// better); both need trilinear samples and skipping on. The packets are left to planMarch.
MarchPlan planSkipping(const RenderSettings& s, const tf::TfTable& tf, bool hasBound, bool hasBricks);
// The CPU's plan for a scene (its bound volume and bricks), with the packets' eligibility.
MarchPlan planMarch(const Scene& sc, const RenderSettings& s);

// The GLSL names of the core's enums, "#define MODE_SLICER 0" ... (modeNames(), shadingNames(),
// interpolationNames()): shaders/lib/enums.glsl holds this text (tests/core/test_march_plan.cpp checks it).
std::string glslEnumConstants();
// The GPU variant's #defines (shaders/raycast.frag) for settings and a plan: MODE, SHADING, INTERPOLATION as
// the enums' values, and the optional terms (ILLUSTRATE, DEPTH_CUE, AMBIENT with `occlusion`, CORRECT_OPACITY,
// BOUND_SKIP or SKIP_BRICKS).
std::string gpuDefines(const RenderSettings& s, const MarchPlan& plan, bool occlusion);

}  // namespace vislab::render
