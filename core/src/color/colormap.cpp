#include "vislab/color/colormap.h"

#include <algorithm>
#include <cmath>

#include "tables.h"
#include "vislab/util/error.h"

namespace vislab::color {

namespace {
Rgb lerp(const Rgb& a, const Rgb& b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}
// Position p in [0, 255] of a 256-entry table, interpolated between the two neighbouring entries.
Rgb tableAt(const std::array<Rgb, 256>& table, float t) {
  const float p = std::clamp(t, 0.0f, 1.0f) * 255.0f;
  const int i0 = std::min(static_cast<int>(std::floor(p)), 254);
  return lerp(table[i0], table[i0 + 1], p - static_cast<float>(i0));
}
// Piecewise linear through three colours at 0, 0.5, 1.
Rgb threeStop(const Rgb& a, const Rgb& b, const Rgb& c, float t) {
  return t < 0.5f ? lerp(a, b, t * 2.0f) : lerp(b, c, (t - 0.5f) * 2.0f);
}
// The rainbow of the original Smoke framework (Telea, Data Visualization, 2nd ed., listing 5.1).
Rgb telearainbow(float t) {
  const float dx = 0.8f, v = (6.0f - 2.0f * dx) * t + dx;
  return {std::max(0.0f, (3.0f - std::fabs(v - 4.0f) - std::fabs(v - 5.0f)) / 2.0f),
          std::max(0.0f, (4.0f - std::fabs(v - 2.0f) - std::fabs(v - 4.0f)) / 2.0f),
          std::max(0.0f, (3.0f - std::fabs(v - 1.0f) - std::fabs(v - 2.0f)) / 2.0f)};
}
const Rgb kDefaultCustom[3] = {{0.0f, 0.2f, 0.6f}, {1.0f, 1.0f, 1.0f}, {0.8f, 0.3f, 0.0f}};

// The colour of each map at t in [0, 1] (custom: the three colours of the custom map, or null).
Rgb turboAt(float t, const Rgb*) {
  return tableAt(tables::kTurboTable, t);
}
Rgb grayscaleAt(float t, const Rgb*) {
  return {t, t, t};
}
Rgb rainbowAt(float t, const Rgb*) {
  return telearainbow(t);
}
Rgb heatAt(float t, const Rgb*) {
  return threeStop({0, 0, 0}, {1, 0, 0}, {1, 1, 1}, t);
}
Rgb blueYellowAt(float t, const Rgb*) {
  return threeStop({0, 0, 0.9f}, {0.6f, 0.6f, 0.6f}, {0.9f, 0.9f, 0}, t);
}
Rgb customAt(float t, const Rgb* custom) {
  const Rgb* c = custom ? custom : kDefaultCustom;
  return threeStop(c[0], c[1], c[2], t);
}
Rgb viridisAt(float t, const Rgb*) {
  return tableAt(tables::kViridisTable, t);
}
Rgb cividisAt(float t, const Rgb*) {
  return tableAt(tables::kCividisTable, t);
}
// Moreland's cool-warm end points (2009), through a light grey centre.
Rgb divergingAt(float t, const Rgb*) {
  return threeStop({0.230f, 0.299f, 0.754f}, {0.865f, 0.865f, 0.865f}, {0.706f, 0.016f, 0.150f}, t);
}
Rgb cyclicAt(float t, const Rgb*) {
  return tableAt(tables::kTwilightTable, t);
}

// Every colormap, one row each in ColormapKind's order (the menu's): its kind, its name on the command line and in
// sessions, and its colours. A preset's table is the lab's (resampleTable); grey here.
struct ColormapRow {
  ColormapKind kind;
  const char* name;
  Rgb (*at)(float t, const Rgb* custom);
};
constexpr ColormapRow kColormaps[] = {
    {ColormapKind::Turbo, "turbo", turboAt},
    {ColormapKind::Grayscale, "grayscale", grayscaleAt},
    {ColormapKind::Rainbow, "rainbow", rainbowAt},
    {ColormapKind::Heat, "heat", heatAt},
    {ColormapKind::BlueYellow, "blue-yellow", blueYellowAt},
    {ColormapKind::Custom3, "custom", customAt},
    {ColormapKind::Viridis, "viridis", viridisAt},
    {ColormapKind::Cividis, "cividis", cividisAt},
    {ColormapKind::Diverging, "diverging", divergingAt},
    {ColormapKind::Cyclic, "cyclic", cyclicAt},
    {ColormapKind::Preset, "preset", grayscaleAt},
};
static_assert(fields::rowsInEnumOrder<ColormapKind::Preset, &ColormapRow::kind>(kColormaps),
              "one row per ColormapKind, in its order");
}  // namespace

const std::vector<ColormapKind>& allColormaps() {
  static const std::vector<ColormapKind> kinds = [] {
    std::vector<ColormapKind> k;
    for (const auto& row : kColormaps) k.push_back(row.kind);
    return k;
  }();
  return kinds;
}

const fields::EnumNames& colormapNames() {
  static const std::vector<const char*> names = [] {
    std::vector<const char*> n;
    for (const auto& row : kColormaps) n.push_back(row.name);
    return n;
  }();
  static const fields::EnumNames enumNames{names, {}};
  return enumNames;
}

std::string colormapName(ColormapKind kind) {
  const char* n = colormapNames().name(static_cast<int>(kind));
  return *n ? n : "turbo";
}

ColormapKind colormapFromName(std::string_view name) {
  const int i = colormapNames().find(name);
  if (i < 0) throw Error("colormap '" + std::string(name) + "'", "unknown; choose one of " + colormapNames().choices());
  return static_cast<ColormapKind>(i);
}

const Rgb* turboTable() {
  return tables::kTurboTable.data();
}

Rgb colormapAt(ColormapKind kind, float t, const Rgb custom3[3]) {
  t = std::isnan(t) ? 0.0f : std::clamp(t, 0.0f, 1.0f);
  const auto i = static_cast<size_t>(kind);
  return i < std::size(kColormaps) ? kColormaps[i].at(t, custom3) : Rgb{t, t, t};
}

std::vector<Rgb> colormapTable(ColormapKind kind, int numColors, const Rgb custom3[3]) {
  const int n = std::clamp(numColors, 2, 256);
  std::vector<Rgb> out(n);
  for (int k = 0; k < n; ++k) out[k] = colormapAt(kind, static_cast<float>(k) / static_cast<float>(n - 1), custom3);
  return out;
}

std::vector<Rgb> resampleTable(const std::vector<Rgb>& table, int numColors) {
  const int n = std::clamp(numColors, 2, 4096);
  std::vector<Rgb> out(n);
  if (table.empty()) return out;
  const float last = static_cast<float>(table.size() - 1);
  for (int k = 0; k < n; ++k) {
    const float p = last * static_cast<float>(k) / static_cast<float>(n - 1);
    const int i0 = std::min(static_cast<int>(p), std::max(0, static_cast<int>(table.size()) - 2));
    out[k] = table.size() == 1 ? table[0] : lerp(table[i0], table[i0 + 1], p - static_cast<float>(i0));
  }
  return out;
}

}  // namespace vislab::color
