#pragma once
// The ImGui widget of a settings-table row (vislab/util/fields.h): its label, range and tooltip come from the
// row, so a panel states only which rows it shows and where.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <span>
#include <string_view>

#include "vislab/util/fields.h"

namespace vislab::app {

void helpMarker(const char* text);  // panels/common.cpp

// Draws row f of s: a checkbox (Bool), a combo of the enum's labels, a slider over the row's range
// (logarithmic where the range spans two decades), a drag for unbounded rows, a colour editor for colours,
// then the help marker. True when the value changed.
template <typename S>
bool fieldWidget(const fields::Field<S>& f, S& s) {
  fields::Value v = f.get(s);
  bool changed = false;
  const float lo = static_cast<float>(f.min), hi = static_cast<float>(f.max);
  const bool unbounded = f.max - f.min > 1e4;
  const bool logarithmic = f.has(fields::kLogarithmic) || (f.min > 0.0 && f.max / f.min >= 100.0);
  const ImGuiSliderFlags sliderFlags = (logarithmic ? ImGuiSliderFlags_Logarithmic : 0) | ImGuiSliderFlags_AlwaysClamp;
  switch (f.kind) {
    case fields::Kind::Bool: {
      bool b = v.v[0] != 0.0;
      changed = ImGui::Checkbox(f.label, &b);
      v.v[0] = b;
      break;
    }
    case fields::Kind::Enum: {
      int i = static_cast<int>(v.v[0]);
      const auto& labels = f.names->labels.empty() ? f.names->names : f.names->labels;
      if (ImGui::BeginCombo(f.label, f.names->count() > i && i >= 0 ? labels[i] : "?")) {
        for (int k = 0; k < f.names->count(); ++k)
          if (ImGui::Selectable(labels[k], k == i)) i = k, changed = true;
        ImGui::EndCombo();
      }
      v.v[0] = i;
      break;
    }
    case fields::Kind::Int: {
      int i = static_cast<int>(v.v[0]);
      changed = unbounded ? ImGui::DragInt(f.label, &i, 1.0f, static_cast<int>(f.min), static_cast<int>(f.max))
                          : ImGui::SliderInt(f.label, &i, static_cast<int>(f.min), static_cast<int>(f.max), "%d",
                                             sliderFlags);
      v.v[0] = i;
      break;
    }
    case fields::Kind::Float: {
      float x = static_cast<float>(v.v[0]);
      // An unbounded drag moves by 0.5% of the value's size a pixel (at least 0.005): fine near 0, fast far out.
      const float speed = 0.005f * std::max(std::abs(x), 1.0f);
      changed = unbounded ? ImGui::DragFloat(f.label, &x, speed, lo, hi, "%.4g", ImGuiSliderFlags_AlwaysClamp)
                          : ImGui::SliderFloat(f.label, &x, lo, hi, "%.3g", sliderFlags);
      v.v[0] = x;
      break;
    }
    default: {
      float x[4] = {};
      for (int k = 0; k < v.n; ++k) x[k] = static_cast<float>(v.v[k]);
      const std::string_view name = f.name;
      const bool colour =
          lo == 0.0f && hi == 1.0f && (name.ends_with("Color") || name == "color" || name == "background");
      if (colour && v.n == 3)
        changed = ImGui::ColorEdit3(f.label, x);
      else if (colour)
        changed = ImGui::ColorEdit4(f.label, x, ImGuiColorEditFlags_AlphaBar);
      else if (v.n == 3)
        changed = ImGui::DragFloat3(f.label, x, 0.01f, lo, hi, "%.3g", ImGuiSliderFlags_AlwaysClamp);
      else
        changed = ImGui::DragFloat4(f.label, x, 0.01f, lo, hi, "%.3g", ImGuiSliderFlags_AlwaysClamp);
      for (int k = 0; k < v.n; ++k) v.v[k] = x[k];
      break;
    }
  }
  if (f.help && *f.help) helpMarker(f.help);
  if (changed) {
    bool clamped = false;
    f.set(s, fields::clampValue(f, v, clamped));
  }
  return changed;
}

// The row `name` of table (fields::row: an error when it has none) as its widget.
template <typename S>
bool fieldWidget(std::span<const fields::Field<S>> table, std::string_view name, S& s) {
  return fieldWidget(fields::row(table, name), s);
}

// The rows named, in that order, as their widgets: true when any changed.
template <typename S>
bool drawRows(std::span<const fields::Field<S>> table, S& s, std::initializer_list<std::string_view> names) {
  bool changed = false;
  for (std::string_view n : names) changed |= fieldWidget(table, n, s);
  return changed;
}

}  // namespace vislab::app
