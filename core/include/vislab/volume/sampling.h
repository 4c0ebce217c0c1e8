#pragma once
#include <string_view>

#include "vislab/util/fields.h"
#include "vislab/volume/volume.h"

namespace vislab::volume {

// Reconstruction filter of a sample between voxels.
enum class Interpolation { Nearest, Linear, Cubic };
// "nearest", "linear", "cubic"; throws vislab::Error for anything else.
Interpolation interpolationFromName(std::string_view name);
const char* interpolationName(Interpolation i);
// The names ("nearest", "linear", "cubic") and panel labels of Interpolation, in its order.
const fields::EnumNames& interpolationNames();

// Nearest voxel (rounded coordinates); 0 outside the box [0, dims - 1].
float sampleNearest(const Volume& v, glm::vec3 p);
// Trilinear, built as the course does: bilinear in XY at floor(z) and floor(z) + 1, then linear in z.
// 0 outside the box.
float sampleTrilinear(const Volume& v, glm::vec3 p);
// Tricubic Catmull-Rom (interpolating: reproduces voxel values, C1 smooth); neighbours beyond the
// border are clamped to the edge voxel. 0 outside the box.
float sampleTricubic(const Volume& v, glm::vec3 p);
// One of the above.
float sample(const Volume& v, glm::vec3 p, Interpolation i);
// Samples n points (xyz interleaved) into out, in parallel. Same values as sample(); for scattered
// points the trilinear path prefetches the voxels of points a few iterations ahead, since random
// access into a large volume is bound by memory latency.
void sampleMany(const Volume& v, const float* xyz, size_t n, Interpolation i, float* out);

}  // namespace vislab::volume
