// The view window: the picture, and what is drawn over it (isolines, the probe, the shared cursor, the wipe,
// the A / B labels).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "settings/raycaster_fields.h"
#include "shell/lab_shell.h"
#include "shell/panel_table.h"
#include "vislab/color/colormap.h"
#include "vislab/isolines/polyline.h"
#include "vislab/render/view_annotations.h"

namespace vislab::app {

bool volumeAnnotations(Lab& lab, int w, int h, render::Overlay& out) {
  const RaycasterSettings& rs = lab.state().a().raycaster;
  const VolumeScene* sc = lab.views(Side::A).volume().pipeline().scene();
  if (lab.state().view != ViewKind::Volume || !sc || (!rs.showOrientation && !rs.showScaleBar)) return false;
  const render::VolumeCamera cam = volumeCamera(rs, sc->volume.geometry, sc->volume.dims, w, h);
  const bool anatomical = sc->volume.geometry.anatomical;
  out = {};
  auto add = [&](const render::Overlay& o) {
    out.lines.insert(out.lines.end(), o.lines.begin(), o.lines.end());
    out.labels.insert(out.labels.end(), o.labels.begin(), o.labels.end());
  };
  if (rs.showOrientation) add(render::orientationMarker(cam, anatomical, w, h));
  if (rs.showScaleBar) add(render::scaleBar(cam, anatomical, w, h));
  return true;
}

namespace {
// Value labels along one level's lines; toScreen maps grid points to the screen.
template <typename ToScreen>
void drawIsolineLabels(const std::vector<isolines::Polyline>& lines, float value, ImU32 col, glm::vec2 scale,
                       ToScreen toScreen) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  const ImVec2 ts = ImGui::CalcTextSize(text);
  for (const auto& lp :
       isolines::placeLabels(lines, 4.0f * ts.x / scale.x, 1.2f * ts.x / scale.x, 1.4f * ts.y / scale.y)) {
    const ImVec2 at = toScreen(lp.center);
    dl->AddRectFilled(ImVec2(at.x - ts.x / 2 - 2, at.y - ts.y / 2), ImVec2(at.x + ts.x / 2 + 2, at.y + ts.y / 2),
                      IM_COL32(0, 0, 0, 160), 3.0f);
    dl->AddText(ImVec2(at.x - ts.x / 2, at.y - ts.y / 2), col, text);
  }
}

// Grid positions of one side's 2D view on the screen: sample (x, y) is the centre of texel (x, y); the image's y
// runs down. begin() clips the draw list to the picture (and the wipe's half); false when nothing is visible.
struct GridScreen {
  ImVec2 origin;
  glm::ivec4 vp;
  float fbH;
  glm::vec2 scale;
  GridScreen(const Field2DView& view, int gw, int gh, ImVec2 o)
      : origin(o),
        vp(view.viewport()),
        fbH(static_cast<float>(view.target().height())),
        scale(vp.z / static_cast<float>(std::max(gw, 1)), vp.w / static_cast<float>(std::max(gh, 1))) {}
  ImVec2 operator()(glm::vec2 p) const {
    return ImVec2(origin.x + vp.x + (p.x + 0.5f) * scale.x, origin.y + fbH - vp.y - (p.y + 0.5f) * scale.y);
  }
  bool begin(ImVec2 clipMin, ImVec2 clipMax) const {
    const ImVec2 a(std::max(clipMin.x, origin.x + vp.x), std::max(clipMin.y, origin.y + fbH - vp.y - vp.w));
    const ImVec2 b(std::min(clipMax.x, origin.x + vp.x + vp.z), std::min(clipMax.y, origin.y + fbH - vp.y));
    if (a.x >= b.x || a.y >= b.y) return false;
    ImGui::GetWindowDrawList()->PushClipRect(a, b, true);
    return true;
  }
};

// One side's stitched isolines over its 2D view image (ImGui draw list: any width, labels). origin is where
// that side's picture starts on screen; clip limits the drawing (the wipe's half).
void drawIsolineOverlay(const FieldFrame& f, const Field2DView& view, const ViewSettings& vs, ImVec2 origin,
                        ImVec2 clipMin, ImVec2 clipMax) {
  if (f.isoLines.empty() || f.shown.empty()) return;
  const IsolineSettings& is = vs.isolines;
  const GridScreen toScreen(view, f.shown.width, f.shown.height, origin);
  const glm::vec2 scale = toScreen.scale;
  if (!toScreen.begin(clipMin, clipMax)) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const auto& table = f.table;
  std::vector<ImVec2> pts;
  for (size_t k = 0; k < f.isoLines.size(); ++k) {
    const color::Rgb c = is.colorByValue ? color::mapValue(f.mapping, table, f.isoLevels[k].value) : is.color;
    const ImU32 col = ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f));
    for (const auto& line : f.isoLines[k]) {
      pts.clear();
      for (const auto& p : line.points) pts.push_back(toScreen(p));
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), col, line.closed ? ImDrawFlags_Closed : 0,
                      is.lineWidth);
    }
    if (is.labels) drawIsolineLabels(f.isoLines[k], f.isoLevels[k].value, col, scale, toScreen);
  }
  dl->PopClipRect();
}

