// The Keyframes panel: the animation's transport and time, Add key, presets, the tracks and their keys.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "panels/panels.h"
#include "settings/animation.h"
#include "settings/raycaster_fields.h"
#include "settings/view_fields.h"
#include "vislab/render/settings_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

namespace {
void transport(AnimationSettings& a, double length) {
  if (ImGui::Button("|<")) a.time = 0.0f;
  ImGui::SameLine();
  if (ImGui::Button(a.playing ? "Pause" : "Play")) {
    a.playing = !a.playing;
    if (a.playing && a.time >= length) a.time = 0.0f;  // once more from the start
  }
  ImGui::SameLine();
  if (ImGui::Button(">|")) a.time = static_cast<float>(length);
  ImGui::SameLine();
  ImGui::Text("%.2f s of %.2f s", a.time, length);
  fields::Field<AnimationSettings> time = fields::row(animationFields(), "time");
  time.max = std::max(length, 0.1);  // the row's label and help, over this animation
  fieldWidget(time, a);
  drawRows(animationFields(), a, {"duration", "loop"});
}

void buttons(KeyframesRequests& req) {
  req.addKey = ImGui::Button("Add key");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "A key at this time for every setting changed since the last key (the first press marks where the "
        "animation starts). Move the time, change the camera, the TF, the step ... and add the next key.");
  ImGui::SameLine();
  req.orbit = ImGui::Button("Orbit 360");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("A full turn of the volume camera about +z over the duration.");
  ImGui::SameLine();
  req.clear = ImGui::Button("Clear");
}

void sweepRow(KeyframesEditor& e, KeyframesRequests& req) {
  const auto keys = keyframeSweepKeys();
  if (e.sweepRow < 0)  // the zoom first: its default range (0.5 to 2) zooms out and in
    for (size_t i = 0; i < keys.size(); ++i)
      if (keys[i].first == "raycaster.zoom") e.sweepRow = static_cast<int>(i);
  e.sweepRow = std::clamp(e.sweepRow, 0, static_cast<int>(keys.size()) - 1);
  if (ImGui::BeginCombo("sweep", keys[static_cast<size_t>(e.sweepRow)].second.c_str())) {
    for (int i = 0; i < static_cast<int>(keys.size()); ++i)
      if (ImGui::Selectable(keys[static_cast<size_t>(i)].second.c_str(), i == e.sweepRow)) e.sweepRow = i;
    ImGui::EndCombo();
  }
  ImGui::InputFloat2("from, to", e.sweepRange);
  req.sweep = ImGui::Button("Add sweep");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("That setting from the first value to the second over the duration.");
}

// One track: its interpolation, and each key with a button to go there and one to delete it.
void trackRows(AnimationTrack& tr, int i, AnimationSettings& a, KeyframesRequests& req) {
  ImGui::PushID(i);
  char head[160];
  std::snprintf(head, sizeof head, "%s (%zu keys)###track", tr.key.c_str(), tr.keys.size());
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (ImGui::TreeNode(head)) {
    drawRows(animationTrackFields(), tr, {"interp", "ease"});
    bool moved = false;
    for (int k = 0; k < static_cast<int>(tr.keys.size()); ++k) {
      AnimationKey& key = tr.keys[static_cast<size_t>(k)];
      ImGui::PushID(k);
      if (ImGui::SmallButton("go")) a.time = static_cast<float>(key.time);
      ImGui::SameLine();
      if (ImGui::SmallButton("x")) req.removeTrack = i, req.removeKey = k;
      ImGui::SameLine();
      ImGui::SetNextItemWidth(64.0f);
      moved |= fieldWidget(animationKeyFields(), "time", key);
      ImGui::SameLine();
      const std::string v = key.value.size() > 32 ? key.value.substr(0, 29) + "..." : key.value;
      ImGui::TextUnformatted(v.c_str());
      ImGui::PopID();
    }
    if (moved)  // a key dragged past its neighbour takes its place in time order
      std::stable_sort(tr.keys.begin(), tr.keys.end(), [](const auto& x, const auto& y) { return x.time < y.time; });
    ImGui::TreePop();
  }
  ImGui::PopID();
}
}  // namespace

std::vector<std::pair<std::string, std::string>> keyframeSweepKeys() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& f : raycasterFields())
    if (f.kind == fields::Kind::Float && f.index < 0) out.emplace_back(std::string("raycaster.") + f.key, f.label);
  for (const auto& f : render::renderFields())
    if (f.kind == fields::Kind::Float && f.index < 0 && f.has(fields::kImage))
      out.emplace_back(std::string("raycaster.") + f.key, f.label);
  return out;
}

KeyframesRequests drawKeyframesPanel(AnimationSettings& a, KeyframesEditor& e) {
  KeyframesRequests req;
  transport(a, animationLength(a));
  buttons(req);
  sweepRow(e, req);
  ImGui::Separator();
  if (a.tracks.empty())
    ImGui::TextWrapped("No keys yet. `vislab animate --session S.json --out movie.mp4` renders the keys headless.");
  for (int i = 0; i < static_cast<int>(a.tracks.size()); ++i) trackRows(a.tracks[static_cast<size_t>(i)], i, a, req);
  return req;
}

}  // namespace vislab::app
