#include "vislab/vector/lic.h"

#include "vislab/render/raycaster.h"

#include <tbb/parallel_for.h>

#include <thread>
#include <vector>

#include <algorithm>
#include <cmath>

namespace vislab::vector {

field::ScalarGrid whiteNoise(int w, int h, uint32_t seed) {
  field::ScalarGrid n(w, h);
  for (int y = 0; y < h; ++y)  // the ray caster's per-pixel hash, as noise
    for (int x = 0; x < w; ++x) n.at(x, y) = render::jitterOffset(x, y, static_cast<int>(seed));
  return n;
}

namespace {
// The field normalised per cell (zero where it stands still): bilinear samples of it are the directions the
// lines follow (not normalised again: a step a little under o.step between cells does not show in LIC).
struct Directions {
  const VectorGrid& unit;
  bool periodic;
  glm::vec2 operator()(glm::vec2 p) const {
    const int w = unit.width, h = unit.height;
    if (!periodic) p = glm::clamp(p, glm::vec2(0.0f), glm::vec2(w - 1, h - 1));
    const float fx = std::floor(p.x), fy = std::floor(p.y), ax = p.x - fx, ay = p.y - fy;
    int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
    if (x0 < 0 || x0 >= w) x0 = field::wrapIndex(x0, w);
    if (y0 < 0 || y0 >= h) y0 = field::wrapIndex(y0, h);
    const int x1 = x0 + 1 < w ? x0 + 1 : (periodic ? 0 : w - 1), y1 = y0 + 1 < h ? y0 + 1 : (periodic ? 0 : h - 1);
    const glm::vec2* r0 = &unit.data[static_cast<size_t>(y0) * w];
    const glm::vec2* r1 = &unit.data[static_cast<size_t>(y1) * w];
    return glm::mix(glm::mix(r0[x0], r0[x1], ax), glm::mix(r1[x0], r1[x1], ax), ay);
  }
};

VectorGrid normalised(const VectorGrid& v) {
  VectorGrid u = v;
  for (auto& d : u.data) {
    const float len = glm::length(d);
    d = len > 1e-12f ? d / len : glm::vec2(0.0f);
  }
  return u;
}

// The line through p, `steps` RK2 steps of o.step each way (fewer where it stops), as points in order.
void traceLine(const Directions& dir, glm::vec2 p, int steps, const LicOptions& o, std::vector<glm::vec2>& back,
               std::vector<glm::vec2>& line, int& seedIndex) {
  back.clear();
  const glm::vec2 hi(dir.unit.width - 1, dir.unit.height - 1);
  for (float sign : {-1.0f, 1.0f}) {
    std::vector<glm::vec2>& out = sign < 0.0f ? back : line;
    glm::vec2 q = p;
    for (int i = 0; i < steps; ++i) {
      const glm::vec2 d2 = dir(q + 0.5f * o.step * sign * dir(q));  // RK2 (midpoint)
      if (d2 == glm::vec2(0.0f)) break;
      q += o.step * sign * d2;
      if (!o.periodic && (q.x < 0.0f || q.y < 0.0f || q.x > hi.x || q.y > hi.y)) break;
      out.push_back(q);
    }
    if (sign < 0.0f) {
      line.assign(back.rbegin(), back.rend());
      seedIndex = static_cast<int>(line.size());
      line.push_back(p);
    }
  }
}

size_t cellOf(int w, int h, glm::vec2 q) {
  int x = static_cast<int>(std::floor(q.x + 0.5f)), y = static_cast<int>(std::floor(q.y + 0.5f));
  if (x < 0 || x >= w) x = field::wrapIndex(x, w);
  if (y < 0 || y >= h) y = field::wrapIndex(y, h);
  return static_cast<size_t>(y) * w + x;
}

// The sums and hits of one band of rows' lines (each band its own, merged after: the bands run in parallel).
struct Deposits {
  std::vector<float> sum;
  std::vector<int> hits;
};
}  // namespace

// Fast LIC (Stalling and Hege 1995): one long line serves every pixel it passes. A box kernel of 2K + 1 samples
// slides along the line with a running sum, and each sample's convolution is added to the pixel it lies in;
// pixels already hit twice start no line of their own. Every pixel's own line makes it hit at least once.
namespace {
// The lines started from the pixels of rows [y0, y1) that this band has not hit twice yet.
void licBand(const Directions& dir, const field::ScalarGrid& noise, const LicOptions& o, int k, int y0, int y1,
             Deposits& d) {
  const int w = noise.width, h = noise.height;
  const int reach = 3 * k + 8;  // the line runs on past the kernel, so its samples serve the pixels ahead
  std::vector<glm::vec2> line, back;
  std::vector<float> values;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t cell = static_cast<size_t>(y) * w + x;
      if (d.hits[cell] >= 2) continue;
      line.clear();
      int seed = 0;
      traceLine(dir, glm::vec2(x, y), reach, o, back, line, seed);
      values.resize(line.size());
      for (size_t i = 0; i < line.size(); ++i) values[i] = noise.data[cellOf(w, h, line[i])];
      values[seed] = noise.data[cell];
      // Running sum over [i - k, i + k]; only the seed pixel takes a kernel truncated at the line's ends.
      const int m = static_cast<int>(line.size());
      double run = 0.0;
      int lo = 0, hi = -1;
      for (int i = 0; i < m; ++i) {
        while (hi < std::min(m - 1, i + k)) run += values[++hi];
        while (lo < i - k) run -= values[lo++];
        if (!((i - k >= 0 && i + k < m) || i == seed)) continue;
        const size_t c = i == seed ? cell : cellOf(w, h, line[i]);
        d.sum[c] += static_cast<float>(run / (hi - lo + 1));
        ++d.hits[c];
      }
    }
}
}  // namespace

// Fast LIC (Stalling and Hege 1995): one long line serves every pixel it passes. A box kernel of 2K + 1 samples
// slides along the line with a running sum, and each sample's convolution is added to the pixel it lies in;
// pixels already hit twice start no line of their own. Every pixel's own line makes it hit at least once.
field::ScalarGrid lineIntegralConvolution(const VectorGrid& v, const LicOptions& o) {
  const field::ScalarGrid noise = whiteNoise(v.width, v.height, o.seed);
  const size_t n = noise.data.size();
  LicOptions walk = o;
  walk.step = std::max(o.step, 0.05f);
  const int k = static_cast<int>(std::ceil(std::clamp(o.length, 0.0f, 256.0f) / walk.step));
  const VectorGrid unit = normalised(v);
  const Directions dir{unit, o.periodic};
  const int bands = std::max(1, std::min(v.height, static_cast<int>(std::thread::hardware_concurrency())));
  std::vector<Deposits> d(static_cast<size_t>(bands), Deposits{std::vector<float>(n, 0.0f), std::vector<int>(n, 0)});
  tbb::parallel_for(0, bands, [&](int b) {
    licBand(dir, noise, walk, k, b * v.height / bands, (b + 1) * v.height / bands, d[static_cast<size_t>(b)]);
  });
  field::ScalarGrid out(v.width, v.height);
  for (size_t i = 0; i < n; ++i) {
    float sum = 0.0f;
    int hits = 0;
    for (const auto& band : d) {
      sum += band.sum[i];
      hits += band.hits[i];
    }
    out.data[i] = hits > 0 ? sum / static_cast<float>(hits) : noise.data[i];
  }
  return out;
}

}  // namespace vislab::vector
