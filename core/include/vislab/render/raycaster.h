#pragma once
#include <atomic>
#include <vector>

#include "vislab/render/ambient_occlusion.h"
#include "vislab/render/settings.h"
#include "vislab/render/slice_labels.h"
#include "vislab/render/volume_camera.h"
#include "vislab/tf/transfer_function.h"
#include "vislab/tf/transfer_function_2d.h"
#include "vislab/volume/bound_grid.h"
#include "vislab/volume/compact_volume.h"
#include "vislab/volume/gradient.h"
#include "vislab/volume/volume.h"

namespace vislab::render {

class SceneMeshes;

// An RGBA float image, row 0 at the top.
struct Image {
  int width = 0, height = 0;
  std::vector<glm::vec4> pixels;  // width * height
  glm::vec4& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
  const glm::vec4& at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

// Min/max of the voxels each brick of 8^3 voxels can reach by interpolation (its voxels plus a
// one-voxel border), for empty-space skipping (VTK's CPU ray caster does the same).
struct BrickGrid {
  static constexpr int kSize = 8;
  glm::ivec3 bricks{0};
  std::vector<float> minV, maxV;  // per brick
  std::vector<uint8_t> empty;     // per brick, for the current TF: 1 = fully transparent
};
BrickGrid buildBricks(const volume::Volume& v);
// Marks bricks whose value range the TF maps to zero opacity everywhere (rebuilt when the TF changes).
void classifyBricks(BrickGrid& b, const tf::TfTable& tf);

// Everything a render needs besides settings and camera.
struct Scene {
  const volume::Volume* volume = nullptr;
  const volume::GradientVolume* gradients = nullptr;       // needed for shading, tf2d
  tf::TfTable tf;                                          // 1D TF over the volume's range
  tf::TransferFunction2D tf2d;                             // for Mode::Tf2d
  const BrickGrid* bricks = nullptr;                       // optional, for empty-space skipping
  const volume::SecondDerivativeVolume* second = nullptr;  // optional: the 2D TF's third axis
  const OcclusionVolume* occlusion = nullptr;              // optional: ambient occlusion (used when aoStrength > 0)
  const volume::BoundGrid* skipBound = nullptr;    // optional: volume::boundGrid, finer skipping (MIP, composite)
  const volume::CompactVolume* compact = nullptr;  // optional: the voxels in 16 bits (faster packets)
  const volume::CompactGradients* compactGradients = nullptr;  // optional: gradients in 16 bits (faster Phong packets)
  // Without `gradients`, shading differentiates the voxels where it samples (volume::VoxelGradients, in the
  // settings' scheme): the same normals with no gradient volume. For what reads gradients only to shade them
  // (render::SceneNeeds::gradientsFromVoxels); the 2D TF, the illustration terms and AO need the stored ones.
  bool gradientsFromVoxels = false;
  // Optional: meshes in the view (render/scene_meshes.h). Rays march the volume between the surfaces they meet and
  // composite each in depth order (an opaque one ends the ray); such rays take castRay's path, not the packets.
  const SceneMeshes* meshes = nullptr;
  // Optional: which voxels count (on the volume's grid, non-zero kept; volume::labelIndices, uint8 or uint16): samples
  // whose nearest voxel is 0 add nothing in every mode (compositing: no opacity; MIP, average: left out; iso: below
  // the value; slicer: the background). The packets step aside.
  const volume::Volume* keep = nullptr;
  // Optional: a segmentation's labels over the slicer's plane (render/slice_labels.h); other modes ignore it.
  const SliceLabels* sliceLabels = nullptr;
};

// Renders the scene into a w x h image with the CPU ray caster, tile-parallel (TBB). Returns false
// (and a partial image) when `cancel` became true mid-way.
bool renderImage(const Scene& scene, const RenderSettings& s, const VolumeCamera& cam, int w, int h, Image& out,
                 const std::atomic<bool>* cancel = nullptr);

// How MIP and average show a value: grey (v - lo) * scale, clamped to [0, 1], over [lo, the volume's maximum]. lo is
// the minimum, or 0 where the range spans 0 (CT numbers: air and fat below water stay black, as a MIP of a CT is
// read), so an all-negative volume or one in [1, 2] uses its whole range instead of going black or grey.
struct GreyMapping {
  float lo = 0.0f, scale = 1.0f;
};
GreyMapping greyMapping(float minValue, float maxValue);

// One ray, exposed for tests: the colour (premultiplied, alpha in .w) over the background.
glm::vec4 castRay(const Scene& scene, const RenderSettings& s, const Ray& ray, float jitter);

// The first hit along a ray, for probes and tests: in iso mode the (bisected) iso-surface, in the slicer its plane,
// otherwise where the accumulated opacity first exceeds 0.5. False when the ray hits nothing.
bool firstHit(const Scene& scene, const RenderSettings& s, const Ray& ray, float& t, float& value);

// Phong (ambient + diffuse + specular, white highlights) of base colour c with unit normal n, unit
// direction to the light l and to the eye v; material = (k_a, k_d, k_s, alpha). Two-sided: n is
// flipped to face the eye.
glm::vec3 shadePhong(glm::vec3 c, glm::vec3 n, glm::vec3 l, glm::vec3 v, glm::vec4 material);
// Blinn-Phong (Blinn 1977): as shadePhong with the half vector h = normalize(l + v) in place of the reflected
// light, spec = (N . H)^alpha (the course's ShaderToy lighting model). Two-sided.
glm::vec3 shadeBlinnPhong(glm::vec3 c, glm::vec3 n, glm::vec3 l, glm::vec3 v, glm::vec4 material);
// Gooch et al. 1998 cool-to-warm shading of base colour c with the settings' k_blue, k_yellow, alpha, beta:
// t = (1 + N . L) / 2, colour = t k_warm + (1 - t) k_cool, darkened by min(1, |N . V| / edge) when edge > 0.
// n is flipped to face the eye first (two-sided, as Phong).
glm::vec3 shadeGooch(glm::vec3 c, glm::vec3 n, glm::vec3 l, glm::vec3 v, const RenderSettings& s);
// Rheingans and Ebert 2001 volume illustration, per sample: the opacity factor of boundary enhancement
// k_gc + k_gs (g / gMax)^k_ge with k_gc = 1 (so k_gs = 0 leaves the opacity alone, and a zero gradient
// keeps factor 1), times silhouette enhancement k_sc + k_ss (1 - |N . V|)^k_se with k_sc = 1.
float illustrationOpacityFactor(const RenderSettings& s, float gradientMagnitude, float maxGradient, float nDotV);
// Depth cueing: c mixed towards the background by k_ds depth^k_de (depth in [0, 1] across the box).
glm::vec3 depthCue(const RenderSettings& s, glm::vec3 c, float depth);

// Opacity corrected for step s in voxels (reference step 1): 1 - (1 - a)^s.
float correctOpacity(float a, float step);
// The exponent of that correction for a step in smallest spacings of v: step x (smallest spacing / opacity unit
// distance), so a step of 1 is one smallest spacing of world distance; the step itself where no unit distance is set.
float opacityExponent(const RenderSettings& s, const volume::Volume& v, float step);

// 8-bit RGBA of an image (clamped), row 0 at the top.
std::vector<uint8_t> toRgba8(const Image& img);
// A colour channel in [0, 1] as a byte, as toRgba8 writes it: clamped, times 255, rounded to the nearest.
uint8_t channelByte(float x);

}  // namespace vislab::render
