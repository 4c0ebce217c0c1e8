#pragma once
// The visibility histogram (Correa and Ma, "Visibility histograms and visibility-driven transfer functions", TVCG
// 2011): per bin of the TF's value range, how much the samples of those values add to the picture, each sample's
// opacity times the transmittance in front of it (a_i prod_{j<i} (1 - a_j)), summed over the image's pixels. A bin
// whose TF is opaque but whose samples lie behind others shows as low: what the TF's opacity hides.
#include <string>
#include <vector>

#include "vislab/render/raycaster.h"
#include "vislab/render/volume_camera.h"

namespace vislab::render {

struct VisibilityHistogram {
  float lo = 0.0f, hi = 1.0f;  // the value range of the bins (the TF's)
  std::vector<double> bins;    // the visibility of each bin, summed over the pixels
  int pixels = 0;              // w x h: bins / pixels is the mean per pixel
  double total() const;        // the bins' sum: the image's accumulated opacity summed over its pixels
};

// The visibility histogram of the w x h render of scene with settings s through cam (its rays as renderImage's,
// jittered alike), over `bins` bins of [scene.tf.lo, scene.tf.hi]. The compositing modes alone (composite, the 2D
// TF, MIDA: their samples' opacities are what the picture accumulates); meshes composite in front of what lies
// behind them and add no bin. Throws vislab::Error for another mode or fewer than 1 bin.
VisibilityHistogram visibilityHistogram(const Scene& scene, const RenderSettings& s, const VolumeCamera& cam, int w,
                                        int h, int bins = 256);
// As JSON: {"lo", "hi", "pixels", "total", "bins": [...], "note"} (render --visibility-histogram, Python's).
std::string visibilityJson(const VisibilityHistogram& vh);

}  // namespace vislab::render