// A colour of the colormap for a speed, over [0, the frame's largest speed].
ImU32 speedColour(const FieldFrame& f, float speed) {
  const color::Rgb c = speedColor(f, speed);
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 0.95f));
}

// The glyphs (vector::makeGlyphs: placement, length mode and outline as the settings say), coloured by the speed.
void drawGlyphs(const FieldFrame& f, const VectorSettings& s, const GridScreen& at) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (const vector::Glyph& g : glyphsOf(s, f)) {
    const ImU32 col = speedColour(f, g.speed);
    const vector::GlyphOutline shape = vector::glyphOutline(g, s.glyphKind);
    if (shape.hasLine) dl->AddLine(at(shape.line[0]), at(shape.line[1]), col, 1.5f);
    if (shape.hasTriangle)
      dl->AddTriangleFilled(at(shape.triangle[0]), at(shape.triangle[1]), at(shape.triangle[2]), col);
  }
}

// A pathline's particle as a dot at its head; trails wider than a pixel as overlay lines, fading from transparent at
// their oldest point to opaque at the newest (one-pixel trails are drawn into the view's picture).
void drawParticles(const FieldFrame& f, const VectorSettings& s, const GridScreen& at) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const glm::dvec2 size(f.velocity.width, f.velocity.height);
  if (s.lineWidth > 1.0f) {
    std::vector<glm::vec2> segs;
    std::vector<glm::vec4> colors;
    particleSegments(f, segs, colors);
    for (size_t k = 0; k + 1 < segs.size(); k += 2)
      dl->AddLine(at(segs[k]), at(segs[k + 1]), IM_COL32(255, 220, 120, static_cast<int>(255.0f * colors[k + 1].w)),
                  s.lineWidth);
  }
  for (const auto& t : f.particles.trails()) {
    const size_t n = t.points.size();
    if (s.particles == vector::ParticleMode::Pathlines && n > 0) {
      const glm::dvec2 p = t.points.back();
      dl->AddCircleFilled(at(glm::vec2(p - glm::floor((p + 0.5) / size) * size)), 2.0f, IM_COL32(255, 220, 120, 255));
    }
  }
}

// Streamlines wider than a pixel as overlay polylines (one-pixel lines are drawn into the view's picture):
// the frame's wrapped, simplified segments joined back into pieces where one ends where the next begins.
void drawWideStreamlines(const FieldFrame& f, const VectorSettings& s, const GridScreen& at) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const auto& v = f.streamlineSpeeds;
  if ((s.speedColor || s.speedWidth) && v.size() == f.streamlineSegments.size()) {  // segment by segment
    for (size_t k = 0; k + 1 < v.size(); k += 2) {
      const float speed = 0.5f * (v[k] + v[k + 1]);
      const float width =
          s.speedWidth && f.maxSpeed > 0.0f ? s.lineWidth * (0.25f + 0.75f * speed / f.maxSpeed) : s.lineWidth;
      dl->AddLine(at(f.streamlineSegments[k]), at(f.streamlineSegments[k + 1]),
                  s.speedColor ? speedColour(f, speed) : IM_COL32(255, 255, 255, 200), width);
    }
    return;
  }
  std::vector<ImVec2> piece;
  auto flush = [&] {
    if (piece.size() > 1)
      dl->AddPolyline(piece.data(), static_cast<int>(piece.size()), IM_COL32(255, 255, 255, 200), 0, s.lineWidth);
    piece.clear();
  };
  const auto& seg = f.streamlineSegments;
  for (size_t k = 0; k + 1 < seg.size(); k += 2) {
    if (k == 0 || seg[k] != seg[k - 1]) {
      flush();
      piece.push_back(at(seg[k]));
    }
    piece.push_back(at(seg[k + 1]));
  }
  flush();
}

