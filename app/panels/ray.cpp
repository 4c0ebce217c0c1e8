// Ray panel: one pixel's ray plotted along t, every recorded quantity a curve (the ray inspector).
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

#include "panels/panels.h"
#include "vislab/io/npy.h"

namespace vislab::app {

namespace {
// One curve of the plot: its name, colour and the sample's value in 0..1.
struct Series {
  const char* name;
  ImU32 colour;
  float (*value)(const render::RaySample& s, const RayInspector& st);
};

float luminance(glm::vec4 c) {
  return 0.299f * c.x + 0.587f * c.y + 0.114f * c.z;
}

const std::array<Series, 8>& plotSeries() {
  static const std::array<Series, 8> series = {{
      {"value", IM_COL32(235, 235, 235, 255),
       [](const render::RaySample& s, const RayInspector& st) { return s.value / std::max(st.maxValue, 1e-6f); }},
      {"TF opacity", IM_COL32(255, 170, 60, 255),
       [](const render::RaySample& s, const RayInspector&) { return s.tf.w; }},
      {"opacity (corrected)", IM_COL32(255, 80, 80, 255),
       [](const render::RaySample& s, const RayInspector&) { return s.alpha; }},
      {"accumulated opacity", IM_COL32(80, 200, 255, 255),
       [](const render::RaySample& s, const RayInspector&) { return s.acc.w; }},
      {"accumulated colour", IM_COL32(110, 230, 110, 255),
       [](const render::RaySample& s, const RayInspector&) { return luminance(s.acc); }},
      {"gradient", IM_COL32(200, 120, 255, 255),
       [](const render::RaySample& s, const RayInspector& st) { return s.gradient / std::max(st.maxGradient, 1e-6f); }},
      {"diffuse", IM_COL32(240, 230, 90, 255),
       [](const render::RaySample& s, const RayInspector&) { return s.terms.y; }},
      {"specular", IM_COL32(180, 255, 250, 255),
       [](const render::RaySample& s, const RayInspector&) { return s.terms.z; }},
  }};
  return series;
}

ImU32 dimmed(ImU32 c) {
  return (c & 0x00FFFFFFu) | (110u << 24);  // B's curves: the same colours, fainter
}

// Maps t and a 0..1 value into the plot rectangle.
struct PlotFrame {
  ImVec2 lo, hi;
  float t0, t1;
  ImVec2 at(float t, float v) const {
    const float x = lo.x + (t - t0) / std::max(t1 - t0, 1e-6f) * (hi.x - lo.x);
    return {x, hi.y - std::clamp(v, 0.0f, 1.05f) / 1.05f * (hi.y - lo.y)};
  }
};

// The skipped spans, the iso bracket and bisection, and the stop.
void drawMarks(ImDrawList* dl, const PlotFrame& f, const render::RayTrace& tr) {
  for (const auto& sp : tr.skipped)
    dl->AddRectFilled(ImVec2(f.at(sp.from, 0).x, f.lo.y), ImVec2(f.at(sp.to, 0).x, f.hi.y), IM_COL32(90, 90, 110, 90));
  if (tr.bracketLo >= 0.0f)
    dl->AddRect(ImVec2(f.at(tr.bracketLo, 0).x, f.lo.y), ImVec2(f.at(tr.bracketHi, 0).x, f.hi.y),
                IM_COL32(255, 255, 255, 80));
  for (float t : tr.bisection)
    dl->AddLine(ImVec2(f.at(t, 0).x, f.lo.y), ImVec2(f.at(t, 0).x, f.lo.y + 8), IM_COL32(255, 255, 255, 200));
  for (const auto& m : tr.meshes)  // the surfaces met: a line in their colour, thicker the more opaque
    dl->AddLine(ImVec2(f.at(m.t, 0).x, f.lo.y), ImVec2(f.at(m.t, 0).x, f.hi.y),
                ImGui::ColorConvertFloat4ToU32(ImVec4(m.color.x / std::max(m.color.w, 1e-3f),
                                                      m.color.y / std::max(m.color.w, 1e-3f),
                                                      m.color.z / std::max(m.color.w, 1e-3f), 1.0f)),
                1.0f + 3.0f * m.color.w);
  if (tr.stop != render::RayStop::Missed)
    dl->AddLine(ImVec2(f.at(tr.stopT, 0).x, f.lo.y), ImVec2(f.at(tr.stopT, 0).x, f.hi.y), IM_COL32(255, 60, 60, 200),
                2.0f);
}

void drawCurves(ImDrawList* dl, const PlotFrame& f, const render::RayTrace& tr, const RayInspector& st, bool faint) {
  const auto& series = plotSeries();
  for (size_t k = 0; k < series.size(); ++k) {
    if (!st.shown[k] || tr.samples.size() < 2) continue;
    std::vector<ImVec2> pts;
    pts.reserve(tr.samples.size());
    for (const auto& s : tr.samples) pts.push_back(f.at(s.t, series[k].value(s, st)));
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), faint ? dimmed(series[k].colour) : series[k].colour, 0,
                    faint ? 1.0f : 1.5f);
  }
}

