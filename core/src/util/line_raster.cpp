#include "vislab/util/line_raster.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace vislab::util {

namespace {
constexpr int kBands = 8;  // bands of rows drawn in parallel, each with the segments that cross it, in order

// floor(x) for |x| well inside the int range, without a call (the baseline x86-64 has no rounding instruction).
inline int floorOf(float x) {
  const int i = static_cast<int>(x);
  return i - (x < static_cast<float>(i) ? 1 : 0);
}

// A straight-alpha colour as premultiplied channels in 16.16 fixed point (r, g, b, a; 0..255): LineOverlay::Ink.
using Ink = LineOverlay::Ink;

Ink inkOf(glm::vec4 c) {
  const float a = std::clamp(c.w, 0.0f, 1.0f);
  Ink k{};
  for (int i = 0; i < 3; ++i)
    k[i] = static_cast<int32_t>((std::clamp(c[i], 0.0f, 1.0f) * a * 255.0f + 0.5f) * 65536.0f);
  k[3] = static_cast<int32_t>((a * 255.0f + 0.5f) * 65536.0f);
  return k;
}

// Premultiplied ink (bytes r, g, b, a packed as a pixel is) over a pixel: ink + pixel x (255 - a) / 255, the four
// channels two at a time in 16-bit lanes, each quotient rounded exactly ((x + 128 + ((x + 128) >> 8)) >> 8 is
// round(x / 255) for x <= 65025). No channel passes 255: ink <= a and the rest <= 255 - a.
inline uint32_t over(uint32_t ink, uint32_t px) {
  const uint32_t keep = 255u - (ink >> 24);
  constexpr uint32_t kMask = 0x00ff00ffu, kHalf = 0x00800080u;
  uint32_t rb = (px & kMask) * keep + kHalf, ag = ((px >> 8) & kMask) * keep + kHalf;
  rb = ((rb + ((rb >> 8) & kMask)) >> 8) & kMask;
  ag = ((ag + ((ag >> 8) & kMask)) >> 8) & kMask;
  return ink + (rb | (ag << 8));
}

inline uint32_t packed(const int32_t c[4]) {
  return static_cast<uint32_t>(c[0] >> 16) | static_cast<uint32_t>(c[1] >> 16) << 8 |
         static_cast<uint32_t>(c[2] >> 16) << 16 | static_cast<uint32_t>(c[3] >> 16) << 24;
}

constexpr float kFar = 30000.0f;  // pixels: 16.16 positions stay inside int32; the bins leave farther segments out

// The pixels of segment a -> b in rows [y0, y1) and columns [0, width), in order: one per column (or row, where
// the segment is steeper) whose centre lies in [a, b) along that axis, in the row (column) the segment crosses
// there; each gets visit(index, i, n), the i-th of the segment's n. The minor axis is stepped in 16.16 fixed point.
template <typename Visit>
void walkSegment(glm::vec2 a, glm::vec2 b, int y0, int y1, int width, Visit&& visit) {
  const glm::vec2 d = b - a;
  const bool xMajor = std::abs(d.x) >= std::abs(d.y);
  const float am = xMajor ? a.x : a.y, an = xMajor ? a.y : a.x, dm = xMajor ? d.x : d.y, dn = xMajor ? d.y : d.x;
  if (dm == 0.0f) return;  // a point: its pixel is the next segment's
  const int dir = dm > 0.0f ? 1 : -1;
  // Centres c + 0.5 in [am, am + dm) going up, in (am + dm, am] going down.
  const int first = dir > 0 ? -floorOf(0.5f - am) : floorOf(am - 0.5f);
  const int end = dir > 0 ? -floorOf(0.5f - am - dm) : floorOf(am + dm - 0.5f);
  const int n = (end - first) * dir;
  if (n <= 0) return;
  const float slope = dn / dm;
  int32_t minor = static_cast<int32_t>((an + (static_cast<float>(first) + 0.5f - am) * slope) * 65536.0f);
  const int32_t step = static_cast<int32_t>(slope * static_cast<float>(dir) * 65536.0f);
  int c = first;
  const float lo = static_cast<float>(y0) + 1.0f, hi = static_cast<float>(y1) - 1.0f, right = width - 1.0f;
  if (std::min(a.y, b.y) >= lo && std::max(a.y, b.y) < hi && std::min(a.x, b.x) >= 1.0f && std::max(a.x, b.x) < right) {
    for (int i = 0; i < n; ++i, c += dir, minor += step) {  // inside: no checks
      const int m = minor >> 16;
      visit(xMajor ? static_cast<size_t>(m) * width + c : static_cast<size_t>(c) * width + m, i, n);
    }
    return;
  }
  for (int i = 0; i < n; ++i, c += dir, minor += step) {
    const int m = minor >> 16;  // an arithmetic shift: floor
    const int px = xMajor ? c : m, py = xMajor ? m : c;
    if (py >= y0 && py < y1 && px >= 0 && px < width) visit(static_cast<size_t>(py) * width + px, i, n);
  }
}

// Segment a -> b (inks ca, cb) into rows [y0, y1) of the overlay.
void drawSegment(glm::vec2 a, glm::vec2 b, const Ink& ca, const Ink& cb, int y0, int y1, LineOverlay& out) {
  auto* pixels = reinterpret_cast<uint32_t*>(out.rgba.data());
  const bool flat = ca == cb;
  const uint32_t color = packed(ca.data());
  walkSegment(a, b, y0, y1, out.width, [&](size_t at, int i, int n) {
    if (flat) {
      pixels[at] = over(color, pixels[at]);
      return;
    }
    int32_t c[4];
    for (int k = 0; k < 4; ++k) c[k] = ca[k] + static_cast<int32_t>((int64_t{cb[k]} - ca[k]) * i / n);
    pixels[at] = over(packed(c), pixels[at]);
  });
}

// Segments in bands of rows (each segment in the bands its rows touch, in order), the bands in parallel.
// Segments in bands of rows, the bands in parallel, each with the segments that touch its rows in their order.
// The binning runs in parallel too: chunk c of the segments into bins[c][band], a band takes its bins by chunk.
constexpr int kChunks = 16;

template <typename Place, typename Draw>
void inBands(std::span<const glm::vec2> points, int height, LineBins& bins, Place&& place, Draw&& draw) {
  auto& lists = bins.bands;
  lists.resize(kChunks * kBands);
  const size_t segments = points.size() / 2;
  const float rowsPerBand = static_cast<float>(height) / kBands;
  tbb::parallel_for(0, kChunks, [&](int c) {
    for (int b = 0; b < kBands; ++b) lists[c * kBands + b].clear();
    for (size_t s = segments * c / kChunks; s < segments * (c + 1) / kChunks; ++s) {
      const glm::vec2 p = place(points[2 * s]), q = place(points[2 * s + 1]);
      if (!(std::abs(p.x) < kFar && std::abs(p.y) < kFar && std::abs(q.x) < kFar && std::abs(q.y) < kFar)) continue;
      const float lo = std::min(p.y, q.y), hi = std::max(p.y, q.y);
      if (hi < 0.0f || lo >= static_cast<float>(height)) continue;  // off the picture
      // A row of margin: the bands' integer borders against this float division.
      const int first = std::clamp(floorOf((lo - 1.0f) / rowsPerBand), 0, kBands - 1);
      const int last = std::clamp(floorOf((hi + 1.0f) / rowsPerBand), 0, kBands - 1);
      for (int b = first; b <= last; ++b) lists[c * kBands + b].push_back(static_cast<uint32_t>(2 * s));
    }
  });
  tbb::parallel_for(0, kBands, [&](int band) {
    const int y0 = band * height / kBands, y1 = (band + 1) * height / kBands;
    for (int c = 0; c < kChunks; ++c)
      for (const uint32_t k : lists[c * kBands + band]) draw(k, y0, y1);
  });
}
}  // namespace

