// ParaView presets: parsing, writing, and the lookup of vtkColorTransferFunction (VTK 9.2, the version of
// ParaView 5.11) and vtkPiecewiseFunction re-derived from their documented behaviour.
#include "vislab/color/paraview_preset.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include <nlohmann/json.hpp>

#include "vislab/io/npy.h"
#include "vislab/util/error.h"

namespace vislab::color {

using json = nlohmann::json;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kWhite[3] = {0.9505, 1.0, 1.089};  // D65, 2 degree observer (vtkMath's reference white)

double toLinear(double c) {  // sRGB decoding (IEC 61966-2-1)
  return c > 0.04045 ? std::pow((c + 0.055) / 1.055, 2.4) : c / 12.92;
}
double toSrgb(double c) {
  return c > 0.0031308 ? 1.055 * std::pow(c, 1.0 / 2.4) - 0.055 : 12.92 * c;
}
double labF(double t) {
  return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0;
}
double labFInverse(double f) {
  const double t = f * f * f;
  return t > 0.008856 ? t : (f - 16.0 / 116.0) / 7.787;
}

void labToMsh(const double lab[3], double msh[3]) {
  msh[0] = std::sqrt(lab[0] * lab[0] + lab[1] * lab[1] + lab[2] * lab[2]);
  msh[1] = msh[0] > 0.001 ? std::acos(lab[0] / msh[0]) : 0.0;
  msh[2] = msh[1] > 0.001 ? std::atan2(lab[2], lab[1]) : 0.0;
}
void mshToLab(const double msh[3], double lab[3]) {
  lab[0] = msh[0] * std::cos(msh[1]);
  lab[1] = msh[0] * std::sin(msh[1]) * std::cos(msh[2]);
  lab[2] = msh[0] * std::sin(msh[1]) * std::sin(msh[2]);
}
// The smallest unsigned angle between two hues.
double angleDiff(double a, double b) {
  double d = std::fabs(a - b);
  while (d >= 2.0 * kPi) d -= 2.0 * kPi;
  return d > kPi ? 2.0 * kPi - d : d;
}
// A hue for an unsaturated end that keeps the perceived change constant (Moreland 2009, section 4).
double adjustHue(const double msh[3], double unsatM) {
  if (msh[0] >= unsatM - 0.1) return msh[2];
  const double spin = msh[1] * std::sqrt(unsatM * unsatM - msh[0] * msh[0]) / (msh[0] * std::sin(msh[1]));
  return msh[2] > -0.3 * kPi ? msh[2] + spin : msh[2] - spin;
}

// Where x falls in the node list (stride values per node, x first): the interval (i - 1, i] with x <= node i,
// as vtkColorTransferFunction walks it; -1 below the first node, n past the last.
int intervalOf(const std::vector<double>& nodes, size_t stride, double x) {
  const int n = static_cast<int>(nodes.size() / stride);
  if (n == 0 || x < nodes[0]) return -1;
  if (x > nodes[(n - 1) * stride]) return n;
  int i = 0;
  while (i < n && x > nodes[i * stride]) ++i;
  return i;
}

// vtkPiecewiseFunction's and vtkColorTransferFunction's shaping of s in [0, 1] by the lower node's midpoint
// and sharpness (0.5, 0: linear).
double shapeMidpoint(double s, double midpoint) {
  midpoint = std::clamp(midpoint, 0.00001, 0.99999);
  return s < midpoint ? 0.5 * s / midpoint : 0.5 + 0.5 * (s - midpoint) / (1.0 - midpoint);
}
double hermite(double s, double a, double b, double sharpness) {
  if (s < 0.5)
    s = 0.5 * std::pow(s * 2.0, 1.0 + 10.0 * sharpness);
  else if (s > 0.5)
    s = 1.0 - 0.5 * std::pow((1.0 - s) * 2.0, 1.0 + 10.0 * sharpness);
  const double ss = s * s, sss = ss * s;
  const double h1 = 2 * sss - 3 * ss + 1, h2 = -2 * sss + 3 * ss, h3 = sss - 2 * ss + s, h4 = sss - ss;
  const double t = (1.0 - sharpness) * (b - a);
  return h1 * a + h2 * b + h3 * t + h4 * t;
}

void interpolateColor(PresetSpace space, double s, const double a[3], const double b[3], double out[3]) {
  switch (space) {
    case PresetSpace::Step:
      std::copy(b, b + 3, out);
      return;
    case PresetSpace::Hsv: {  // HSVWrap off: hue straight from one end to the other
      double h1[3], h2[3], h[3];
      rgbToHsv(a, h1);
      rgbToHsv(b, h2);
      for (int j = 0; j < 3; ++j) h[j] = (1 - s) * h1[j] + s * h2[j];
      hsvToRgb(h, out);
      return;
    }
    case PresetSpace::Lab: {
      double l1[3], l2[3], l[3];
      rgbToLab(a, l1);
      rgbToLab(b, l2);
      for (int j = 0; j < 3; ++j) l[j] = (1 - s) * l1[j] + s * l2[j];
      labToRgb(l, out);
      return;
    }
    case PresetSpace::Diverging:
      interpolateDiverging(s, a, b, out);
      return;
    case PresetSpace::Rgb:
      for (int j = 0; j < 3; ++j) out[j] = (1 - s) * a[j] + s * b[j];
      return;
  }
}

Rgb toRgb(const double c[3]) {
  return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
}

Rgb categoricalColor(const Preset& p, double x) {
  for (size_t k = 0; k < p.annotations.size(); ++k) {
    const std::string& a = p.annotations[k];
    char* end = nullptr;
    const double v = std::strtod(a.c_str(), &end);
    const bool numeric = end != a.c_str() && *end == '\0';
    if (numeric && v == x) return p.indexedColors[k % p.indexedColors.size()];
  }
  if (p.annotations.empty() && x >= 0.0 && x == std::floor(x))  // no annotations: value k takes colour k
    return p.indexedColors[static_cast<size_t>(x) % p.indexedColors.size()];
  return p.nanColor;
}

std::vector<double> numbers(const json& j, const std::string& where) {
  if (!j.is_array()) throw Error(where, "expected a list of numbers");
  std::vector<double> out;
  out.reserve(j.size());
  for (const auto& v : j) {
    if (!v.is_number()) throw Error(where, "expected a list of numbers");
    out.push_back(v.get<double>());
  }
  return out;
}

Rgb rgbOf(const std::vector<double>& v, size_t i) {
  auto c = [](double x) { return static_cast<float>(std::clamp(x, 0.0, 1.0)); };
  return {c(v[i]), c(v[i + 1]), c(v[i + 2])};
}

// Sorts nodes of `stride` values by x, keeping the order of equal x (two nodes at one x make a step).
void sortNodes(std::vector<double>& v, size_t stride) {
  std::vector<std::vector<double>> nodes;
  for (size_t i = 0; i + stride <= v.size(); i += stride) nodes.emplace_back(v.begin() + i, v.begin() + i + stride);
  std::stable_sort(nodes.begin(), nodes.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
  v.clear();
  for (const auto& n : nodes) v.insert(v.end(), n.begin(), n.end());
}

void readAnnotations(const json& o, const std::string& where, Preset& p) {
  if (o.contains("IndexedColors")) {
    const auto c = numbers(o["IndexedColors"], where + ": IndexedColors");
    if (c.size() % 3 != 0) throw Error(where + ": IndexedColors", "is not a list of r, g, b triples");
    for (size_t i = 0; i < c.size(); i += 3) p.indexedColors.push_back(rgbOf(c, i));
  }
  if (!o.contains("Annotations")) return;
  const json& a = o["Annotations"];
  if (!a.is_array() || a.size() % 2 != 0) throw Error(where + ": Annotations", "is not a list of value, label pairs");
  for (size_t i = 0; i < a.size(); i += 2) {
    auto text = [](const json& x) { return x.is_string() ? x.get<std::string>() : x.dump(); };
    p.annotations.push_back(text(a[i]));
    p.annotationLabels.push_back(text(a[i + 1]));
  }
}

Preset presetFrom(const json& o, size_t index) {
  const std::string where = "preset " + std::to_string(index + 1);
  if (!o.is_object()) throw Error(where, "is not an object");
  Preset p;
  p.name = o.contains("Name") && o["Name"].is_string() ? o["Name"].get<std::string>()
                                                       : "preset " + std::to_string(index + 1);
  const std::string named = where + " ('" + p.name + "')";
  if (o.contains("ColorSpace") && o["ColorSpace"].is_string())
    p.space = presetSpaceFromName(o["ColorSpace"].get<std::string>(), named);
  if (o.contains("RGBPoints")) p.rgbPoints = numbers(o["RGBPoints"], named + ": RGBPoints");
  if (p.rgbPoints.size() % 4 != 0) throw Error(named + ": RGBPoints", "is not a list of x, r, g, b quadruples");
  if (o.contains("Points")) p.points = numbers(o["Points"], named + ": Points");
  if (p.points.size() % 4 != 0)
    throw Error(named + ": Points", "is not a list of x, a, midpoint, sharpness quadruples");
  if (o.contains("NanColor")) {
    const auto c = numbers(o["NanColor"], named + ": NanColor");
    if (c.size() < 3) throw Error(named + ": NanColor", "needs r, g, b");
    p.nanColor = rgbOf(c, 0);
  }
  readAnnotations(o, named, p);
  if (p.rgbPoints.empty() && p.indexedColors.empty()) throw Error(named, "has neither RGBPoints nor IndexedColors");
  for (size_t i = 0; i < p.rgbPoints.size(); ++i)
    if (i % 4 != 0) p.rgbPoints[i] = std::clamp(p.rgbPoints[i], 0.0, 1.0);
  sortNodes(p.rgbPoints, 4);
  sortNodes(p.points, 4);
  return p;
}
}  // namespace

void rgbToLab(const double rgb[3], double lab[3]) {
  const double r = toLinear(rgb[0]), g = toLinear(rgb[1]), b = toLinear(rgb[2]);
  const double xyz[3] = {r * 0.4124 + g * 0.3576 + b * 0.1805, r * 0.2126 + g * 0.7152 + b * 0.0722,
                         r * 0.0193 + g * 0.1192 + b * 0.9505};
  const double fx = labF(xyz[0] / kWhite[0]), fy = labF(xyz[1] / kWhite[1]), fz = labF(xyz[2] / kWhite[2]);
  lab[0] = 116.0 * fy - 16.0;
  lab[1] = 500.0 * (fx - fy);
  lab[2] = 200.0 * (fy - fz);
}

void labToRgb(const double lab[3], double rgb[3]) {
  const double fy = (lab[0] + 16.0) / 116.0, fx = lab[1] / 500.0 + fy, fz = fy - lab[2] / 200.0;
  const double x = kWhite[0] * labFInverse(fx), y = kWhite[1] * labFInverse(fy), z = kWhite[2] * labFInverse(fz);
  rgb[0] = toSrgb(x * 3.2406 + y * -1.5372 + z * -0.4986);
  rgb[1] = toSrgb(x * -0.9689 + y * 1.8758 + z * 0.0415);
  rgb[2] = toSrgb(x * 0.0557 + y * -0.2040 + z * 1.0570);
  const double m = std::max({rgb[0], rgb[1], rgb[2]});
  for (int j = 0; j < 3; ++j) rgb[j] = std::max(0.0, m > 1.0 ? rgb[j] / m : rgb[j]);
}

void rgbToHsv(const double c[3], double hsv[3]) {
  const double mx = std::max({c[0], c[1], c[2]}), mn = std::min({c[0], c[1], c[2]});
  hsv[2] = mx;
  hsv[1] = mx > 0.0 ? (mx - mn) / mx : 0.0;
  if (!(hsv[1] > 0.0)) {
    hsv[0] = 0.0;
    return;
  }
  const double d = mx - mn;
  double h = c[0] == mx ? (c[1] - c[2]) / d : c[1] == mx ? 2.0 + (c[2] - c[0]) / d : 4.0 + (c[0] - c[1]) / d;
  h /= 6.0;
  hsv[0] = h < 0.0 ? h + 1.0 : h;
}

void hsvToRgb(const double hsv[3], double rgb[3]) {
  // The fully saturated colour of the hue (piecewise linear around the hexagon), then saturation and value.
  const double h = hsv[0] * 6.0;
  const double r = std::clamp(std::fabs(h - 3.0) - 1.0, 0.0, 1.0);
  const double g = std::clamp(2.0 - std::fabs(h - 2.0), 0.0, 1.0);
  const double b = std::clamp(2.0 - std::fabs(h - 4.0), 0.0, 1.0);
  const double full[3] = {r, g, b};
  for (int j = 0; j < 3; ++j) rgb[j] = (hsv[1] * full[j] + (1.0 - hsv[1])) * hsv[2];
}

void interpolateDiverging(double s, const double rgb1[3], const double rgb2[3], double out[3]) {
  double lab1[3], lab2[3], m1[3], m2[3];
  rgbToLab(rgb1, lab1);
  rgbToLab(rgb2, lab2);
  labToMsh(lab1, m1);
  labToMsh(lab2, m2);
  if (m1[1] > 0.05 && m2[1] > 0.05 && angleDiff(m1[2], m2[2]) > 0.33 * kPi) {  // a white in between
    const double mid = std::max({m1[0], m2[0], 88.0});
    double* white = s < 0.5 ? m2 : m1;
    white[0] = mid;
    white[1] = 0.0;
    white[2] = 0.0;
    s = s < 0.5 ? 2.0 * s : 2.0 * s - 1.0;
  }
  if (m1[1] < 0.05 && m2[1] > 0.05)
    m1[2] = adjustHue(m2, m1[0]);
  else if (m2[1] < 0.05 && m1[1] > 0.05)
    m2[2] = adjustHue(m1, m2[0]);
  const double m[3] = {(1 - s) * m1[0] + s * m2[0], (1 - s) * m1[1] + s * m2[1], (1 - s) * m1[2] + s * m2[2]};
  double lab[3];
  mshToLab(m, lab);
  labToRgb(lab, out);
}

PresetSpace presetSpaceFromName(const std::string& name, const std::string& where) {
  std::string n;
  for (char c : name) n += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (n == "rgb") return PresetSpace::Rgb;
  if (n == "hsv") return PresetSpace::Hsv;
  if (n == "lab" || n == "cielab") return PresetSpace::Lab;
  if (n == "diverging") return PresetSpace::Diverging;
  if (n == "step") return PresetSpace::Step;
  throw Error(where + ": ColorSpace '" + name + "'", "unknown; ParaView writes RGB, HSV, Lab, Diverging or Step");
}

const char* presetSpaceName(PresetSpace s) {
  static constexpr const char* kNames[] = {"RGB", "HSV", "Lab", "Diverging", "Step"};
  static_assert(std::size(kNames) == static_cast<size_t>(PresetSpace::Step) + 1, "a name per value, in order");
  return kNames[static_cast<int>(s)];
}

std::vector<Preset> parsePresets(const std::string& text, const std::string& name) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(name, std::string("not JSON: ") + e.what());
  }
  if (j.is_object()) j = json::array({j});
  if (!j.is_array() || j.empty()) throw Error(name, "expected a list of presets (ParaView's Choose Preset > Export)");
  std::vector<Preset> out;
  for (size_t i = 0; i < j.size(); ++i) {
    try {
      out.push_back(presetFrom(j[i], i));
    } catch (const Error& e) {
      throw Error(name, e.what());
    }
  }
  return out;
}