// The GPU's samples as dots over the CPU's curves (the quantities the GPU records: value, opacity, accumulation).
void drawGpuPoints(ImDrawList* dl, const PlotFrame& f, const RayInspector& st) {
  const auto& series = plotSeries();
  for (size_t k : {size_t(0), size_t(2), size_t(3), size_t(4)}) {
    if (!st.shown[k]) continue;
    for (const auto& s : st.gpu.samples) dl->AddCircle(f.at(s.t, series[k].value(s, st)), 2.0f, series[k].colour);
  }
}

// The sample nearest to the mouse's t: the cursor line and its numbers in a tooltip.
void hoverCursor(ImDrawList* dl, const PlotFrame& f, RayInspector& st) {
  const auto& samples = st.traces[0].samples;
  st.cursor = -1;
  if (!ImGui::IsItemHovered() || samples.empty()) return;
  const float t = f.t0 + (ImGui::GetIO().MousePos.x - f.lo.x) / std::max(f.hi.x - f.lo.x, 1.0f) * (f.t1 - f.t0);
  const auto it = std::min_element(samples.begin(), samples.end(),
                                   [t](const auto& a, const auto& b) { return std::abs(a.t - t) < std::abs(b.t - t); });
  st.cursor = static_cast<int>(it - samples.begin());
  const auto& s = *it;
  dl->AddLine(ImVec2(f.at(s.t, 0).x, f.lo.y), ImVec2(f.at(s.t, 0).x, f.hi.y), IM_COL32(255, 255, 0, 200));
  ImGui::BeginTooltip();
  ImGui::Text("sample %d  t %.3f  at (%.2f, %.2f, %.2f)", st.cursor, s.t, s.p.x, s.p.y, s.p.z);
  ImGui::Text("value %.4g  gradient %.4g%s", s.value, s.gradient, s.skippedBefore ? "  (after a skip)" : "");
  ImGui::Text("TF rgba %.3f %.3f %.3f %.3f  opacity %.4f", s.tf.x, s.tf.y, s.tf.z, s.tf.w, s.alpha);
  ImGui::Text("accumulated %.3f %.3f %.3f %.4f", s.acc.x, s.acc.y, s.acc.z, s.acc.w);
  ImGui::Text("ambient %.3f  diffuse %.3f  specular %.3f  weight %.3f", s.terms.x, s.terms.y, s.terms.z, s.weight);
  ImGui::EndTooltip();
}

void drawPlot(RayInspector& st) {
  const auto& a = st.traces[0];
  float t0 = a.t0, t1 = std::max(a.t1, a.t0 + 1e-3f);
  if (st.hasB) {
    t0 = std::min(t0, st.traces[1].t0);
    t1 = std::max(t1, st.traces[1].t1);
  }
  const ImVec2 size(ImGui::GetContentRegionAvail().x, 170.0f);
  const ImVec2 lo = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##rayplot", size);
  const PlotFrame f{lo, ImVec2(lo.x + size.x, lo.y + size.y), t0, t1};
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(f.lo, f.hi, IM_COL32(20, 20, 24, 255));
  drawMarks(dl, f, a);
  if (st.hasB) drawCurves(dl, f, st.traces[1], st, true);
  drawCurves(dl, f, a, st, false);
  if (st.hasGpu) drawGpuPoints(dl, f, st);
  dl->AddRect(f.lo, f.hi, IM_COL32(120, 120, 120, 255));
  hoverCursor(dl, f, st);
  ImGui::TextDisabled("t %.1f .. %.1f (voxels)%s", t0, t1, st.hasB ? "; faint: B" : "");
}

// The ray in 3D: the volume's box and the ray seen from 90 degrees beside the view, the skipped spans grey, the
// samples by their opacity, the plot's cursor yellow and the stop red.
void drawInset(const RayInspector& st) {
  if (st.dims.x <= 0) return;
  constexpr int kSize = 150;
  const auto cam = render::cameraFromAngles(st.dims, st.azimuth + 90.0f, std::clamp(st.elevation, -60.0f, 60.0f), 0.8f,
                                            true, kSize, kSize);
  const ImVec2 lo = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(kSize, kSize));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(lo, ImVec2(lo.x + kSize, lo.y + kSize), IM_COL32(15, 15, 18, 255));
  auto at = [&](glm::vec3 p) {
    glm::vec2 px(0.0f);
    cam.project(p, kSize, kSize, px);
    return ImVec2(lo.x + px.x + 0.5f, lo.y + px.y + 0.5f);
  };
  const glm::vec3 hi = glm::vec3(st.dims) - 1.0f;
  for (int e = 0; e < 12; ++e) {  // the box's edges: 4 along each axis
    const int axis = e / 4, a = (axis + 1) % 3, b = (axis + 2) % 3;
    glm::vec3 p(0.0f), q(0.0f);
    p[a] = q[a] = (e & 1) ? hi[a] : 0.0f;
    p[b] = q[b] = (e & 2) ? hi[b] : 0.0f;
    q[axis] = hi[axis];
    dl->AddLine(at(p), at(q), IM_COL32(110, 110, 130, 255));
  }
  const auto& tr = st.traces[0];
  const auto pos = [&](float t) { return tr.ray.origin + t * tr.ray.direction; };
  dl->AddLine(at(pos(tr.t0)), at(pos(tr.t1)), IM_COL32(200, 200, 200, 120));
  for (const auto& sp : tr.skipped) dl->AddLine(at(pos(sp.from)), at(pos(sp.to)), IM_COL32(90, 90, 110, 255), 3.0f);
  for (const auto& s : tr.samples)
    if (s.alpha > 0.0f) dl->AddCircleFilled(at(s.p), 1.5f, IM_COL32(80, 200, 255, 60 + int(195 * s.alpha)));
  for (const auto& m : tr.meshes) dl->AddCircle(at(pos(m.t)), 4.0f, IM_COL32(255, 120, 255, 255));
  if (tr.stop != render::RayStop::Missed) dl->AddCircleFilled(at(pos(tr.stopT)), 3.0f, IM_COL32(255, 60, 60, 255));
  if (st.cursor >= 0 && st.cursor < static_cast<int>(tr.samples.size()))
    dl->AddCircleFilled(at(tr.samples[st.cursor].p), 4.0f, IM_COL32(255, 255, 0, 255));
}

