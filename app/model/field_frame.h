#pragma once
// The 2D pipeline's results for one side of the lab in one frame: what the settings asked for, computed.
// Derived values (the effective colour range, the isoline range) live here, never in the settings.
#include <vector>

#include "model/vector_lines.h"
#include "settings/state.h"
#include "vislab/color/color_mapping.h"
#include "vislab/field/grid2d.h"
#include "vislab/isolines/export.h"
#include "vislab/isolines/polyline.h"
#include "vislab/smoke/solver.h"
#include "vislab/vector/glyphs.h"
#include "vislab/vector/lic.h"
#include "vislab/vector/particles.h"
#include "vislab/vector/streamlines.h"

namespace vislab::app {

// What the 2D pipeline made of the live field this frame, for one side of a comparison.
struct FieldFrame {
  field::ScalarGrid shown;                 // the processed field of the 2D view
  field::Range shownRange;                 // its finite min / max
  bool rangeForced = false;                // quantization fixed the colour range to [0, L]
  color::ColorMapping mapping;             // the settings' mapping with the effective clamp range (auto, forced or set)
  std::vector<color::Rgb> table;           // the colormap's colours, made once a frame for the views and overlays
  field::Range isolineRange;               // the isovalues' effective range (the colour range when asked to follow it)
  field::ScalarGrid isoSource;             // the field the isolines were computed from
  std::vector<isolines::Level> isoLevels;  // this frame's isolines
  std::vector<std::vector<isolines::Polyline>> isoLines;  // stitched, per level
  size_t isoSegments = 0;
  float isoMs = 0.0f;
  vector::VectorGrid velocity;                  // the simulation's velocity (while vectors are drawn)
  float maxSpeed = 0.0f;                        // its largest |v|, the glyphs' and lines' colour scale
  std::vector<vector::Streamline> streamlines;  // this frame's streamlines
  std::vector<glm::vec2> streamlineSegments;    // the same wrapped into the domain, two points a segment
  std::vector<float> streamlineSpeeds;          // |v| at each of those points (lines coloured or tapered by speed)
  field::ScalarGrid lic;                        // the velocity's LIC, while the LIC panel shades the view
  float licMean = 0.5f, licDeviation = 0.0f;    // its mean and standard deviation (the shading's contrast)
  float licMs = 0.0f;                           // what computing it took
  vector::LicWorkspace licWork;                 // kept from frame to frame
  vector::ParticleTracer particles;             // pathlines or streaklines, advanced with the simulation's steps
  std::vector<glm::vec2> particleSeeds;         // what they were started from
  long particleStep = -1;                       // the solver's step count they are at (-1: not started)
};

// The shown field of one side: the simulation's field through that side's preprocessing, and the colour
// range it is drawn with (the preprocessing's forced range, the field's own when auto, or the settings').
void updateShownField(const smoke::SmokeSolver& solver, smoke::SmokeField field, const ViewSettings& vs, FieldFrame& f);
// This frame's isolines of one side (after updateShownField).
void updateIsolines(const smoke::SmokeSolver& solver, const ViewSettings& vs, FieldFrame& f);
// This frame's velocity, streamlines and LIC of one side, when its Vector field and LIC panels draw them; clock
// (seconds of the lab's clock) sets the animated LIC's phase.
void updateVectors(const smoke::SmokeSolver& solver, const ViewSettings& vs, double clock, FieldFrame& f);
// The seeds of the grid, rake or clicked points mode (evenly spaced lines place their own).
std::vector<glm::vec2> seedsOf(const VectorSettings& s, const vector::VectorGrid& v);
// The streamlines (white, or by speed) and the particles' trails (fading). For the 2D view only lines one pixel
// wide (it draws wider ones and the glyphs over its picture); for the height plot every line as one pixel, and the
// glyphs' outlines (coloured by speed) with them.
VectorLines vectorLines(const VectorSettings& s, const FieldFrame& f, bool heightplot);
// The same into out (cleared first; its buffers are kept: the 2D view's hundreds of thousands of points a frame
// would otherwise be fresh pages every frame).
void vectorLines(const VectorSettings& s, const FieldFrame& f, bool heightplot, VectorLines& out);
// The glyphs the settings ask for (placement, length mode) over this frame's velocity.
std::vector<vector::Glyph> glyphsOf(const VectorSettings& s, const FieldFrame& f);
// The particles' trails as segments inside the domain (two points each; pieces that cross the periodic border are
// left out), each point's colour fading from transparent at a trail's oldest point to opaque at its newest: what the
// 2D view draws into its picture as one-pixel lines. Appended to segments and colors.
void particleSegments(const FieldFrame& f, std::vector<glm::vec2>& segments, std::vector<glm::vec4>& colors);
// The colormap's colour of a speed over [0, the frame's largest speed] (glyphs, lines); white without a colormap.
color::Rgb speedColor(const FieldFrame& f, float speed);
// The stretch of the LIC shading: contrast 1 maps the LIC's mean +- 2.5 standard deviations onto [0, 1].
float licScale(const VectorSettings& s, const FieldFrame& f);
// A field of the simulation by source, or the shown (preprocessed) field.
const field::ScalarGrid& sourceField(const smoke::SmokeSolver& solver, const FieldFrame& f, IsolineSource src,
                                     field::ScalarGrid& storage);
// The colormap settings as a view draws them this frame: the mapping with the effective range.
ColormapSettings shownColormap(const ViewSettings& vs, const FieldFrame& f);
// The isolines of a frame as the file `path` asks for (.svg: coloured as the lines are; otherwise JSON).
std::string isolinesFileText(const FieldFrame& f, const ViewSettings& vs, const std::string& path);

}  // namespace vislab::app
