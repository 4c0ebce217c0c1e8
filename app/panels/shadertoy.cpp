#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>

#include "panels/panels.h"

namespace vislab::app {

namespace {
// One widget per annotation (@range, @choice, @direction, @color, @toggle).
bool annotationWidgets(ShadertoySettings& s, const std::vector<glsl::Annotation>& as) {
  bool toggled = false;
  for (const auto& a : as) {
    if (a.kind == glsl::AnnotationKind::Toggle) {
      bool on = s.toggles.count(a.name) ? s.toggles[a.name] : true;
      if (ImGui::Checkbox(a.name.c_str(), &on)) {
        s.toggles[a.name] = on;
        toggled = true;
      }
      continue;
    }
    auto& v = s.uniforms[a.name];
    if (v.size() != a.defaults.size()) v = a.defaults;
    const int n = static_cast<int>(v.size());
    switch (a.kind) {
      case glsl::AnnotationKind::Range:
        if (a.type == "int") {
          int x = static_cast<int>(v[0]);
          if (ImGui::SliderInt(a.name.c_str(), &x, static_cast<int>(a.min), static_cast<int>(a.max))) v[0] = static_cast<float>(x);
        } else {
          ImGui::SliderScalarN(a.name.c_str(), ImGuiDataType_Float, v.data(), n, &a.min, &a.max, "%.4g");
        }
        break;
      case glsl::AnnotationKind::Choice: {
        int x = static_cast<int>(v[0]);
        std::string items;
        for (const auto& c : a.choices) items += c + '\0';
        if (ImGui::Combo(a.name.c_str(), &x, items.c_str())) v[0] = static_cast<float>(x);
        break;
      }
      case glsl::AnnotationKind::Direction:
        if (ImGui::DragFloat3(a.name.c_str(), v.data(), 0.01f, -1.0f, 1.0f)) {
          const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
          if (len > 1e-6f)
            for (float& x : v) x /= len;
        }
        break;
      case glsl::AnnotationKind::Color:
        if (n == 3) ImGui::ColorEdit3(a.name.c_str(), v.data());
        else ImGui::ColorEdit4(a.name.c_str(), v.data());
        break;
      default: break;
    }
  }
  return toggled;
}
}  // namespace

ShadertoyRequests drawShadertoyPanel(ShadertoySettings& s, const ShadertoyStatus& status) {
  const std::string& currentError = status.error;
  ShadertoyRequests r;
  ImGui::InputText("file", &s.file);
  helpMarker("A ShaderToy-style shader: it defines mainImage(out vec4 fragColor, in vec2 fragCoord). It reloads when saved.");
  if (ImGui::Button("Load")) r.loadFile = true;
  ImGui::SameLine();
  const char* builtins[] = {"shaders/shadertoy/compositing.glsl", "shaders/shadertoy/lighting.glsl",
                            "shaders/shadertoy/combined.glsl"};
  if (ImGui::BeginCombo("##builtin", "course shaders", ImGuiComboFlags_NoPreview)) {
    for (const char* b : builtins)
      if (ImGui::Selectable(b)) {
        s.file = b;
        r.loadFile = true;
      }
    ImGui::EndCombo();
  }
  if (ImGui::Button(s.paused ? "Play" : "Pause")) s.paused = !s.paused;
  ImGui::SameLine();
  if (ImGui::Button("Reset time")) r.resetTime = true;
  ImGui::SameLine();
  if (ImGui::Button("Step")) s.time += 1.0f / 60.0f;
  ImGui::DragFloat("iTime", &s.time, 0.01f, 0.0f, 1e6f, "%.2f s");
  if (status.annotations && !status.annotations->empty()) {
    ImGui::TextDisabled("annotated uniforms:");
    r.togglesChanged = annotationWidgets(s, *status.annotations);
  }
  if (status.inspected)
    ImGui::Text("pixel under the cursor: %.0f %.0f %.0f %.0f", status.pixel.x, status.pixel.y, status.pixel.z, status.pixel.w);
  howItWorks(helpText("ShaderToy"));
  if (ImGui::TreeNode("Show generated source")) {
    ImGui::BeginChild("gensrc", ImVec2(0, 200), true, ImGuiWindowFlags_HorizontalScrollbar);
    ImGui::TextUnformatted(status.generatedSource.c_str());
    ImGui::EndChild();
    ImGui::TreePop();
  }
  if (!currentError.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", currentError.c_str());
    ImGui::PopStyleColor();
  }
  return r;
}

bool drawShaderLogPanel(const std::vector<gl::ShaderLogEntry>& log, const std::vector<std::string>& failing) {
  const bool rebuild = ImGui::Button("Rebuild all");
  if (failing.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.5f, 0.9f, 0.5f, 1.0f), "all programs OK");
  }
  for (const auto& f : failing) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "failing: %s", f.c_str());
  ImGui::BeginChild("shaderlog", ImVec2(0, 140), true);
  for (auto it = log.rbegin(); it != log.rend(); ++it) {
    ImGui::PushStyleColor(ImGuiCol_Text, it->ok ? ImVec4(0.7f, 0.9f, 0.7f, 1.0f) : ImVec4(1.0f, 0.5f, 0.45f, 1.0f));
    ImGui::TextWrapped("[%.1fs] %s: %s", it->time, it->program.c_str(), it->message.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::EndChild();
  howItWorks(helpText("Shader log"));
  return rebuild;
}

}  // namespace vislab::app
