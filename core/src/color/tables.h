#pragma once
#include <array>

#include "vislab/color/colormap.h"

namespace vislab::color::tables {
extern const std::array<Rgb, 256> kTurboTable;     // Google's Turbo (2019)
extern const std::array<Rgb, 256> kViridisTable;   // matplotlib viridis
extern const std::array<Rgb, 256> kCividisTable;   // cividis (Nunez et al. 2018)
extern const std::array<Rgb, 256> kTwilightTable;  // cyclic twilight, resampled to 256
}  // namespace vislab::color::tables
