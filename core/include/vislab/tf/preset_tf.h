#pragma once
// ParaView presets as 1D transfer functions and back (the Transfer function panel's import and export).
#include <string>

#include "vislab/color/paraview_preset.h"
#include "vislab/tf/transfer_function.h"

namespace vislab::tf {

// The preset over [lo, hi], rescaled from its own range as ParaView applies a preset to a data range: colour points
// at its nodes, with 32 more between neighbours where its colour space is not RGB (the TF interpolates in RGB; the
// difference to the preset's own lookup stays below 1/255); opacity from its Points (rescaled from their own range),
// else from `opacity` at the same values (fully opaque without it). Categorical presets are an error: they colour
// labels, not a range (the Colormap panel takes them).
TransferFunction1D tfFromPreset(const color::Preset& p, float lo, float hi,
                                const TransferFunction1D* opacity = nullptr);
// A TF as a ParaView preset in data units: RGBPoints and Points at its control points, in RGB.
color::Preset presetFromTf(const TransferFunction1D& tf, const std::string& name);

}  // namespace vislab::tf