// The rake (its line and seeds) or the clicked seed points, where the Streamlines panel seeds so.
void drawSeeds(const VectorSettings& s, const vector::VectorGrid& v, const GridScreen& at) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImU32 col = IM_COL32(120, 255, 160, 255);
  if (s.seeding == SeedMode::Rake) dl->AddLine(at({s.rakeX0, s.rakeY0}), at({s.rakeX1, s.rakeY1}), col, 1.5f);
  for (const glm::vec2 p : seedsOf(s, v)) dl->AddCircle(at(p), 3.0f, col, 8, 1.5f);
}

// The glyphs, wide streamlines and particles of one side over its 2D view.
void drawVectorOverlay(const FieldFrame& f, const Field2DView& view, const ViewSettings& vs, ImVec2 origin,
                       ImVec2 clipMin, ImVec2 clipMax) {
  const VectorSettings& s = vs.vectors;
  const bool particles = s.particles != vector::ParticleMode::Off;
  const bool wide = s.streamlines && s.lineWidth > 1.0f;
  const bool seeds = s.streamlines && (s.seeding == SeedMode::Rake || s.seeding == SeedMode::Points);
  if ((!s.glyphs && !particles && !wide && !seeds) || f.velocity.empty()) return;
  const GridScreen at(view, f.velocity.width, f.velocity.height, origin);
  if (!at.begin(clipMin, clipMax)) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  if (wide) drawWideStreamlines(f, s, at);
  if (s.glyphs) drawGlyphs(f, s, at);
  if (particles) drawParticles(f, s, at);
  if (seeds) drawSeeds(s, f.velocity, at);
  dl->PopClipRect();
}

// What is drawn over one side's 2D view: isolines, glyphs, streamlines.
void drawFieldOverlays(const FieldFrame& f, const Field2DView& view, const ViewSettings& vs, ImVec2 origin,
                       ImVec2 clipMin, ImVec2 clipMax) {
  drawIsolineOverlay(f, view, vs, origin, clipMin, clipMax);
  drawVectorOverlay(f, view, vs, origin, clipMin, clipMax);
}

// Both sides' isolines over the 2D view, each clipped to its part of the picture.
void drawIsolines(Lab& lab, ImVec2 origin, ImVec2 avail) {
  if (lab.state().view != ViewKind::Field2D) return;
  const ImVec2 end(origin.x + avail.x, origin.y + avail.y);
  const auto& c = lab.state().compare;
  const auto& fa = lab.model.frames[0];
  const auto& fb = lab.model.frames[1];
  const ViewSettings& a = lab.state().a();
  const ViewSettings& b = lab.state().b();
  if (!comparing(lab)) {
    drawFieldOverlays(fa, lab.views(Side::A).field2d(), a, origin, origin, end);
  } else if (c.layout == CompareLayout::SideBySide) {
    const float half = 0.5f * avail.x;
    const ImVec2 mid(origin.x + half, origin.y);
    drawFieldOverlays(fa, lab.views(Side::A).field2d(), a, origin, origin, ImVec2(mid.x, end.y));
    drawFieldOverlays(fb, lab.views(Side::B).field2d(), b, mid, mid, end);
  } else if (c.layout == CompareLayout::Wipe) {
    const float x = origin.x + c.wipe * avail.x;
    drawFieldOverlays(fa, lab.views(Side::A).field2d(), a, origin, origin, ImVec2(x, end.y));
    drawFieldOverlays(fb, lab.views(Side::B).field2d(), b, origin, ImVec2(x, origin.y), end);
  } else if (c.layout == CompareLayout::Flicker) {
    const bool showB = CompareView::flickerShowsB(c, lab.model.clock);
    drawFieldOverlays(showB ? fb : fa, lab.views(showB ? Side::B : Side::A).field2d(), showB ? b : a, origin, origin,
                      end);
  }
}

