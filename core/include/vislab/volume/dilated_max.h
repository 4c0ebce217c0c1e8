#pragma once
#include "vislab/volume/volume.h"

namespace vislab::volume {

// Grey-value dilation: every voxel becomes the largest voxel of the (2 radius + 1)^3 cube around it (clipped
// to the volume). Separable (one pass per axis) with the van Herk / Gil-Werman running maximum, three
// comparisons per voxel and pass whatever the radius. The GPU MIP skips ahead where this bounds what the
// next samples can reach (see shaders/raycast.frag). radius < 1 returns a copy.
Volume dilatedMax(const Volume& v, int radius);

// The GPU MIP's jump: where the bound at a sample is no larger than the running maximum, the samples of the
// next kBoundSkipVoxels voxels cannot raise it and are skipped. A trilinear sample within that distance reads
// voxels up to kBoundSkipVoxels + 1 away, and the bound itself is filtered from corners up to 1 voxel away:
// the bound volume is dilatedMax(v, kBoundSkipVoxels + 2).
constexpr int kBoundSkipVoxels = 4;
// Compositing: after a bound read that found something within reach (a noisy run of transparent values, say), the
// next kBoundRecheckSamples samples that would read it do not. The picture is the same either way: a jump passes
// over transparent samples only, and the samples it would have passed are taken and add nothing. Each read saved is
// a gather: in the stent CT's noise they were a quarter of an unshaded frame (128 against 16, 32, 64 and a wait that
// doubled from 1: the fastest there, and no slower on the MRI head or a 512^3 CT).
constexpr int kBoundRecheckSamples = 128;
inline Volume skipBound(const Volume& v) {
  return dilatedMax(v, kBoundSkipVoxels + 2);
}
// Samples from one to the next that may be taken after a jump at this step: the kBoundSkipVoxels voxels hold
// floor(kBoundSkipVoxels / step) skipped samples.
inline int boundJumpSamples(float step) {
  return static_cast<int>(kBoundSkipVoxels / step) + 1;
}

}  // namespace vislab::volume
