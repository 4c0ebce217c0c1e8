#pragma once
// MIP and compositing rays in packets of eight (AVX2), private to the CPU ray caster (raycaster.cpp).
#include <glm/glm.hpp>

#include "vislab/render/raycaster.h"

namespace vislab::render::detail {

// Rays per call of the cast functions: packets of eight, marched together.
constexpr int kPacketRays = 16;

// The settings any packet render needs, whatever the scene and processor: trilinear samples, skipping, and every
// row the packets do not implement at its default (packetsAllowSettings).
bool packetsTakeSettings(const RenderSettings& s);

// True when castMipPackets can render these settings: MIP, trilinear, skipping with a bound volume
// (Scene::skipBound), a processor with AVX2, and fewer than 2^31 voxels (32-bit gather indices).
bool mipPacketApplies(const Scene& sc, const RenderSettings& s);

// kPacketRays rays' colours (packets of eight, marched together), the same as castRay's bound-skipping MIP
// gives each of them (the same arithmetic lane by lane): per lane its own t, position and running maximum;
// the bound and the corners come from gathers.
void castMipPackets(const Scene& sc, const RenderSettings& s, const Ray* rays, const float* jitter, glm::vec4* out);

// The same for compositing with the bound jump (castRay's path when the TF has a leading transparent run),
// unshaded or Phong-shaded, without the extensions' terms. Unshaded at step 1 the colours equal castRay's; with
// Phong, or at other steps, they agree within about 1e-5 (the highlight's power and the step's opacity
// correction use exp2(y log2 x), approximated: approx_math.h).
bool compositePacketApplies(const Scene& sc, const RenderSettings& s);
// rays are march rays (marchRay), views their world directions (Phong's view).
void castCompositePackets(const Scene& sc, const RenderSettings& s, const Ray* rays, const glm::vec3* views,
                          const float* jitter, glm::vec4* out);

// x[i]^alpha for eight values x > 0, as the Phong packets compute it (for tests: std::pow without AVX2).
void powApprox8(const float* x, float alpha, float* out);

}  // namespace vislab::render::detail