// The 2D view's or height plot's grid cell under the cursor, or false.
bool hoveredCell(Lab& lab, const ViewInput& in, glm::vec2& cell) {
  const ViewKind view = lab.state().view;
  const int n = lab.model.solver.dim();
  if (view == ViewKind::Field2D) return lab.views(Side::A).field2d().cellAt(in.mouse, n, n, cell);
  if (!lab.views(Side::A).heightplot().pick(in.mouse, cell)) return false;
  cell += glm::vec2(0.5f);  // sample (x, y) is the centre of cell (x, y)
  return true;
}

// Probe of the 2D view and the height plot: the grid cell under the cursor, its raw and preprocessed value
// and gradient. The cell becomes the shared cursor, marked in both views.
void drawProbe(Lab& lab) {
  const ViewInput in = sideInput(lab, lab.viewInput);
  const ViewKind view = lab.state().view;
  const FieldFrame& fa = lab.model.frames[0];
  if (!in.hovered || (view != ViewKind::Field2D && view != ViewKind::HeightPlot) || fa.shown.empty()) return;
  glm::vec2 cell;
  if (!hoveredCell(lab, in, cell)) return;
  lab.cursorValid = true;
  lab.cursorCell = cell;
  const int n = lab.model.solver.dim();
  const int x = std::clamp(static_cast<int>(cell.x), 0, n - 1), y = std::clamp(static_cast<int>(cell.y), 0, n - 1);
  const field::ScalarGrid raw = lab.model.solver.scalarField(lab.state().simulation.field);
  if (fa.shown.width != n || raw.width != n) return;
  const float gx = 0.5f * (fa.shown.atWrap(x + 1, y) - fa.shown.atWrap(x - 1, y));
  const float gy = 0.5f * (fa.shown.atWrap(x, y + 1) - fa.shown.atWrap(x, y - 1));
  char line[160];
  std::snprintf(line, sizeof line, "cell (%d, %d)\nvalue %.4g (raw %.4g)\ngradient (%.3g, %.3g)", x, y,
                fa.shown.at(x, y), raw.at(x, y), gx, gy);
  std::string text = line;
  {  // the velocity and its curl (dvy/dx - dvx/dy, central differences on the periodic grid)
    const auto& vx = lab.model.solver.velocityX();
    const auto& vy = lab.model.solver.velocityY();
    const float curl =
        0.5f * (vy.atWrap(x + 1, y) - vy.atWrap(x - 1, y)) - 0.5f * (vx.atWrap(x, y + 1) - vx.atWrap(x, y - 1));
    std::snprintf(line, sizeof line, "\nvelocity (%.3g, %.3g), vorticity %.3g", vx.at(x, y), vy.at(x, y), curl);
    text += line;
  }
  const FieldFrame& fb = lab.model.frames[1];
  if (comparing(lab) && !fb.shown.empty() && fb.shown.width == n) {
    std::snprintf(line, sizeof line, "\nB: value %.4g", fb.shown.at(x, y));
    text += line;
  }
  ImGui::SetTooltip("%s", text.c_str());
}

