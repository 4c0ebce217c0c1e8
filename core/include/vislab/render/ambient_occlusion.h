#pragma once
#include <atomic>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/render/settings.h"
#include "vislab/tf/transfer_function.h"
#include "vislab/tf/transfer_function_2d.h"
#include "vislab/volume/gradient.h"
#include "vislab/volume/second_derivative.h"
#include "vislab/volume/volume.h"

namespace vislab::render {

// Local ambient occlusion, in the spirit of Hernell et al. 2007 and the occlusion estimate of Kroes et al.
// (GPU Pro 6, 2015): the occlusion of a point is the opacity a short ray picks up, averaged over `samples`
// directions spread evenly over the sphere (a Fibonacci lattice):
//   occlusion(p) = 1/K sum_k A_k,   A_k = 1 - prod_{j=1..R} (1 - alpha(p + j d_k)),
// front to back in steps of one voxel up to the radius R, where alpha is the TF opacity of the voxels,
// interpolated trilinearly (classified at the voxels first: the documented approximation), and zero outside
// the volume. Where the volume has a gradient, only the directions of the hemisphere facing down the gradient
// (out of the material, towards lower values) count, so a flat surface is unoccluded and a crease or cavity
// dark; inside homogeneous regions (no gradient) the whole sphere counts. It is computed once per transfer
// function, radius and sample count on a coarser grid (one point every `stride` voxels, at most ~64 per
// axis) and interpolated trilinearly while rendering.
struct OcclusionVolume {
  glm::ivec3 dims{0};       // grid points per axis
  int stride = 1;           // voxels between grid points
  std::vector<float> data;  // occlusion in [0, 1], x fastest
  bool empty() const { return data.empty(); }
  float at(int x, int y, int z) const { return data[(static_cast<size_t>(z) * dims.y + y) * dims.x + x]; }
  // Trilinear at p in voxel coordinates (clamped to the grid).
  float sample(glm::vec3 p) const;
};

// n unit directions spread evenly over the sphere (golden-angle spiral).
std::vector<glm::vec3> sphereDirections(int n);

// The opacity of every voxel for an iso-surface: 1 at or above the iso value (the solid), else 0.
std::vector<float> voxelOpacityIso(const volume::Volume& v, float isoValue);
// The opacity of every voxel under the 1D TF, or under the 2D TF when tf2d is given (needs gradients;
// the second derivative is optional, for the third axis).
std::vector<float> voxelOpacity(const volume::Volume& v, const tf::TfTable& tf);
std::vector<float> voxelOpacity(const volume::Volume& v, const tf::TransferFunction2D& tf2d,
                                const volume::GradientVolume& g, const volume::SecondDerivativeVolume* second);

// The opacity the occlusion integrates for settings s: the iso-surface's solid in Mode::Iso, the 2D TF in
// Mode::Tf2d (needs g), otherwise the 1D TF.
std::vector<float> occlusionOpacity(const RenderSettings& s, const volume::Volume& v, const tf::TfTable& tf,
                                    const tf::TransferFunction2D& tf2d, const volume::GradientVolume* g,
                                    const volume::SecondDerivativeVolume* second);

// The occlusion grid over a volume of `dims` with per-voxel `opacity`. stride 0 picks one so that no axis
// has more than 128 points. `gradients` (optional, same dims) selects the hemisphere per point. Returns an
// empty volume when cancelled; progress (0..1) is stored when given.
OcclusionVolume computeOcclusion(glm::ivec3 dims, const std::vector<float>& opacity, float radius, int samples,
                                 int stride = 0, const volume::GradientVolume* gradients = nullptr,
                                 const std::atomic<bool>* cancel = nullptr, std::atomic<float>* progress = nullptr,
                                 const volume::Geometry& geometry = {});

}  // namespace vislab::render
