#include "vislab/isolines/marching_squares.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace vislab::isolines {

const fields::EnumNames& placementNames() {
  static constexpr const char* kNames[] = {"none", "linear"};
  static_assert(std::size(kNames) == static_cast<size_t>(Placement::Linear) + 1, "a name per value, in order");
  static constexpr const char* kLabels[] = {"none (edge midpoints)", "linear"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}

const fields::EnumNames& deciderNames() {
  static constexpr const char* kNames[] = {"midpoint", "asymptotic"};
  static_assert(std::size(kNames) == static_cast<size_t>(Decider::Asymptotic) + 1, "a name per value, in order");
  static const fields::EnumNames names{kNames, {}};
  return names;
}

namespace {
// Edges of a cell: 0 bottom (v0-v1), 1 right (v1-v2), 2 top (v3-v2), 3 left (v0-v3).
// The 16 cases as a table of edge pairs (-1 = none). The saddles 5 and 10 list the variant for a centre
// below rho (the above corners are cut off one by one); kSaddleAbove has the other.
struct CaseEntry {
  signed char e[4];
};
constexpr CaseEntry kCases[16] = {{{-1, -1, -1, -1}}, {{3, 0, -1, -1}}, {{0, 1, -1, -1}}, {{3, 1, -1, -1}},
                                  {{1, 2, -1, -1}},   {{3, 0, 1, 2}},   {{0, 2, -1, -1}}, {{3, 2, -1, -1}},
                                  {{2, 3, -1, -1}},   {{0, 2, -1, -1}}, {{0, 1, 2, 3}},   {{1, 2, -1, -1}},
                                  {{1, 3, -1, -1}},   {{0, 1, -1, -1}}, {{3, 0, -1, -1}}, {{-1, -1, -1, -1}}};
// Centre above rho: the above corners join through the middle, so the segments cut off the below corners:
// case 5 (v0, v2 above) cuts off v1 (edges 0-1) and v3 (2-3); case 10 (v1, v3 above) cuts off v0 (3-0)
// and v2 (1-2).
constexpr CaseEntry kSaddleAbove5 = {{0, 1, 2, 3}};
constexpr CaseEntry kSaddleAbove10 = {{3, 0, 1, 2}};

// Fraction along an edge from value a to value b where rho is crossed.
inline float crossing(float a, float b, float rho, Placement p) {
  if (p == Placement::Midpoint || a == b) return 0.5f;
  return (rho - a) / (b - a);
}

struct Extractor {
  const field::ScalarGrid& g;
  float rho;
  Options opt;
  std::vector<Segment>& out;

  // Point and edge id for edge e of the cell with bottom-left (i, j). Horizontal edges are interpolated
  // from their left vertex, vertical ones from their bottom vertex, so the two cells sharing an edge
  // compute bit-identical points. Edge ids: 2 (row * width + col) for the horizontal edge starting at
  // (col, row), + 1 for the vertical one.
  void point(int e, int i, int j, int i1, int j1, const float v[4], float& x, float& y, int& id) const {
    const int w = g.width;
    switch (e) {
      case 0:
        x = i + crossing(v[0], v[1], rho, opt.placement), y = static_cast<float>(j), id = 2 * (j * w + i);
        break;
      case 1:
        x = static_cast<float>(i + 1), y = j + crossing(v[1], v[2], rho, opt.placement), id = 2 * (j * w + i1) + 1;
        break;
      case 2:
        x = i + crossing(v[3], v[2], rho, opt.placement), y = static_cast<float>(j + 1), id = 2 * (j1 * w + i);
        break;
      default:
        x = static_cast<float>(i), y = j + crossing(v[0], v[3], rho, opt.placement), id = 2 * (j * w + i) + 1;
        break;
    }
  }

  void cell(int i, int j, int i1, int j1, const float v[4], int c) const {
    const CaseEntry* entry = &kCases[c];
    if (c == 5 || c == 10) {
      if (saddleValue(v[0], v[1], v[2], v[3], opt.decider) > rho) entry = c == 5 ? &kSaddleAbove5 : &kSaddleAbove10;
    }
    for (int k = 0; k < 4 && entry->e[k] >= 0; k += 2) {
      Segment s;
      point(entry->e[k], i, j, i1, j1, v, s.x0, s.y0, s.edgeA);
      point(entry->e[k + 1], i, j, i1, j1, v, s.x1, s.y1, s.edgeB);
      out.push_back(s);
    }
  }

  // Rows j0..j1 of cells. The above-rho bits of each sample row are computed once (a vectorisable loop)
  // and shared by the two rows of cells that touch it; most cells are then skipped by one compare.
  void run(int j0, int j1) const {
    const int w = g.width, h = g.height;
    const int cw = opt.periodic ? w : w - 1;
    std::vector<uint8_t> bitsLo(w), bitsHi(w);
    auto rowBits = [&](int j, std::vector<uint8_t>& bits) {
      const float* r = &g.data[static_cast<size_t>(j) * w];
      for (int i = 0; i < w; ++i) bits[i] = r[i] > rho;
    };
    if (j0 < j1) rowBits(j0, bitsLo);
    for (int j = j0; j < j1; ++j) {
      const int jt = j + 1 == h ? 0 : j + 1;
      rowBits(jt, bitsHi);
      const float* lo = &g.data[static_cast<size_t>(j) * w];
      const float* hi = &g.data[static_cast<size_t>(jt) * w];
      for (int i = 0; i < cw; ++i) {
        const int i1 = i + 1 == w ? 0 : i + 1;
        const int c = bitsLo[i] | (bitsLo[i1] << 1) | (bitsHi[i1] << 2) | (bitsHi[i] << 3);
        if (c == 0 || c == 15) continue;  // NaN compares false, so all-NaN cells are skipped here too
        const float v[4] = {lo[i], lo[i1], hi[i1], hi[i]};
        if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]) || std::isnan(v[3])) continue;
        cell(i, j, i1, jt, v, c);
      }
      std::swap(bitsLo, bitsHi);
    }
  }
};
}  // namespace

