#include "vislab/tf/transfer_function.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "vislab/io/npy.h"
#include "vislab/util/error.h"

namespace vislab::tf {

TransferFunction1D::TransferFunction1D(std::vector<ControlPoint> points) : points_(std::move(points)) {
  points_.erase(
      std::remove_if(points_.begin(), points_.end(), [](const ControlPoint& p) { return !std::isfinite(p.value); }),
      points_.end());
  std::stable_sort(points_.begin(), points_.end(),
                   [](const ControlPoint& a, const ControlPoint& b) { return a.value < b.value; });
  for (auto& p : points_)
    for (int k = 0; k < 4; ++k) p.rgba[k] = std::isfinite(p.rgba[k]) ? std::clamp(p.rgba[k], 0.0f, 1.0f) : 0.0f;
}

TransferFunction1D TransferFunction1D::courseDefault(float minValue, float maxValue) {
  const float a = maxValue > 0.0f ? 0.0f : minValue;
  return TransferFunction1D(
      {{a, {0, 0, 0, 0}}, {a + 0.7f * (maxValue - a), {0.7f, 0.7f, 0.7f, 0.03f}}, {maxValue, {1, 1, 1, 1}}});
}

TransferFunction1D TransferFunction1D::fromHistogram(const std::vector<double>& counts, float lo, float hi) {
  if (counts.empty() || !(hi > lo)) return courseDefault(lo, hi);
  const size_t peak = static_cast<size_t>(std::max_element(counts.begin(), counts.end()) - counts.begin());
  const float bin = (hi - lo) / static_cast<float>(counts.size());
  const float start = lo + (static_cast<float>(peak) + 1.5f) * bin, span = hi - start;
  if (span <= 0) return courseDefault(lo, hi);
  return TransferFunction1D({{start, {0.1f, 0.2f, 0.6f, 0.0f}},
                             {start + 0.4f * span, {0.3f, 0.5f, 0.9f, 0.02f}},
                             {start + 0.7f * span, {0.9f, 0.8f, 0.6f, 0.1f}},
                             {hi, {1, 1, 1, 0.6f}}});
}

glm::vec4 TransferFunction1D::evaluate(float v) const {
  if (points_.empty() || std::isnan(v)) return glm::vec4(0.0f);
  if (v <= points_.front().value) return points_.front().rgba;
  if (v >= points_.back().value) return points_.back().rgba;
  const auto it =
      std::upper_bound(points_.begin(), points_.end(), v, [](float x, const ControlPoint& p) { return x < p.value; });
  const ControlPoint& b = *it;
  const ControlPoint& a = *(it - 1);
  const float t = b.value > a.value ? (v - a.value) / (b.value - a.value) : 1.0f;
  return glm::mix(a.rgba, b.rgba, t);
}

glm::vec4 TfTable::lookup(float v) const {
  if (entries.empty()) return glm::vec4(0.0f);
  const float n1 = static_cast<float>(entries.size() - 1);
  float p = hi > lo ? (v - lo) / (hi - lo) * n1 : 0.0f;
  p = std::clamp(p, 0.0f, n1);
  const int i = std::min(static_cast<int>(p),
                         static_cast<int>(entries.size()) - 2 < 0 ? 0 : static_cast<int>(entries.size()) - 2);
  if (entries.size() == 1) return entries[0];
  return glm::mix(entries[i], entries[i + 1], p - static_cast<float>(i));
}

std::pair<int, int> TfTable::entryRange(float a, float b) const {
  const float n1 = static_cast<float>(entries.size() - 1);
  auto idx = [&](float v) { return hi > lo ? std::clamp((v - lo) / (hi - lo) * n1, 0.0f, n1) : 0.0f; };
  return {static_cast<int>(std::floor(idx(a))), static_cast<int>(std::ceil(idx(b)))};
}

float TfTable::maxOpacity(float a, float b) const {
  if (entries.empty()) return 0.0f;
  const auto [i0, i1] = entryRange(a, b);
  float m = 0.0f;
  for (int i = i0; i <= i1; ++i) m = std::max(m, entries[static_cast<size_t>(i)].w);
  return m;
}

float TfTable::transparentBelow() const {
  size_t k = 0;
  while (k < entries.size() && entries[k].w <= 0.0f) ++k;
  if (k == entries.size()) return std::numeric_limits<float>::max();
  if (k == 0) return std::numeric_limits<float>::lowest();
  if (entries.size() < 2 || !(hi > lo)) return lo;
  // Entries sit at lo + i (hi - lo) / (n - 1); between two transparent entries the interpolation is 0 too.
  return lo + (hi - lo) * static_cast<float>(k - 1) / static_cast<float>(entries.size() - 1);
}

TfTable makeTable(const TransferFunction1D& tf, float lo, float hi, int n) {
  TfTable t{lo, hi, std::vector<glm::vec4>(static_cast<size_t>(std::max(n, 2)))};
  for (size_t k = 0; k < t.entries.size(); ++k)
    t.entries[k] = tf.evaluate(lo + (hi - lo) * static_cast<float>(k) / static_cast<float>(t.entries.size() - 1));
  return t;
}

TransferFunction1D parseTf(const std::string& text, const std::string& name) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(name, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("points") || !j["points"].is_array())
    throw Error(name, "a TF file is {\"points\": [[value, r, g, b, a], ...]}");
  std::vector<ControlPoint> pts;
  for (const auto& p : j["points"]) {
    if (!p.is_array() || p.size() != 5) throw Error(name, "each point is [value, r, g, b, a]");
    for (const auto& x : p)
      if (!x.is_number()) throw Error(name, "point entries must be numbers");
    pts.push_back({p[0].get<float>(), {p[1].get<float>(), p[2].get<float>(), p[3].get<float>(), p[4].get<float>()}});
  }
  if (pts.empty()) throw Error(name, "the TF has no points");
  return TransferFunction1D(std::move(pts));
}

std::string tfToJson(const TransferFunction1D& tf) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : tf.points()) pts.push_back({p.value, p.rgba.x, p.rgba.y, p.rgba.z, p.rgba.w});
  return nlohmann::json{{"points", pts}}.dump(2) + "\n";
}

TransferFunction1D readTfFile(const std::string& path) {
  const auto b = io::readFileBytes(path);
  return parseTf(std::string(b.begin(), b.end()), path);
}

}  // namespace vislab::tf
