#pragma once
// ParaView's colour presets (the JSON of Choose Preset > Export) and their lookup as ParaView performs it.
#include <string>
#include <string_view>
#include <vector>

#include "vislab/color/colormap.h"

namespace vislab::color {

// How a preset interpolates between its RGBPoints (vtkColorTransferFunction's colour spaces).
enum class PresetSpace { Rgb, Hsv, Lab, Diverging, Step };

// One preset: colour nodes (x, r, g, b), opacity nodes (x, a, midpoint, sharpness), the NaN colour, and for
// categorical maps the annotated values with their colours.
struct Preset {
  std::string name;
  PresetSpace space = PresetSpace::Rgb;
  std::vector<double> rgbPoints;              // x r g b, sorted by x (stable)
  std::vector<double> points;                 // x a midpoint sharpness; empty: no opacity in the preset
  Rgb nanColor{1.0f, 1.0f, 0.0f};             // ParaView's default NaN colour
  std::vector<std::string> annotations;       // categorical: the annotated values (as text), in order
  std::vector<std::string> annotationLabels;  // their labels
  std::vector<Rgb> indexedColors;             // categorical: colour k for annotation k
  bool categorical() const { return rgbPoints.empty() && !indexedColors.empty(); }
  double lo() const { return rgbPoints.empty() ? 0.0 : rgbPoints.front(); }                // the first RGBPoint's x
  double hi() const { return rgbPoints.empty() ? 1.0 : rgbPoints[rgbPoints.size() - 4]; }  // the last one's
};

// "RGB" | "HSV" | "Lab" | "Diverging" | "Step" (as ParaView writes them; case ignored).
PresetSpace presetSpaceFromName(const std::string& name, const std::string& where);
const char* presetSpaceName(PresetSpace s);

// Every preset of a ParaView preset file's text (a list of objects, or one object). Entries without colours
// are errors naming the entry; keys the lab does not use (Creator, License, ...) are ignored.
std::vector<Preset> parsePresets(const std::string& text, const std::string& name);
std::vector<Preset> readPresetFile(const std::string& path);
// The preset of that name; vislab::Error listing the names when there is none.
const Preset& findPreset(const std::vector<Preset>& presets, std::string_view name, const std::string& file);
// The JSON that ParaView's Choose Preset > Import reads.
std::string presetsToJson(const std::vector<Preset>& presets);

// The colour at x as vtkColorTransferFunction::GetColor gives it for the preset's colour space, clamped to the
// first and last node, HSV without hue wrap (ParaView's lookup tables switch HSVWrap off). Categorical presets:
// the colour of the annotation whose value is x (number or text), else the NaN colour.
Rgb presetColorAt(const Preset& p, double x);
// The opacity at x (vtkPiecewiseFunction: midpoint and sharpness per node); 1 without opacity nodes.
double presetOpacityAt(const Preset& p, double x);
// n colours (n >= 2) at evenly spaced values from the first RGBPoint to the last; categorical: the indexed
// colours (n ignored).
std::vector<Rgb> presetTable(const Preset& p, int n);

// A preset of a table of colours at evenly spaced x over [lo, hi], in RGB (to export the lab's maps).
Preset presetFromTable(const std::string& name, const std::vector<Rgb>& colors, double lo, double hi);

// The colour-space conversions ParaView uses (vtkMath: sRGB with its gamma, D65 white (0.9505, 1, 1.089)).
void rgbToLab(const double rgb[3], double lab[3]);
void labToRgb(const double lab[3], double rgb[3]);  // out-of-gamut colours scaled down, negatives clipped
void rgbToHsv(const double rgb[3], double hsv[3]);  // h in [0, 1)
void hsvToRgb(const double hsv[3], double rgb[3]);
// Moreland (2009), "Diverging Color Maps for Scientific Visualization": s in [0, 1] between two colours in
// Msh space, with a white (M = max(M1, M2, 88)) in the middle of two distinct saturated colours.
void interpolateDiverging(double s, const double rgb1[3], const double rgb2[3], double out[3]);

}  // namespace vislab::color
