#include <imgui.h>
#include <imgui_stdlib.h>

#include "panels/panels.h"

namespace vislab::app {

ShadertoyRequests drawShadertoyPanel(ShadertoySettings& s, const std::string& currentError) {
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
  ImGui::DragFloat("iTime", &s.time, 0.01f, 0.0f, 1e6f, "%.2f s");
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
  return rebuild;
}

}  // namespace vislab::app
