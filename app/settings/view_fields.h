#pragma once
// Every 2D-pipeline, simulation and compare setting declared once (as raycaster_fields.h does for the volume
// view): session keys, labels, help and ranges. Sessions read and write them with clamping and warnings
// naming the key; panels take their ranges and tooltips from them.
#include <span>

#include "settings/state.h"
#include "vislab/util/fields.h"

namespace vislab::app {

// The names of the app's own enums.
const fields::EnumNames& isolineSourceNames();    // "shown", "density", "velocity", "force"
const fields::EnumNames& heightColorModeNames();  // "colormap", "gradient", "bivariate"
const fields::EnumNames& compareLayoutNames();    // "side-by-side", "wipe", "difference"

std::span<const fields::Field<AppState>> appFields();                              // the view shown
std::span<const fields::Field<SimulationSettings>> simulationFields();             // "simulation"
std::span<const fields::Field<smoke::SmokeParams>> smokeParamsFields();            // "simulation" too
std::span<const fields::Field<filters::PreprocessOptions>> preprocessingFields();  // "preprocessing"
std::span<const fields::Field<ColormapSettings>> colormapFields();                 // "colormap"
std::span<const fields::Field<color::ColorMapping>> colorMappingFields();          // "colormap" too
std::span<const fields::Field<HeightplotSettings>> heightplotFields();             // "heightplot"
std::span<const fields::Field<render::OrbitCamera>> orbitCameraFields();           // "heightplot.camera"
std::span<const fields::Field<IsolineSettings>> isolineFields();                   // "isolines"
std::span<const fields::Field<VectorSettings>> vectorFields();                     // "vectors"
const fields::EnumNames& seedModeNames();                                          // "grid", "even", "rake", "points"
std::span<const fields::Field<CompareSettings>> compareFields();                   // "compare"
const fields::EnumNames& playModeNames();                                          // "once", "loop", "bounce"
std::span<const fields::Field<TimelineSettings>> timelineFields();                 // "timeline"
std::span<const fields::Field<AnimationSettings>> animationFields();               // "animation"
std::span<const fields::Field<AnimationTrack>> animationTrackFields();             // "animation.tracks[i]"
std::span<const fields::Field<AnimationKey>> animationKeyFields();                 // a track's "keys[k]"

}  // namespace vislab::app