// The shared cursor's cell, marked in the 2D view (a square around the cell) or on the height plot (a ring).
void drawCursorMarker(Lab& lab, ImVec2 origin) {
  const FieldFrame& fa = lab.model.frames[0];
  if (!lab.cursorValid || fa.shown.empty()) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const glm::vec2 sample = glm::floor(lab.cursorCell);
  const ImU32 col = IM_COL32(255, 80, 200, 255);
  if (lab.state().view == ViewKind::Field2D) {
    const Field2DView& view = lab.views(Side::A).field2d();
    const glm::ivec4 vp = view.viewport();
    const float fbH = static_cast<float>(view.target().height());
    const float sx = vp.z / static_cast<float>(fa.shown.width), sy = vp.w / static_cast<float>(fa.shown.height);
    const ImVec2 a(origin.x + vp.x + sample.x * sx, origin.y + fbH - vp.y - (sample.y + 1.0f) * sy);
    dl->AddRect(a, ImVec2(a.x + std::max(sx, 3.0f), a.y + std::max(sy, 3.0f)), col, 0.0f, 0, 2.0f);
  } else if (lab.state().view == ViewKind::HeightPlot) {
    glm::vec2 px;
    if (lab.views(Side::A).heightplot().project(sample, px))
      dl->AddCircle(ImVec2(origin.x + px.x, origin.y + px.y), 5.0f, col, 16, 2.0f);
  }
}

// The wipe line: drawn over the view, dragged with the left button (then the camera does not move).
void handleWipe(Lab& lab, ImVec2 origin, ImVec2 size, ViewInput& in) {
  auto& c = lab.state().compare;
  if (!comparing(lab) || c.layout != CompareLayout::Wipe) return;
  const float x = origin.x + c.wipe * size.x;
  const ImVec2 m = ImGui::GetIO().MousePos;
  if (in.hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && std::fabs(m.x - x) < 8.0f) lab.wipeDragging = true;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) lab.wipeDragging = false;
  if (lab.wipeDragging) {
    c.wipe = std::clamp((m.x - origin.x) / std::max(1.0f, size.x), 0.0f, 1.0f);
    in.leftDown = in.leftClicked = false;
    in.mouseDelta = {0.0f, 0.0f};
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const bool near = in.hovered && std::fabs(m.x - x) < 8.0f;
  dl->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + size.y),
              near || lab.wipeDragging ? IM_COL32(255, 200, 0, 255) : IM_COL32(255, 255, 255, 200), 2.0f);
  dl->AddCircleFilled(ImVec2(x, origin.y + 0.5f * size.y), 6.0f, IM_COL32(255, 200, 0, 255));
  if (near) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
}

// "A" and "B" in the corners of their pictures.
void drawSideLabels(const Lab& lab, ImVec2 origin, ImVec2 size) {
  if (!comparing(lab)) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  auto label = [&](ImVec2 at, const char* text) {
    dl->AddRectFilled(ImVec2(at.x - 4, at.y - 2),
                      ImVec2(at.x + ImGui::CalcTextSize(text).x + 4, at.y + ImGui::GetFontSize() + 2),
                      IM_COL32(0, 0, 0, 170), 3.0f);
    dl->AddText(at, IM_COL32(255, 255, 255, 255), text);
  };
  const auto layout = lab.state().compare.layout;
  if (layout == CompareLayout::Difference) {
    label(ImVec2(origin.x + 10, origin.y + 8), "|A - B|");
    return;
  }
  if (layout == CompareLayout::Flicker) {
    label(ImVec2(origin.x + 10, origin.y + 8),
          CompareView::flickerShowsB(lab.state().compare, lab.model.clock) ? "B" : "A");
    return;
  }
  const float bx =
      layout == CompareLayout::SideBySide ? origin.x + 0.5f * size.x : origin.x + lab.state().compare.wipe * size.x;
  label(ImVec2(origin.x + 10, origin.y + 8), "A");
  label(ImVec2(std::min(bx + 10, origin.x + size.x - 24), origin.y + 8), "B");
  if (layout == CompareLayout::SideBySide)
    dl->AddLine(ImVec2(bx, origin.y), ImVec2(bx, origin.y + size.y), IM_COL32(255, 255, 255, 120), 1.0f);
}

// A crosshair with a gap at view point c.
void crosshair(ImDrawList* dl, ImVec2 c, ImU32 col) {
  dl->AddLine(ImVec2(c.x - 9, c.y), ImVec2(c.x - 3, c.y), col, 1.5f);
  dl->AddLine(ImVec2(c.x + 3, c.y), ImVec2(c.x + 9, c.y), col, 1.5f);
  dl->AddLine(ImVec2(c.x, c.y - 9), ImVec2(c.x, c.y - 3), col, 1.5f);
  dl->AddLine(ImVec2(c.x, c.y + 3), ImVec2(c.x, c.y + 9), col, 1.5f);
}

