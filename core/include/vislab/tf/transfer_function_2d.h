#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace vislab::tf {

// Shape of a 2D transfer-function widget.
enum class WidgetShape { Triangle, Rectangle };

// A widget of the value x gradient-magnitude transfer function (Kniss et al. 2002).
struct Widget2D {
  float intensity = 68.0f;                  // apex value I (triangle) or centre (rectangle)
  float radius = 38.0f;                     // half-width r at the top (the largest gradient magnitude)
  glm::vec4 color{0.0f, 0.8f, 0.6f, 0.3f};  // colour and peak opacity (course default)
  WidgetShape shape = WidgetShape::Triangle;
  float gradientLo = 0.0f, gradientHi = 1.0f;  // rectangle only: gradient band as fractions of the maximum
  // Third axis (Kniss et al. 2002): the widget acts only where the second directional derivative f'' / max|f''|
  // lies in [secondLo, secondHi]; the default [-1, 1] is the whole axis (a plain 2D widget).
  float secondLo = -1.0f, secondHi = 1.0f;
};

// Opacity of one widget at value v and gradient magnitude g. Triangle (docs/conventions.md#ray-casting): apex (I, 0),
// top corners (I +- r, maxMag); the half-width at g is w = r g / maxMag and the opacity is
// a max(0, 1 - |v - I| / w) (w = 0, i.e. g = 0 or r = 0: a where v = I exactly, else 0). Rectangle:
// a where |v - I| <= r and g / maxMag in [gradientLo, gradientHi], else 0. Either shape is 0 where
// maxSecond > 0 and d2 / maxSecond, clamped to [-1, 1], lies outside [secondLo, secondHi] (the third axis).
float widgetOpacity(const Widget2D& w, float v, float g, float maxMagnitude, float d2 = 0.0f, float maxSecond = 0.0f);

// The 2D TF: several widgets blended (opacities add up to at most 1, colours weighted by opacity).
struct TransferFunction2D {
  std::vector<Widget2D> widgets;  // the course default has one triangle
  glm::vec4 evaluate(float v, float g, float maxMagnitude, float d2 = 0.0f, float maxSecond = 0.0f) const;
};
TransferFunction2D courseDefault2D();

// TF2D JSON: {"widgets": [{"intensity": I, "radius": R, "color": [r, g, b, a], "shape": "triangle"|"rectangle",
// "gradient": [lo, hi], "second": [lo, hi]}]}. Throws vislab::Error(name, why).
TransferFunction2D parseTf2d(const std::string& text, const std::string& name);
std::string tf2dToJson(const TransferFunction2D& tf);
TransferFunction2D readTf2dFile(const std::string& path);

}  // namespace vislab::tf