std::vector<Preset> readPresetFile(const std::string& path) {
  const auto bytes = io::readFileBytes(path);
  return parsePresets(std::string(bytes.begin(), bytes.end()), path);
}

const Preset& findPreset(const std::vector<Preset>& presets, std::string_view name, const std::string& file) {
  for (const auto& p : presets)
    if (p.name == name) return p;
  std::string names;
  for (size_t i = 0; i < presets.size() && i < 12; ++i) names += (i ? ", " : "") + presets[i].name;
  if (presets.size() > 12) names += ", ... (--list prints all " + std::to_string(presets.size()) + ")";
  throw Error(file + ": preset '" + std::string(name) + "'", "not in the file; it has " + names);
}

std::string presetsToJson(const std::vector<Preset>& presets) {
  json out = json::array();
  for (const auto& p : presets) {
    json o = {{"Name", p.name}, {"ColorSpace", presetSpaceName(p.space)}};
    if (!p.rgbPoints.empty()) o["RGBPoints"] = p.rgbPoints;
    if (!p.points.empty()) o["Points"] = p.points;
    o["NanColor"] = {p.nanColor.r, p.nanColor.g, p.nanColor.b};
    if (!p.indexedColors.empty()) {
      json c = json::array();
      for (const auto& x : p.indexedColors) c.insert(c.end(), {x.r, x.g, x.b});
      o["IndexedColors"] = c;
    }
    if (!p.annotations.empty()) {
      json a = json::array();
      for (size_t k = 0; k < p.annotations.size(); ++k) a.insert(a.end(), {p.annotations[k], p.annotationLabels[k]});
      o["Annotations"] = a;
    }
    out.push_back(o);
  }
  return out.dump(2) + "\n";
}

