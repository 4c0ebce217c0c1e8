// The Timeline panel: a series' frames as a slider with the cached ones marked under it, the transport buttons,
// the rate and what happens at the end.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "panels/panels.h"
#include "settings/raycaster_fields.h"
#include "settings/view_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

namespace {
// "t = 2000 s" in the series' unit (frame numbers where it names none).
std::string timeText(const io::VolumeSeries& s, int k) {
  char b[64];
  std::snprintf(b, sizeof b, "t = %g%s%s", s.frames[static_cast<size_t>(k)].time, s.timeUnit.empty() ? "" : " ",
                s.timeUnit.c_str());
  return b;
}

// A strip as wide as the slider: a tick per frame read and held, the shown frame brighter.
void cachedStrip(const TimelineStatus& st, int count) {
  const float w = ImGui::CalcItemWidth(), h = 6.0f;
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(at, ImVec2(at.x + w, at.y + h), IM_COL32(60, 60, 60, 255));
  const float cell = w / static_cast<float>(std::max(1, count));
  for (int k : st.cached) {
    const float x = at.x + cell * static_cast<float>(k);
    dl->AddRectFilled(ImVec2(x, at.y), ImVec2(x + std::max(1.0f, cell - 1.0f), at.y + h),
                      k == st.shown ? IM_COL32(120, 200, 255, 255) : IM_COL32(70, 130, 180, 255));
  }
  ImGui::Dummy(ImVec2(w, h));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("frames read and held (%zu); the brighter one is shown", st.cached.size());
}

void transport(TimelineSettings& t, RaycasterSettings& rs, int last) {
  if (ImGui::Button("|<")) rs.frame = 0;
  ImGui::SameLine();
  if (ImGui::Button("<")) rs.frame = std::max(0, rs.frame - 1);
  ImGui::SameLine();
  if (ImGui::Button(t.playing ? "Pause" : "Play")) {
    t.playing = !t.playing;
    if (t.playing && t.mode == PlayMode::Once && rs.frame >= last) rs.frame = 0;  // once more from the start
  }
  ImGui::SameLine();
  if (ImGui::Button(">")) rs.frame = std::min(last, rs.frame + 1);
  ImGui::SameLine();
  if (ImGui::Button(">|")) rs.frame = last;
}
}  // namespace

void drawTimelinePanel(TimelineSettings& t, RaycasterSettings& rs, const TimelineStatus& st) {
  if (!st.series) {
    ImGui::TextWrapped(
        "No series is loaded. In the Raycaster panel's file field (or --volume): a 4D NIfTI, a numbered pattern "
        "such as run/rho_%%04d.vti, a glob such as run/*.vti, a ParaView .pvd or a VTK .series file.");
    return;
  }
  const io::VolumeSeries& s = *st.series;
  const int last = static_cast<int>(s.size()) - 1;
  transport(t, rs, last);
  fields::Field<RaycasterSettings> frame = fields::row(raycasterFields(), "frame");
  frame.max = last;  // the row's label and help, over this series' frames
  fieldWidget(frame, rs);
  cachedStrip(st, last + 1);
  ImGui::Text("%s   (frame %d of %d)", timeText(s, std::clamp(rs.frame, 0, last)).c_str(), rs.frame + 1, last + 1);
  const bool held = std::find(st.cached.begin(), st.cached.end(), rs.frame) != st.cached.end();
  if (st.shown != rs.frame && st.shown >= 0 && !held)  // a held frame is on screen by the view's next update
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "reading frame %d (%s): showing frame %d", rs.frame,
                       timeText(s, std::clamp(rs.frame, 0, last)).c_str(), st.shown);
  drawRows(timelineFields(), t, {"framesPerSecond", "mode"});
  fieldWidget(raycasterFields(), "seriesRange", rs);
  if (st.rangeScan >= 0.0f)
    ImGui::TextDisabled("scanning the frames for their range: %.0f%% (the frames read so far meanwhile)",
                        100.0f * st.rangeScan);
}

}  // namespace vislab::app
