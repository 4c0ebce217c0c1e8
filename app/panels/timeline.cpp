// The Timeline panel: the frames of the series the view shows (a volume series, or a recorded 2D series in the 2D
// views) as a slider with the held ones marked under it, the transport buttons, the rate and what happens at the end.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "panels/panels.h"
#include "settings/raycaster_fields.h"
#include "settings/view_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

namespace {
// "t = 2000 s" in the series' unit (the frame's number where it has no times).
std::string timeText(const TimelineStatus& st, int k) {
  char b[64];
  const double t = static_cast<size_t>(k) < st.times.size() ? st.times[static_cast<size_t>(k)] : k;
  std::snprintf(b, sizeof b, "%s%g%s%s", st.unit == "step" ? "step " : "t = ", t,
                st.unit.empty() || st.unit == "step" ? "" : " ", st.unit == "step" ? "" : st.unit.c_str());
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

void transport(TimelineSettings& t, int& frame, int last) {
  if (ImGui::Button("|<")) frame = 0;
  ImGui::SameLine();
  if (ImGui::Button("<")) frame = std::max(0, frame - 1);
  ImGui::SameLine();
  if (ImGui::Button(t.playing ? "Pause" : "Play")) {
    t.playing = !t.playing;
    if (t.playing && t.mode == PlayMode::Once && frame >= last) frame = 0;  // once more from the start
  }
  ImGui::SameLine();
  if (ImGui::Button(">")) frame = std::min(last, frame + 1);
  ImGui::SameLine();
  if (ImGui::Button(">|")) frame = last;
}
}  // namespace

void drawTimelineStrip(TimelineSettings& t, int& frame, const TimelineStatus& st) {
  const int last = std::max(0, static_cast<int>(st.times.size()) - 1);
  transport(t, frame, last);
  // The frame rows' labels and help (raycaster.frame, simulation.replayFrame), over this series' frames.
  if (st.volume) {
    fields::Field<RaycasterSettings> row = fields::row(raycasterFields(), "frame");
    row.max = last;
    RaycasterSettings rs;
    rs.frame = frame;
    if (fieldWidget(row, rs)) frame = rs.frame;
  } else {
    fields::Field<SimulationSettings> row = fields::row(simulationFields(), "replayFrame");
    row.max = last;
    SimulationSettings s;
    s.replayFrame = frame;
    if (fieldWidget(row, s)) frame = s.replayFrame;
  }
  cachedStrip(st, last + 1);
  ImGui::Text("%s   (frame %d of %d)", timeText(st, std::clamp(frame, 0, last)).c_str(), frame + 1, last + 1);
}

void drawTimelinePanel(TimelineSettings& t, int& frame, const TimelineStatus& st, RaycasterSettings* rs) {
  if (st.times.empty()) {
    ImGui::TextWrapped(st.volume ? "No series is loaded. In the Raycaster panel's file field (or --volume): a 4D NIfTI "
                                   "or NRRD, a DICOM series in time, a numbered pattern such as run/rho_%%04d.vti, a "
                                   "glob such as run/*.vti, a ParaView .pvd or a VTK .series file."
                                 : "No recording is replayed. File > Open a folder that `vislab smoke --every K --out "
                                   "DIR/` wrote, or a (T, H, W) .npy (or --replay DIR); the volume view plays "
                                   "volume series.");
    return;
  }
  ImGui::TextDisabled("%s: %s", st.volume ? "volume series" : "2D recording", st.source.c_str());
  drawTimelineStrip(t, frame, st);
  const int last = static_cast<int>(st.times.size()) - 1;
  const bool held = std::find(st.cached.begin(), st.cached.end(), frame) != st.cached.end();
  if (st.shown != frame && st.shown >= 0 && !held)  // a held frame is on screen by the view's next update
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "reading frame %d (%s): showing frame %d", frame,
                       timeText(st, std::clamp(frame, 0, last)).c_str(), st.shown);
  drawRows(timelineFields(), t, {"framesPerSecond", "mode"});
  if (!rs) return;
  fieldWidget(raycasterFields(), "seriesRange", *rs);
  if (st.rangeScan >= 0.0f)
    ImGui::TextDisabled("scanning the frames for their range: %.0f%% (the frames read so far meanwhile)",
                        100.0f * st.rangeScan);
}

}  // namespace vislab::app
