#include "vislab/filters/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "vislab/util/error.h"

namespace vislab::filters {

namespace {
constexpr int kWindow = 7;  // scikit-image's default win_size

// Sums of v over every kWindow x kWindow window, at the windows' centres (pad..w-pad-1, pad..h-pad-1), by
// running sums along rows and then columns. Out: (w - 6) x (h - 6) values, row-major.
std::vector<double> windowSums(const std::vector<double>& v, int w, int h) {
  const int ow = w - kWindow + 1, oh = h - kWindow + 1;
  std::vector<double> rows(static_cast<size_t>(ow) * h), out(static_cast<size_t>(ow) * oh);
  for (int y = 0; y < h; ++y) {
    const double* r = &v[static_cast<size_t>(y) * w];
    double s = 0.0;
    for (int x = 0; x < kWindow; ++x) s += r[x];
    for (int x = 0; x < ow; ++x) {
      rows[static_cast<size_t>(y) * ow + x] = s;
      if (x + kWindow < w) s += r[x + kWindow] - r[x];
    }
  }
  for (int x = 0; x < ow; ++x) {
    double s = 0.0;
    for (int y = 0; y < kWindow; ++y) s += rows[static_cast<size_t>(y) * ow + x];
    for (int y = 0; y < oh; ++y) {
      out[static_cast<size_t>(y) * ow + x] = s;
      if (y + kWindow < h) s += rows[static_cast<size_t>(y + kWindow) * ow + x] - rows[static_cast<size_t>(y) * ow + x];
    }
  }
  return out;
}

void requireSameSize(const Rgba8View& a, const Rgba8View& b) {
  if (a.width != b.width || a.height != b.height)
    throw Error("images", "sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " +
                              std::to_string(b.width) + "x" + std::to_string(b.height));
}
}  // namespace

double structuralSimilarity(const std::vector<double>& a, const std::vector<double>& b, int width, int height) {
  if (width < kWindow || height < kWindow) return a == b ? 1.0 : 0.0;
  const size_t n = static_cast<size_t>(width) * height;
  std::vector<double> aa(n), bb(n), ab(n);
  for (size_t i = 0; i < n; ++i) {
    aa[i] = a[i] * a[i];
    bb[i] = b[i] * b[i];
    ab[i] = a[i] * b[i];
  }
  const auto sa = windowSums(a, width, height), sb = windowSums(b, width, height);
  const auto saa = windowSums(aa, width, height), sbb = windowSums(bb, width, height),
             sab = windowSums(ab, width, height);
  constexpr double np = kWindow * kWindow, covNorm = np / (np - 1.0);
  constexpr double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;  // (K1 L)^2, (K2 L)^2 with L = 1
  double sum = 0.0;
  for (size_t i = 0; i < sa.size(); ++i) {
    const double ux = sa[i] / np, uy = sb[i] / np;
    const double vx = covNorm * (saa[i] / np - ux * ux), vy = covNorm * (sbb[i] / np - uy * uy);
    const double vxy = covNorm * (sab[i] / np - ux * uy);
    sum += (2.0 * ux * uy + c1) * (2.0 * vxy + c2) / ((ux * ux + uy * uy + c1) * (vx + vy + c2));
  }
  return sum / static_cast<double>(sa.size());
}

std::vector<double> luminance(const Rgba8View& img) {
  const size_t n = static_cast<size_t>(img.width) * img.height;
  std::vector<double> out(n);
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* p = img.rgba + 4 * i;
    out[i] = (0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]) / 255.0;
  }
  return out;
}

ImageDifference compareImages(const Rgba8View& a, const Rgba8View& b) {
  requireSameSize(a, b);
  ImageDifference d;
  const size_t n = static_cast<size_t>(a.width) * a.height;
  std::array<double, 3> sum{};
  double squares = 0.0;
  size_t over = 0;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int diff = std::abs(int(a.rgba[4 * i + c]) - int(b.rgba[4 * i + c]));
      worst = std::max(worst, diff);
      d.max[c] = std::max(d.max[c], diff / 255.0);
      sum[c] += diff;
      squares += static_cast<double>(diff) * diff;
    }
    over += worst > 1;
  }
  const double count = static_cast<double>(std::max<size_t>(n, 1));
  for (int c = 0; c < 3; ++c) d.mean[c] = sum[c] / 255.0 / count;
  const double mse = squares / (255.0 * 255.0) / (3.0 * count);
  d.psnr = mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  d.ssim = structuralSimilarity(luminance(a), luminance(b), a.width, a.height);
  d.over1of255 = static_cast<double>(over) / count;
  return d;
}

std::vector<uint8_t> differenceImage(const Rgba8View& a, const Rgba8View& b, float gain) {
  requireSameSize(a, b);
  const size_t n = static_cast<size_t>(a.width) * a.height;
  std::vector<uint8_t> out(4 * n, 255);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      const float diff = std::abs(float(a.rgba[4 * i + c]) - float(b.rgba[4 * i + c])) * gain;
      out[4 * i + c] = static_cast<uint8_t>(std::min(255.0f, diff + 0.5f));
    }
  return out;
}

}  // namespace vislab::filters
