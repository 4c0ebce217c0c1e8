#pragma once
#include <string>
#include <string_view>
#include <vector>
#include "vislab/util/fields.h"

namespace vislab::color {

// An RGB colour with components in [0, 1].
struct Rgb {
  float r = 0.0f;  // red
  float g = 0.0f;  // green
  float b = 0.0f;  // blue
};

// The colormaps the lab offers; Turbo first (the course's map).
// Preset: a table the lab holds (a ParaView preset sampled; ColormapSettings::presetColors), grey here.
enum class ColormapKind {
  Turbo,
  Grayscale,
  Rainbow,
  Heat,
  BlueYellow,
  Custom3,
  Viridis,
  Cividis,
  Diverging,
  Cyclic,
  Preset
};

// All kinds, in menu order.
const std::vector<ColormapKind>& allColormaps();
// Lower-case name used on the command line and in sessions ("turbo", "blue-yellow", ...).
// The names ("turbo", "grayscale", ...) of ColormapKind, in its order: sessions, the CLI and panels.
const fields::EnumNames& colormapNames();
std::string colormapName(ColormapKind kind);
// Kind for a name; throws vislab::Error listing the valid names.
ColormapKind colormapFromName(std::string_view name);

// The continuous map at t in [0, 1] (clamped). Table maps interpolate their 256 entries linearly.
// custom3 holds the three colours of the custom map (low, middle, high); ignored by other kinds.
Rgb colormapAt(ColormapKind kind, float t, const Rgb custom3[3] = nullptr);

// N colours (2..256, clamped) of a map: colour k samples the map at t_k = k / (N - 1) (docs/conventions.md#colormaps:
// for Turbo, position k / (N - 1) * 255 of the table, interpolated between the two neighbours).
std::vector<Rgb> colormapTable(ColormapKind kind, int numColors, const Rgb custom3[3] = nullptr);

// n colours (2..4096) at t_k = k / (n - 1) of a table of evenly spaced colours, interpolated linearly.
std::vector<Rgb> resampleTable(const std::vector<Rgb>& table, int n);

// The 256-entry Turbo table as published by Google (2019).
const Rgb* turboTable();

}  // namespace vislab::color
