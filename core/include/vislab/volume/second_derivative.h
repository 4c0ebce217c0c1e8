#pragma once
#include <vector>

#include "vislab/volume/gradient.h"

namespace vislab::volume {

// The second directional derivative along the gradient, f'' = (g^T H g) / |g|^2 per voxel: the third
// axis of Kniss et al. 2002's multi-dimensional transfer functions: across a boundary f'' > 0 on its low
// side, 0 at its centre (the steepest point) and < 0 on its high side.
struct SecondDerivativeVolume {
  glm::ivec3 dims{0};       // same as the volume's
  std::vector<float> data;  // one value per voxel, x fastest
  float maxAbs = 0.0f;      // the axis' scale, [-maxAbs, maxAbs]: the 99th percentile of the non-zero |f''|

  float at(int x, int y, int z) const { return data[(static_cast<size_t>(z) * dims.y + y) * dims.x + x]; }
  bool empty() const { return data.empty(); }
};

// The Hessian columns are central differences of the gradient volume (the neighbour at the border is the
// edge voxel itself, as for the gradients); f'' = 0 where |g| < 1e-6 (no direction to differentiate along). The
// gradients are world gradients (computeGradients) of a volume placed by `geo`: the differences along index axes
// become world derivatives by the chain rule, H g = sum_k dg/di_k (S^-1 R^T g)_k.
SecondDerivativeVolume computeSecondDerivative(const GradientVolume& g, const Geometry& geo = {});
// Trilinear interpolation at p (voxel coordinates, clamped to the box).
float sampleSecondDerivative(const SecondDerivativeVolume& d, glm::vec3 p);

}  // namespace vislab::volume
