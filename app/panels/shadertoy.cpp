#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "panels/panels.h"
#include "settings/shadertoy_fields.h"
#include "vislab/glsl/preprocess.h"
#include "vislab/glsl/webgl_differences.h"
#include "vislab/io/npy.h"
#include "widgets/field_widget.h"
#include "widgets/file_browser.h"

namespace vislab::app {

namespace {
// One widget per annotation (@range, @choice, @direction, @color, @toggle); @setting ones say what they follow.
bool annotationWidgets(ShadertoySettings& s, const std::vector<glsl::Annotation>& as) {
  bool toggled = false;
  for (const auto& a : as) {
    if (a.kind == glsl::AnnotationKind::Setting) {  // driven by the Compositing / Lighting panels
      ImGui::TextDisabled("%s follows %s", a.name.c_str(), a.setting.c_str());
      helpMarker(
          "A // @setting annotation: the value comes from the render setting of that name, which the "
          "Compositing and Lighting panels edit for the ray casters too.");
      continue;
    }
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
          if (ImGui::SliderInt(a.name.c_str(), &x, static_cast<int>(a.min), static_cast<int>(a.max)))
            v[0] = static_cast<float>(x);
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
        if (n == 3)
          ImGui::ColorEdit3(a.name.c_str(), v.data());
        else
          ImGui::ColorEdit4(a.name.c_str(), v.data());
        break;
      default:
        break;
    }
  }
  return toggled;
}
// The pass inspector: which pass the view shows, the invalid-pixel marks and counts, every pass's floats under
// the cursor.
void drawPassInspector(ShadertoySettings& s, const ShadertoyStatus& st) {
  if (s.shownPass != 0 || s.markInvalid) ImGui::SetNextItemOpen(true, ImGuiCond_Once);  // a session that uses it
  if (!ImGui::TreeNode("Pass inspector")) return;
  drawRows(shadertoyFields(), s, {"shownPass", "markInvalid"});
  if (s.markInvalid) {
    ImGui::Text("NaN %zu  Inf %zu  < 0: %zu  > 1: %zu pixels", st.nanPixels, st.infPixels, st.belowPixels,
                st.abovePixels);
    if (ImGui::IsItemHovered() && s.shownPass == 0 && st.nanPixels > 0)
      ImGui::SetTooltip("%s", glsl::imageNanNote(st.nanIn).c_str());
  }
  for (const auto& p : st.passValues)
    ImGui::Text("%-9s %.4g %.4g %.4g %.4g", p.pass.c_str(), p.value.x, p.value.y, p.value.z, p.value.w);
  if (st.passValues.empty()) ImGui::TextDisabled("hover the view: each pass's value at that pixel");
  ImGui::TextDisabled("pause and Step to follow a feedback buffer frame by frame");
  ImGui::TreePop();
}

// One iChannel: its source and ShaderToy's sampler settings.
void channelWidgets(int k, ChannelSettings& c) {
  ImGui::PushID(k);
  ImGui::AlignTextToFramePadding();
  ImGui::Text("iChannel%d", k);
  ImGui::SameLine();
  fieldWidget(channelFields(), "source", c);
  if (c.source == ChannelSource::Image) ImGui::InputText("PNG / JPEG", &c.file);
  if (c.source == ChannelSource::Audio) ImGui::InputText("sound file", &c.file);
  if (c.source == ChannelSource::Video) ImGui::InputText("video file", &c.file);
  if (c.source == ChannelSource::Cubemap) {
    ImGui::InputText("cubemap", &c.file);
    helpMarker(
        "A cross picture (4 x 3 or 3 x 4 squares), a folder of px nx py ny pz nz pictures, or the first of "
        "shadertoy.com's six files (name.jpg, name_1.jpg .. name_5.jpg: +x, -x, +y, -y, +z, -z).");
  }
  if (c.source != ChannelSource::None) {
    ImGui::SetNextItemWidth(90);
    fieldWidget(channelFields(), "filter", c);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    fieldWidget(channelFields(), "repeat", c);
    if (c.source == ChannelSource::Image || c.source == ChannelSource::Video) fieldWidget(channelFields(), "vflip", c);
  }
  ImGui::PopID();
}

std::string resolve(const std::string& root, const std::string& file) {
  const std::filesystem::path p(file);
  return p.is_absolute() || root.empty() ? file : (std::filesystem::path(root) / p).string();
}

// Each compiler message at its line: the line's number and text, then the message in red under it.
void drawLineMessages(const std::vector<glsl::LineMessage>& messages, const std::string& text) {
  if (messages.empty()) return;
  std::vector<std::string> lines;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find('\n', start), text.size());
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  for (const auto& m : messages) {
    const std::string code = m.line >= 1 && m.line <= static_cast<int>(lines.size()) ? lines[m.line - 1] : "";
    ImGui::TextDisabled("%4d | %s", m.line, code.c_str());
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::Indent(40.0f);
    ImGui::TextWrapped("%s", m.message.c_str());
    ImGui::Unindent(40.0f);
    ImGui::PopStyleColor();
  }
}

