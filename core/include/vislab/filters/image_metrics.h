#pragma once
// How far apart two pictures are, in the numbers image comparisons quote: the largest and the mean absolute
// difference per channel, PSNR, SSIM and the share of pixels that differ visibly. Used by `vislab compare`
// and the Compare panel; held against scikit-image in tests/core/test_image_metrics.cpp.
#include <array>
#include <cstdint>
#include <vector>

namespace vislab::filters {

// An 8-bit RGB(A) picture as the metrics read it: rows from the top, 4 bytes a pixel (alpha ignored).
struct Rgba8View {
  int width = 0, height = 0;
  const uint8_t* rgba = nullptr;
};

struct ImageDifference {
  std::array<double, 3> max{};   // largest |a - b| per channel, in 0..1 units
  std::array<double, 3> mean{};  // mean |a - b| per channel
  double psnr = 0.0;             // 10 log10(1 / MSE) over R, G and B, dB; +infinity when the pictures are equal
  double ssim = 1.0;             // of the luminance, see structuralSimilarity
  double over1of255 = 0.0;       // share of pixels with a channel differing by more than 1/255
};

// Mean SSIM (Wang, Bovik, Sheikh and Simoncelli 2004) of two grey images in 0..1, as scikit-image's
// structural_similarity computes it by default: 7 x 7 uniform windows, K1 0.01, K2 0.03, data range 1, the
// sample covariance (49 / 48), averaged over the pixels at least 3 from every border. Images smaller than
// 7 x 7 give 1 when equal and 0 otherwise.
double structuralSimilarity(const std::vector<double>& a, const std::vector<double>& b, int width, int height);

// Luminance 0.299 R + 0.587 G + 0.114 B of each pixel, in 0..1.
std::vector<double> luminance(const Rgba8View& img);

// The numbers above for two pictures of the same size (throws vislab::Error("images", ...) otherwise).
ImageDifference compareImages(const Rgba8View& a, const Rgba8View& b);

// |a - b| x gain per channel, clamped, as an opaque RGBA8 picture: black where the two agree.
std::vector<uint8_t> differenceImage(const Rgba8View& a, const Rgba8View& b, float gain);

}  // namespace vislab::filters