int caseIndex(float v0, float v1, float v2, float v3, float rho) {
  return (v0 > rho) | ((v1 > rho) << 1) | ((v2 > rho) << 2) | ((v3 > rho) << 3);
}

float saddleValue(float v0, float v1, float v2, float v3, Decider decider) {
  const float mean = 0.25f * (v0 + v1 + v2 + v3);
  if (decider == Decider::Midpoint) return mean;
  const float den = v0 + v2 - v1 - v3;
  return den == 0.0f ? mean : (v0 * v2 - v1 * v3) / den;
}

std::vector<Segment> marchingSquares(const field::ScalarGrid& g, float rho, const Options& options) {
  std::vector<Segment> out;
  if (g.width < 1 || g.height < 1 || std::isnan(rho)) return out;
  if (!options.periodic && (g.width < 2 || g.height < 2)) return out;
  const int rows = options.periodic ? g.height : g.height - 1;
  // Bands of rows in parallel (TBB), each into its own list, joined in band order: the result does not
  // depend on the thread count.
  constexpr int kBand = 64;
  const int bands = (rows + kBand - 1) / kBand;
  if (bands <= 1) {
    Extractor{g, rho, options, out}.run(0, rows);
    return out;
  }
  std::vector<std::vector<Segment>> parts(bands);
  tbb::parallel_for(0, bands, [&](int b) {
    Extractor{g, rho, options, parts[b]}.run(b * kBand, std::min(rows, (b + 1) * kBand));
  });
  size_t total = 0;
  for (const auto& p : parts) total += p.size();
  out.reserve(total);
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

std::vector<float> isolineLevels(int n, float min, float max) {
  std::vector<float> levels;
  if (n <= 0 || !(min <= max)) return levels;
  if (n == 1) return {min};
  for (int k = 0; k < n; ++k) levels.push_back(min + static_cast<float>(k) * (max - min) / static_cast<float>(n - 1));
  return levels;
}

}  // namespace vislab::isolines