Rgb presetColorAt(const Preset& p, double x) {
  if (p.categorical()) return categoricalColor(p, x);
  if (std::isnan(x) || p.rgbPoints.empty()) return p.nanColor;
  const auto& v = p.rgbPoints;
  const int n = static_cast<int>(v.size() / 4);
  const int i = intervalOf(v, 4, x);
  if (i <= 0) return rgbOf(v, 1);  // below the first node, or on it
  if (i >= n) return rgbOf(v, (n - 1) * 4 + 1);
  const double x1 = v[(i - 1) * 4], x2 = v[i * 4];
  const double s = x2 != x1 ? (x - x1) / (x2 - x1) : 0.0;
  const double a[3] = {v[(i - 1) * 4 + 1], v[(i - 1) * 4 + 2], v[(i - 1) * 4 + 3]};
  const double b[3] = {v[i * 4 + 1], v[i * 4 + 2], v[i * 4 + 3]};
  double out[3];
  interpolateColor(p.space, s, a, b, out);
  for (double& c : out) c = std::clamp(c, 0.0, 1.0);
  return toRgb(out);
}

double presetOpacityAt(const Preset& p, double x) {
  const auto& v = p.points;
  const int n = static_cast<int>(v.size() / 4);
  if (n == 0) return 1.0;
  const int i = intervalOf(v, 4, x);
  if (i <= 0) return v[1];
  if (i >= n) return v[(n - 1) * 4 + 1];
  const double x1 = v[(i - 1) * 4], x2 = v[i * 4], a = v[(i - 1) * 4 + 1], b = v[i * 4 + 1];
  const double midpoint = v[(i - 1) * 4 + 2], sharpness = v[(i - 1) * 4 + 3];
  const double s = shapeMidpoint(x2 != x1 ? (x - x1) / (x2 - x1) : 0.0, midpoint);
  if (sharpness > 0.99) return s < 0.5 ? a : b;
  if (sharpness < 0.01) return (1 - s) * a + s * b;
  return std::clamp(hermite(s, a, b, sharpness), std::min(a, b), std::max(a, b));
}

std::vector<Rgb> presetTable(const Preset& p, int n) {
  if (p.categorical()) return p.indexedColors;
  n = std::max(n, 2);
  std::vector<Rgb> out(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) out[k] = presetColorAt(p, p.lo() + (p.hi() - p.lo()) * k / (n - 1));
  return out;
}

Preset presetFromTable(const std::string& name, const std::vector<Rgb>& colors, double lo, double hi) {
  Preset p;
  p.name = name;
  const size_t n = colors.size();
  for (size_t k = 0; k < n; ++k) {
    const double x = n > 1 ? lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(n - 1) : lo;
    p.rgbPoints.insert(p.rgbPoints.end(), {x, colors[k].r, colors[k].g, colors[k].b});
  }
  return p;
}

}  // namespace vislab::color
