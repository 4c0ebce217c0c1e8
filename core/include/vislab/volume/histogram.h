#pragma once
#include <vector>

#include "vislab/volume/gradient.h"
#include "vislab/volume/second_derivative.h"
#include "vislab/volume/volume.h"

namespace vislab::volume {

// Counts of voxel values in equal bins over [lo, hi].
struct Histogram1D {
  float lo = 0.0f, hi = 1.0f;  // value range covered
  std::vector<double> counts;  // one per bin
};
Histogram1D histogram1D(const Volume& v, int bins = 256);
// Adds src's counts into dst's bins (dst.lo, dst.hi and its bin count as they are): each source bin's count goes to
// the bin that holds its centre, so a fine source (4096 bins) lands within its own bin width of where its values lie.
void addRebinned(const Histogram1D& src, Histogram1D& dst);

// Counts over value (x, bins over [v.min, v.max]) and gradient magnitude (y, bins over [0, maxMagnitude]).
struct Histogram2D {
  int binsX = 0, binsY = 0;  // value bins, gradient bins
  float valueLo = 0.0f, valueHi = 1.0f, gradientHi = 1.0f;
  std::vector<double> counts;  // binsX * binsY, x fastest
};
Histogram2D histogram2D(const Volume& v, const GradientVolume& g, int binsX = 256, int binsY = 128);

// The third projection of the multi-dimensional TF (Kniss et al. 2002): value (x, over [v.min, v.max]) x
// second directional derivative (y, bins over [-d.maxAbs, d.maxAbs]; gradientHi holds d.maxAbs).
Histogram2D histogramValueSecond(const Volume& v, const SecondDerivativeVolume& d, int binsX = 256, int binsY = 128);

// log(1 + count) scaled to [0, 1] by the largest bin, for display.
std::vector<float> logNormalized(const std::vector<double>& counts);

}  // namespace vislab::volume
