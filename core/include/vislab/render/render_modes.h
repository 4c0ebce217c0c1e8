#pragma once
// The render modes, one row each: the one place a mode is declared beside its two functions (the CPU cast in
// core/src/render/raycaster.cpp, the GLSL branch in shaders/raycast.frag). Its names (sessions, --mode, the MODE_*
// constant of the GLSL), its panel label, the settings it reads beyond the common ones (the Compositing panel shows
// them while it is chosen) and its ParaView counterpart come from here.
#include <iterator>
#include <span>

#include "vislab/render/paraview_script.h"
#include "vislab/util/fields.h"

namespace vislab::render {

// What a ray computes (the same names in the CPU core and the GLSL). A new mode is appended here and to kModes.
enum class Mode { Slicer, Mip, Average, Iso, Composite, Tf2d, Mida };

struct ModeRow {
  Mode mode;
  const char* name;                       // "composite"
  const char* label;                      // "composite (1D TF)"
  std::span<const char* const> settings;  // rows of renderFields() only this mode reads
  bool illustrated;                       // the illustration terms apply (Rheingans and Ebert 2001)
  ParaViewMode paraview;                  // what the exported script draws
  const char* paraviewLacks;              // what ParaView cannot draw of it ("" when it draws the same)
};

namespace detail {
inline constexpr const char* kIsoSettings[] = {"isoValue", "isoColor", "bisection", "bisectionSteps"};
inline constexpr const char* kMidaSettings[] = {"midaGamma"};
}  // namespace detail

// One row per Mode, in its order.
inline constexpr ModeRow kModes[] = {
    {Mode::Slicer, "slicer", "slicer", {}, false, ParaViewMode::Slice, ""},
    {Mode::Mip, "mip", "MIP", {}, false, ParaViewMode::Mip, ""},
    {Mode::Average, "average", "average", {}, false, ParaViewMode::Average, ""},
    {Mode::Iso, "iso", "iso-surface", detail::kIsoSettings, false, ParaViewMode::Contour, ""},
    {Mode::Composite, "composite", "composite (1D TF)", {}, true, ParaViewMode::Composite, ""},
    {Mode::Tf2d,
     "tf2d",
     "composite (2D TF)",
     {},
     true,
     ParaViewMode::Composite,
     "the 2D transfer function (Kniss triangles): rendered with the 1D TF"},
    {Mode::Mida, "mida", "MIDA", detail::kMidaSettings, false, ParaViewMode::Composite,
     "MIDA: rendered as plain compositing"},
};

static_assert(fields::rowsInEnumOrder<Mode::Mida, &ModeRow::mode>(kModes), "one row per Mode, in its order");

inline std::span<const ModeRow> modeTable() {
  return kModes;
}
// The row of m (Composite's for a value outside the enum).
inline const ModeRow& modeRow(Mode m) {
  const auto i = static_cast<size_t>(m);
  return i < std::size(kModes) ? kModes[i] : kModes[static_cast<size_t>(Mode::Composite)];
}
// Whether m accumulates opacity front to back (composite, the 2D TF, MIDA: the rows ParaView draws as composite).
inline bool accumulatesOpacity(Mode m) {
  return modeRow(m).paraview == ParaViewMode::Composite;
}

}  // namespace vislab::render