// The built-in editor: the shader's text, Ctrl+S (or Save) writes it and the hot reload picks it up; the
// compiler's messages for this file are shown at their lines below the text.
void editorWidgets(const ShadertoySettings& s, const ShadertoyStatus& status, ShaderEditorState& ed) {
  const std::string path = resolve(status.shaderRoot, s.file);
  followFile(ed, s.file, path);  // an outside edit reloads an unedited text, or is named as a conflict
  drawLineMessages(glsl::messagesForFile(status.error, s.file), ed.text);
  if (ed.scrollToError) {  // the messages in view, however many panels stand above
    ImGui::SetScrollHereY(0.5f);
    ed.scrollToError = false;
  }
  if (ImGui::InputTextMultiline("##source", &ed.text, ImVec2(-1, 220), ImGuiInputTextFlags_AllowTabInput))
    ed.dirty = true;
  const bool focused = ImGui::IsItemActive() || ImGui::IsItemFocused();
  const ImGuiIO& io = ImGui::GetIO();
  const bool ctrlS =
      focused && io.KeyCtrl && ImGui::IsKeyPressed('S');  // the GLFW backend indexes keys by GLFW code ('S')
  if (ImGui::Button(ed.dirty ? "Save (Ctrl+S) *" : "Save (Ctrl+S)") || ctrlS) saveEditor(ed, path);
  ImGui::SameLine();
  if (ImGui::Button("Revert")) ed.file.clear();  // read again next frame
  if (ed.conflict) {
    if (ImGui::Button("Keep my text (overwrite the file)")) saveEditor(ed, path, true);
    ImGui::SameLine();
    if (ImGui::Button("Take the file's text")) takeDiskText(ed);
  }
  if (!ed.message.empty()) ImGui::TextWrapped("%s", ed.message.c_str());
}
// The shader file, the course shaders, and the clock (play, pause, reset, step, iTime).
void drawFileAndClock(ShadertoySettings& s, ShadertoyRequests& r, float& time, ShaderEditorState& ed) {
  // The field is a draft: the shader changes on Enter or Load, not at every keystroke of a path being typed.
  if (!ed.fileTyping) ed.fileDraft = s.file;  // follows the settings (undo, a session, the course shaders)
  const bool entered = ImGui::InputText("file", &ed.fileDraft, ImGuiInputTextFlags_EnterReturnsTrue);
  ed.fileTyping = ImGui::IsItemActive();
  helpMarker(
      "A ShaderToy-style shader: it defines mainImage(out vec4 fragColor, in vec2 fragCoord). Enter or Load opens "
      "it; it reloads when saved.");
  const bool browsed = browseButton("shader", ed.fileDraft, ed.browseFolder, {".glsl", ".frag", ".json"});
  ImGui::SameLine();
  if (ImGui::Button("Load") || entered || browsed) {
    s.file = ed.fileDraft;
    r.loadFile = true;
  }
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
  if (ImGui::Button("Step")) time += 1.0f / 60.0f;
  ShadertoySettings clock;  // the live clock is the model's (time); the row gives its label, range and help
  clock.time = time;
  if (fieldWidget(shadertoyFields(), "time", clock)) time = clock.time;
}

// Cube A: a mainCubemap() pass drawn into the six faces of a cube map after the buffers.
void drawCubeWidgets(ShadertoySettings& s) {
  if (s.cubeA.enabled) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::TreeNode("Cube A (cubemap pass)")) return;
  ImGui::PushID(200);
  fieldWidget(passFields(), "enabled", s.cubeA);
  if (s.cubeA.enabled) {
    ImGui::InputText("shader", &s.cubeA.file);
    fieldWidget(shadertoyFields(), "cubeSize", s);
    ImGui::Indent();
    for (int k = 0; k < 4; ++k) channelWidgets(k, s.cubeA.channels[k]);
    ImGui::Unindent();
  }
  ImGui::PopID();
  helpMarker(
      "mainCubemap(out vec4 fragColor, in vec2 fragCoord, in vec3 rayOri, in vec3 rayDir) runs for each texel of "
      "the six faces (+x, -x, +y, -y, +z, -z) with rayDir the direction whose lookup finds that texel, as on "
      "shadertoy.com. A channel bound to Cube A reads it as a samplerCube (its own previous faces in Cube A).");
  ImGui::TreePop();
}

