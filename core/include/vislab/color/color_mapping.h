#pragma once
#include <vector>
#include "vislab/util/fields.h"

#include "vislab/color/colormap.h"

namespace vislab::color {

// How values become positions on a colormap.
enum class Scaling { Linear, Log };
// The names ("linear", "log") of Scaling.
const fields::EnumNames& scalingNames();

// Value-to-colour settings of a colour-mapped view.
struct ColorMapping {
  float clampMin = 0.0f;              // values below are clamped (or get belowColor)
  float clampMax = 1.0f;              // values above are clamped (or get aboveColor)
  Scaling scaling = Scaling::Linear;  // Log: t = log(1 + v - min) / log(1 + max - min), defined for any min
  bool distinctOutOfRange = false;    // true: below/above range get their own colours instead of clamping
  Rgb belowColor{0.0f, 0.0f, 0.0f};   // used for v < clampMin when distinctOutOfRange
  Rgb aboveColor{1.0f, 1.0f, 1.0f};   // used for v > clampMax when distinctOutOfRange
  Rgb nanColor{1.0f, 0.0f, 1.0f};     // colour of NaN values
  bool diverging = false;             // true: centerValue maps to the middle of the map
  float centerValue = 0.0f;           // centre of a diverging map, in data units
};

// Position t in [0, 1] of value v on the map (clamped); NaN stays NaN. max = min gives 0.
float normalizedPosition(const ColorMapping& m, float v);

// Colour of v: the band floor(t N) of an N-colour table (N = table.size()), or the out-of-range/NaN colour.
Rgb mapValue(const ColorMapping& m, const std::vector<Rgb>& table, float v);

// "Nice" tick values for a legend over [lo, hi] (Heckbert 1990, Graphics Gems): multiples of 1, 2 or 5
// times a power of ten, about maxTicks of them, all inside [lo, hi].
std::vector<double> niceTicks(double lo, double hi, int maxTicks = 6);

}  // namespace vislab::color