// The largest accumulated-opacity difference between the GPU's samples and the CPU's at the same t.
float gpuDifference(const RayInspector& st) {
  float worst = 0.0f;
  const auto& cpu = st.traces[0].samples;
  for (const auto& g : st.gpu.samples) {
    const auto it = std::min_element(cpu.begin(), cpu.end(), [&](const auto& a, const auto& b) {
      return std::abs(a.t - g.t) < std::abs(b.t - g.t);
    });
    if (it != cpu.end() && std::abs(it->t - g.t) < 1e-3f) worst = std::max(worst, std::abs(it->acc.w - g.acc.w));
  }
  return worst;
}

void drawLegend(RayInspector& st) {
  const auto& series = plotSeries();
  for (size_t k = 0; k < series.size(); ++k) {
    if (k % 2) ImGui::SameLine(190.0f);
    ImGui::PushStyleColor(ImGuiCol_Text, series[k].colour);
    ImGui::Checkbox(series[k].name, &st.shown[k]);
    ImGui::PopStyleColor();
  }
}

void drawExport(RayInspector& st) {
  auto save = [&](const std::string& path, const std::string& text) {
    try {
      io::writeFileAtomic(path, text.data(), text.size());
      st.message = "wrote " + path;
    } catch (const std::exception& e) {
      st.message = std::string("error: ") + e.what();
    }
  };
  ImGui::SetNextItemWidth(160);
  ImGui::InputText("##csv", &st.csvPath);
  ImGui::SameLine();
  if (ImGui::Button("Save CSV")) save(st.csvPath, render::rayTraceCsv(st.traces[0]));
  ImGui::SetNextItemWidth(160);
  ImGui::InputText("##json", &st.jsonPath);
  ImGui::SameLine();
  if (ImGui::Button("Save JSON")) save(st.jsonPath, render::rayTraceJson(st.traces[0]));
  if (!st.message.empty()) ImGui::TextWrapped("%s", st.message.c_str());
}
}  // namespace

void drawRayPanel(RayInspector& st) {
  if (!st.valid) {
    ImGui::TextWrapped("Hold Ctrl over the volume view: the ray under the cursor is recorded and plotted here.");
    return;
  }
  const auto& a = st.traces[0];
  ImGui::Text("pixel %d, %d of %d x %d: %zu samples", st.pixel.x, st.pixel.y, st.size.x, st.size.y, a.samples.size());
  ImGui::TextWrapped("stop: %s at t = %.2f; pixel rgba %.3f %.3f %.3f %.3f", render::rayStopName(a.stop), a.stopT,
                     a.color.x, a.color.y, a.color.z, a.color.w);
  if (st.hasB)
    ImGui::Text("B: %zu samples, stop: %s at t = %.2f", st.traces[1].samples.size(),
                render::rayStopName(st.traces[1].stop), st.traces[1].stopT);
  if (!a.skipped.empty()) ImGui::TextDisabled("%zu spans skipped (grey)", a.skipped.size());
  for (const auto& m : a.meshes)  // the surfaces composited between the samples
    ImGui::TextWrapped("surface %d at t = %.2f: rgba %.3f %.3f %.3f %.3f (premultiplied), accumulated opacity %.3f",
                       m.mesh, m.t, m.color.x, m.color.y, m.color.z, m.color.w, m.acc.w);
  if (st.hasGpu)
    ImGui::TextWrapped("GPU (circles): %zu samples, stop: %s at t = %.2f; largest accumulated-opacity difference %.4f",
                       st.gpu.samples.size(), render::rayStopName(st.gpu.stop), st.gpu.stopT, gpuDifference(st));
  drawPlot(st);
  drawLegend(st);
  drawInset(st);
  drawExport(st);
}

}  // namespace vislab::app