// The ray inspector's pixel: a crosshair in the volume view (in both halves side by side); --probe-pixel's too.
void drawRayMarker(const Lab& lab, ImVec2 origin) {
  if (lab.state().view != ViewKind::Volume) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  if (lab.opt.probing)  // the pixel the probe reads in place of the cursor
    crosshair(dl, ImVec2(origin.x + lab.opt.probeX + 0.5f, origin.y + lab.opt.probeY + 0.5f),
              IM_COL32(0, 255, 255, 230));
  const RayInspector& ri = lab.rayInspector;
  if (!ri.valid) return;
  const ImU32 yellow = IM_COL32(255, 255, 0, 230);
  crosshair(dl, ImVec2(origin.x + ri.pixel.x + 0.5f, origin.y + ri.pixel.y + 0.5f), yellow);
  if (comparing(lab) && lab.state().compare.layout == CompareLayout::SideBySide)
    crosshair(dl, ImVec2(origin.x + ri.size.x + ri.pixel.x + 0.5f, origin.y + ri.pixel.y + 0.5f), yellow);
}

// The orientation marker and the scale bar over the volume view (render::orientationMarker, scaleBar).
void drawVolumeAnnotations(Lab& lab, ImVec2 origin, ImVec2 size) {
  render::Overlay overlay;
  if (!volumeAnnotations(lab, std::max(1, static_cast<int>(size.x)), std::max(1, static_cast<int>(size.y)), overlay))
    return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  auto colour = [](glm::vec3 c) {
    return IM_COL32(static_cast<int>(255 * c.x), static_cast<int>(255 * c.y), static_cast<int>(255 * c.z), 255);
  };
  auto draw = [&](const render::Overlay& o) {
    for (const auto& l : o.lines)
      dl->AddLine(ImVec2(origin.x + l.a.x, origin.y + l.a.y), ImVec2(origin.x + l.b.x, origin.y + l.b.y),
                  colour(l.color), l.width);
    for (const auto& t : o.labels) {
      const ImVec2 ts = ImGui::CalcTextSize(t.text.c_str());
      dl->AddText(ImVec2(origin.x + t.centre.x - 0.5f * ts.x, origin.y + t.centre.y - 0.5f * ts.y), colour(t.color),
                  t.text.c_str());
    }
  };
  draw(overlay);
}

// The 2D view alone at the window's own resolution draws straight into the window (Field2DView::drawIntoWindow)
// this frame; any other picture is the view's texture, copied. "Alone" as renderView decides it (no comparison
// asked for), so A renders at the window's size whenever it is asked to draw into it.
void drawPicture(Lab& lab, ImVec2 origin, ImVec2 size) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool direct = lab.state().view == ViewKind::Field2D && !lab.state().compare.enabled &&
                      io.DisplayFramebufferScale.x == 1.0f && io.DisplayFramebufferScale.y == 1.0f;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  Field2DView& field = lab.views(Side::A).field2d();
  field.drawIntoWindowAt(std::nullopt);
  if (direct) {
    const int x = static_cast<int>(std::lround(origin.x)), top = static_cast<int>(std::lround(origin.y));
    field.drawIntoWindowAt(glm::ivec4(x, static_cast<int>(io.DisplaySize.y) - top - lab.viewSize.y, lab.viewSize));
    dl->AddCallback(
        [](const ImDrawList*, const ImDrawCmd* c) {
          // ImGui's clip rectangle (top-left origin) as GL's scissor (bottom-left).
          const float h = ImGui::GetIO().DisplaySize.y;
          const ImVec4 r = c->ClipRect;
          const auto px = [](float v) { return static_cast<int>(std::lround(v)); };
          static_cast<Field2DView*>(c->UserCallbackData)
              ->drawIntoWindow(glm::ivec4(px(r.x), px(h - r.w), px(r.z - r.x), px(r.w - r.y)));
        },
        &field);
    dl->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
    ImGui::Dummy(size);
    return;
  }
  // Framebuffers have row 0 at the bottom (flip v); the ray caster's image has row 0 at the top.
  const SidePicture pic = currentPicture(lab);
  const bool flip = pic.bottomUp;
  // The picture is opaque: drawn without blending, a software rasteriser does not read what lies below it.
  dl->AddCallback([](const ImDrawList*, const ImDrawCmd*) { glDisable(GL_BLEND); }, nullptr);
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(pic.texture)), size, ImVec2(0, flip ? 1.0f : 0.0f),
               ImVec2(1, flip ? 0.0f : 1.0f));
  dl->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

