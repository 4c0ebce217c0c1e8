#pragma once
#include <vector>

#include "vislab/util/default_init_allocator.h"
#include "vislab/util/fields.h"
#include "vislab/volume/volume.h"

namespace vislab::volume {

// Finite-difference scheme of a gradient volume.
enum class GradientScheme { Central, Intermediate };  // (f(x+1) - f(x-1)) / 2, or f(x+1) - f(x)
// The names ("central", "intermediate") and panel labels of GradientScheme, in its order.
const fields::EnumNames& gradientSchemeNames();

// The gradient of every voxel, computed once (in parallel) and interpolated like the samples.
struct GradientVolume {
  glm::ivec3 dims{0};                                                  // same as the volume's
  std::vector<glm::vec3, util::DefaultInitAllocator<glm::vec3>> data;  // one per voxel, x fastest (resize: unset)
  float maxMagnitude = 0.0f;                                           // largest |gradient|
  GradientScheme scheme = GradientScheme::Central;

  const glm::vec3& at(int x, int y, int z) const { return data[(static_cast<size_t>(z) * dims.y + y) * dims.x + x]; }
  bool empty() const { return data.empty(); }
};

// The gradients of a volume's voxels, differentiated where they are asked for instead of stored (a gradient volume
// takes 12 bytes per voxel): at(x, y, z) is computeGradients' value at a voxel, sample(p) sampleGradient's at p,
// the same operations in the same order, so the same floats.
class VoxelGradients {
 public:
  VoxelGradients(const Volume& v, GradientScheme scheme);
  glm::vec3 at(int x, int y, int z) const;
  glm::vec3 sample(glm::vec3 p) const;
  GradientScheme scheme() const { return scheme_; }
  // Index differences to world gradients: the direction with its columns divided by the spacing (A^-T for the
  // affine's A = R S); world() is false for the identity geometry, which leaves them alone.
  const glm::mat3& toWorld() const { return toWorld_; }
  bool world() const { return world_; }

 private:
  const Volume* v_;
  GradientScheme scheme_;
  bool world_;
  glm::mat3 toWorld_;
};

// Gradients per voxel in world units and axes (index differences / spacing, turned by the direction; the
// identity geometry: index differences); at the border the missing neighbour is the edge voxel (one-sided).
GradientVolume computeGradients(const Volume& v, GradientScheme scheme = GradientScheme::Central);
// Trilinear interpolation of the gradient at p (voxel coordinates); zero outside the box.
glm::vec3 sampleGradient(const GradientVolume& g, glm::vec3 p);

}  // namespace vislab::volume