// The image pass's channels and the Buffer passes A..D, each with its channels; open at start where a
// session binds something.
void drawPassWidgets(ShadertoySettings& s) {
  const bool anyChannel = std::any_of(s.channels.begin(), s.channels.end(),
                                      [](const ChannelSettings& c) { return c.source != ChannelSource::None; });
  const bool anyBuffer = std::any_of(s.buffers.begin(), s.buffers.end(), [](const BufferPass& b) { return b.enabled; });
  if (anyChannel) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (ImGui::TreeNode("Channels (iChannel0..3)")) {
    for (int k = 0; k < 4; ++k) channelWidgets(k, s.channels[k]);
    helpMarker(
        "What each iChannel reads: a PNG, the current colormap (256 x 1), the live 2D field (values mapped to "
        "0..1 by the colormap's range), the loaded volume (a sampler3D, values mapped to 0..1), or a "
        "Buffer pass. iChannelResolution holds their sizes. Filter, wrap and vflip as on shadertoy.com.");
    ImGui::TreePop();
  }
  if (anyBuffer) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (ImGui::TreeNode("Buffers A..D (multi-pass)")) {
    for (int i = 0; i < 4; ++i) {
      ImGui::PushID(100 + i);
      auto& b = s.buffers[i];
      const std::string name = std::string("Buffer ") + static_cast<char>('A' + i);
      ImGui::Checkbox(name.c_str(), &b.enabled);
      if (b.enabled) {
        ImGui::InputText("shader", &b.file);
        ImGui::Indent();
        for (int k = 0; k < 4; ++k) channelWidgets(k, b.channels[k]);
        ImGui::Unindent();
      }
      ImGui::PopID();
    }
    helpMarker(
        "Each enabled buffer runs its own mainImage() into a float target before the image, in the order "
        "A..D. A channel bound to a buffer reads its latest output: this frame's for buffers drawn "
        "before, the previous frame's for itself and those after (feedback).");
    ImGui::TreePop();
  }
  drawCubeWidgets(s);
}
// Where the shader means something else on shadertoy.com (its WebGL) than here, one line each, in amber.
void drawWebglNotes(const ShadertoyStatus& status) {
  if (!status.webglNotes || status.webglNotes->empty()) return;
  const std::string title = "WebGL differences (" + std::to_string(status.webglNotes->size()) + ")###webgl";
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!ImGui::TreeNode(title.c_str())) return;
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.75f, 0.3f, 1.0f));
  for (const auto& n : *status.webglNotes) ImGui::TextWrapped("%s", n.c_str());
  ImGui::PopStyleColor();
  helpMarker(
      "Constructs whose result differs between shadertoy.com (WebGL 2 through ANGLE) and desktop OpenGL: "
      "the shader may draw here what it does not draw there. Each line says what to write instead.");
  ImGui::TreePop();
}

}  // namespace

ShadertoyRequests drawShadertoyPanel(ShadertoySettings& s, const ShadertoyStatus& status, ShaderEditorState& editor,
                                     float& time) {
  const std::string& currentError = status.error;
  ShadertoyRequests r;
  drawFileAndClock(s, r, time, editor);
  if (status.annotations && !status.annotations->empty()) {
    ImGui::TextDisabled("annotated uniforms:");
    r.togglesChanged = annotationWidgets(s, *status.annotations);
  }
  if (status.inspected)
    ImGui::Text("pixel under the cursor: %.0f %.0f %.0f %.0f", status.pixel.x, status.pixel.y, status.pixel.z,
                status.pixel.w);
  drawPassInspector(s, status);
  drawPassWidgets(s);
  if (status.error != editor.lastError) {  // a new compile error: open the editor to show it at its line
    editor.lastError = status.error;
    if (!status.error.empty()) ImGui::SetNextItemOpen(true);
    editor.scrollToError = !status.error.empty();
  }
  if (ImGui::TreeNode("Editor")) {
    editorWidgets(s, status, editor);
    ImGui::TreePop();
  }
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
  drawWebglNotes(status);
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