// The strip under the view: four rows (the transport, the frame slider, the frames held, the time) and a margin.
constexpr float kStripHeight = 86.0f;

// The series the shown view plays, where it has more than one frame (the ShaderToy view has its own clock).
std::optional<ViewTimeline> stripTimeline(Lab& lab) {
  if (lab.state().view == ViewKind::ShaderToy) return std::nullopt;
  ViewTimeline vt = viewTimeline(lab, Side::A);
  if (vt.status.times.size() < 2) return std::nullopt;
  return vt;
}

// The Timeline's strip under the view, as in the panel: the transport, the frame slider, the frames held, the time.
void drawTimelineStripUnder(Lab& lab, const ViewTimeline& vt, ImVec2 at, ImVec2 size) {
  ImGui::GetWindowDrawList()->AddRectFilled(at, ImVec2(at.x + size.x, at.y + size.y), IM_COL32(30, 30, 34, 255));
  ImGui::SetCursorScreenPos(ImVec2(at.x + 8.0f, at.y + 6.0f));
  ImGui::BeginGroup();
  ImGui::PushItemWidth(std::max(80.0f, size.x - 140.0f));
  ImGui::PushID("view timeline");
  drawTimelineStrip(lab.state().timeline, *vt.frame, vt.status);
  ImGui::PopID();
  ImGui::PopItemWidth();
  ImGui::EndGroup();
}

// The mouse over the view image, for the views (never what ImGui wants elsewhere).
void readViewInput(ViewInput& in, ImVec2 origin) {
  const ImGuiIO& io = ImGui::GetIO();
  in.hovered = ImGui::IsItemHovered();
  in.mouse = {io.MousePos.x - origin.x, io.MousePos.y - origin.y};
  in.mouseDelta = {io.MouseDelta.x, io.MouseDelta.y};
  in.leftDown = in.hovered && ImGui::IsMouseDown(ImGuiMouseButton_Left);
  in.ctrl = io.KeyCtrl;
  in.shift = io.KeyShift;
  in.leftClicked = in.hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  in.rightDown = in.hovered && ImGui::IsMouseDown(ImGuiMouseButton_Right);
  in.wheel = in.hovered ? io.MouseWheel : 0.0f;
}
}  // namespace

void drawViewWindow(Lab& lab) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + kPanelWidth, vp->WorkPos.y));
  ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x - kPanelWidth, vp->WorkSize.y));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("View", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoBringToFrontOnFocus |
                   ImGuiWindowFlags_NoBackground);  // the picture covers it
  ImVec2 avail = ImGui::GetContentRegionAvail();
  const std::optional<ViewTimeline> timeline = stripTimeline(lab);  // the series' strip under the view
  const float strip = timeline ? kStripHeight : 0.0f;
  avail.y = std::max(1.0f, avail.y - strip);
  lab.viewSize = {std::max(1, static_cast<int>(avail.x)), std::max(1, static_cast<int>(avail.y))};
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  drawPicture(lab, origin, avail);
  readViewInput(lab.viewInput, origin);
  const AppState& st = lab.state();
  lab.viewInput.playing = (st.timeline.playing && lab.model.seriesFrames > 1) || st.animation.playing;
  drawIsolines(lab, origin, avail);
  drawCursorMarker(lab, origin);
  drawSideLabels(lab, origin, avail);
  handleWipe(lab, origin, avail, lab.viewInput);
  drawProbe(lab);
  drawRayMarker(lab, origin);
  drawVolumeAnnotations(lab, origin, avail);
  if (timeline) drawTimelineStripUnder(lab, *timeline, ImVec2(origin.x, origin.y + avail.y), ImVec2(avail.x, strip));
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace vislab::app
