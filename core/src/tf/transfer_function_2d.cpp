#include "vislab/tf/transfer_function_2d.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "vislab/io/npy.h"
#include "vislab/util/error.h"

namespace vislab::tf {

float widgetOpacity(const Widget2D& w, float v, float g, float maxMagnitude, float d2, float maxSecond) {
  if (maxSecond > 0.0f && (w.secondLo > -1.0f || w.secondHi < 1.0f)) {
    const float n = std::clamp(d2 / maxSecond, -1.0f, 1.0f);  // beyond the axis' scale counts as its end
    if (n < w.secondLo || n > w.secondHi) return 0.0f;
  }
  const float a = std::clamp(w.color.w, 0.0f, 1.0f);
  if (w.shape == WidgetShape::Rectangle) {
    const float gn = maxMagnitude > 0 ? g / maxMagnitude : 0.0f;
    return std::fabs(v - w.intensity) <= w.radius && gn >= w.gradientLo && gn <= w.gradientHi ? a : 0.0f;
  }
  // Kniss et al. 2002 triangle: half-width grows linearly with the gradient magnitude.
  const float half = maxMagnitude > 0 ? std::max(w.radius, 0.0f) * g / maxMagnitude : 0.0f;
  const float d = std::fabs(v - w.intensity);
  if (half <= 0.0f) return d == 0.0f ? a : 0.0f;
  return a * std::max(0.0f, 1.0f - d / half);
}

glm::vec4 TransferFunction2D::evaluate(float v, float g, float maxMagnitude, float d2, float maxSecond) const {
  glm::vec3 color(0.0f);
  float alpha = 0.0f;
  for (const auto& w : widgets) {
    const float a = widgetOpacity(w, v, g, maxMagnitude, d2, maxSecond);
    color += a * glm::vec3(w.color);
    alpha += a;
  }
  if (alpha <= 0.0f) return glm::vec4(0.0f);
  return glm::vec4(color / alpha, std::min(alpha, 1.0f));
}

TransferFunction2D courseDefault2D() {
  return TransferFunction2D{{Widget2D{}}};
}

TransferFunction2D parseTf2d(const std::string& text, const std::string& name) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(name, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("widgets") || !j["widgets"].is_array())
    throw Error(name, "a TF2D file is {\"widgets\": [{\"intensity\": I, \"radius\": R, \"color\": [r, g, b, a]}]}");
  TransferFunction2D tf;
  for (const auto& w : j["widgets"]) {
    if (!w.is_object() || !w.contains("intensity") || !w["intensity"].is_number() || !w.contains("radius") ||
        !w["radius"].is_number() || !w.contains("color") || !w["color"].is_array() || w["color"].size() != 4)
      throw Error(name, "each widget needs a number intensity and radius, and color [r, g, b, a]");
    Widget2D x;
    x.intensity = w["intensity"].get<float>();
    x.radius = std::max(0.0f, w["radius"].get<float>());
    for (int k = 0; k < 4; ++k) {
      if (!w["color"][k].is_number()) throw Error(name, "color entries must be numbers");
      x.color[k] = std::clamp(w["color"][k].get<float>(), 0.0f, 1.0f);
    }
    if (w.contains("shape") && w["shape"] == "rectangle") x.shape = WidgetShape::Rectangle;
    if (w.contains("gradient") && w["gradient"].is_array() && w["gradient"].size() == 2 &&
        w["gradient"][0].is_number() && w["gradient"][1].is_number()) {
      x.gradientLo = w["gradient"][0].get<float>();
      x.gradientHi = w["gradient"][1].get<float>();
    }
    if (w.contains("second") && w["second"].is_array() && w["second"].size() == 2 && w["second"][0].is_number() &&
        w["second"][1].is_number()) {
      x.secondLo = std::clamp(w["second"][0].get<float>(), -1.0f, 1.0f);
      x.secondHi = std::clamp(w["second"][1].get<float>(), -1.0f, 1.0f);
    }
    tf.widgets.push_back(x);
  }
  return tf;
}

std::string tf2dToJson(const TransferFunction2D& tf) {
  nlohmann::json ws = nlohmann::json::array();
  for (const auto& w : tf.widgets)
    ws.push_back({{"intensity", w.intensity},
                  {"radius", w.radius},
                  {"color", {w.color.x, w.color.y, w.color.z, w.color.w}},
                  {"shape", w.shape == WidgetShape::Rectangle ? "rectangle" : "triangle"},
                  {"gradient", {w.gradientLo, w.gradientHi}},
                  {"second", {w.secondLo, w.secondHi}}});
  return nlohmann::json{{"widgets", ws}}.dump(2) + "\n";
}

TransferFunction2D readTf2dFile(const std::string& path) {
  const auto b = io::readFileBytes(path);
  return parseTf2d(std::string(b.begin(), b.end()), path);
}

}  // namespace vislab::tf