void rasterizeLines(std::span<const glm::vec2> points, std::span<const glm::vec4> colors, glm::vec4 color, int width,
                    int height, LineOverlay& out, glm::vec2 scale, glm::vec2 offset) {
  out.width = std::max(0, width);
  out.height = std::max(0, height);
  out.rgba.resize(static_cast<size_t>(out.width) * out.height * 4);
  std::memset(out.rgba.data(), 0, out.rgba.size());
  if (out.rgba.empty() || points.size() < 2) return;
  const bool perPoint = colors.size() == points.size();
  std::vector<Ink>& inks = out.inks;  // kept: a frame's coloured lines are a few megabytes of them
  inks.resize(perPoint ? colors.size() : 1);
  for (size_t i = 0; i < inks.size(); ++i) inks[i] = inkOf(perPoint ? colors[i] : color);
  const auto place = [&](glm::vec2 p) { return (p + offset) * scale; };
  inBands(points, out.height, out.bins, place, [&](uint32_t k, int y0, int y1) {
    drawSegment(place(points[k]), place(points[k + 1]), inks[perPoint ? k : 0], inks[perPoint ? k + 1 : 0], y0, y1,
                out);
  });
}

void countLines(std::span<const glm::vec2> points, int width, int height, LineCounts& out, glm::vec2 scale,
                glm::vec2 offset) {
  out.width = std::max(0, width);
  out.height = std::max(0, height);
  const size_t size = static_cast<size_t>(out.width) * out.height;
  out.counts.assign(size, 0);
  if (size == 0 || points.size() < 2) return;
  const size_t segments = points.size() / 2;
  // One share per worker (a few thousand segments at least each: a share costs a cleared and added picture).
  const int shares = static_cast<int>(std::clamp<size_t>(segments / 4096, 1, tbb::this_task_arena::max_concurrency()));
  out.shares.resize(shares - 1);
  tbb::parallel_for(0, shares, [&](int c) {
    std::vector<uint8_t>* share = c == 0 ? &out.counts : &out.shares[c - 1];
    if (c > 0) share->assign(size, 0);
    uint8_t* counts = share->data();
    for (size_t s = segments * c / shares; s < segments * (c + 1) / shares; ++s) {
      const glm::vec2 p = (points[2 * s] + offset) * scale, q = (points[2 * s + 1] + offset) * scale;
      if (!(std::abs(p.x) < kFar && std::abs(p.y) < kFar && std::abs(q.x) < kFar && std::abs(q.y) < kFar)) continue;
      walkSegment(p, q, 0, out.height, out.width,
                  [&](size_t at, int, int) { counts[at] = static_cast<uint8_t>(counts[at] + (counts[at] < 255)); });
    }
  });
  if (shares == 1) return;
  // Saturating sums, in rows of pixels in parallel (each share saturated already, so the sum saturates right).
  tbb::parallel_for(tbb::blocked_range<size_t>(0, size, 1 << 16), [&](const tbb::blocked_range<size_t>& r) {
    uint8_t* __restrict sum = out.counts.data();
    for (const auto& share : out.shares) {
      const uint8_t* __restrict add = share.data();
      for (size_t i = r.begin(); i < r.end(); ++i) sum[i] = static_cast<uint8_t>(std::min(255, sum[i] + add[i]));
    }
  });
}

}  // namespace vislab::util
