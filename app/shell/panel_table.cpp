// The panel column's panels, one row each, in the column's order: the one place a panel is declared.
#include "shell/panel_table.h"

#include <imgui.h>

#include <cstring>
#include <set>
#include <string>

#include "model/setting_bindings.h"
#include "settings/animation.h"
#include "settings/session.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

namespace vislab::app {

namespace {
bool fieldView(const AppState& s) {
  return s.view == ViewKind::Field2D || s.view == ViewKind::HeightPlot;
}
bool tf2dVolume(const AppState& s) {
  return s.view == ViewKind::Volume && s.a().raycaster.render.mode == render::Mode::Tf2d;
}
// A 2D-TF session opens its editor (with the histogram projections) instead of the Raycaster panel.
bool volumeView(const AppState& s) {
  return s.view == ViewKind::Volume && !tf2dVolume(s);
}
bool never(const AppState&) {
  return false;
}

void drawCompare(PanelContext& c) {
  AppState& s = c.lab.state();
  const auto req = drawComparePanel(
      s.compare, s.compare.enabled ? settingsDifferences(s.a(), s.b(), s.view) : std::vector<std::string>{},
      c.lab.compareNumbers);
  if (req.start || req.copyAToB) s.b() = s.a();
  if (req.swap) std::swap(s.sides[0], s.sides[1]);
}

// The recorded 2D series the 2D views replay: its frames at their simulation steps (a stack is held whole).
TimelineStatus replayTimeline(const LabModel& m) {
  TimelineStatus st;
  st.volume = false;
  if (m.replayOpened.empty()) return st;
  st.source = m.replayOpened;
  st.unit = "step";
  for (long step : m.replay.steps) st.times.push_back(static_cast<double>(step));
  st.shown = m.replayShown;
  if (m.replay.stacked)
    for (int k = 0; k < static_cast<int>(m.replay.size()); ++k) st.cached.push_back(k);
  else if (m.replayShown >= 0)
    st.cached.push_back(m.replayShown);
  return st;
}

TimelineStatus volumeTimeline(const SeriesStatus& ss) {
  TimelineStatus st;
  if (!ss.series) return st;
  st.source = ss.series->source;
  st.unit = ss.series->timeUnit;
  for (const auto& f : ss.series->frames) st.times.push_back(f.time);
  st.shown = ss.shown;
  st.cached = ss.cached;
  st.rangeScan = ss.rangeScan;
  return st;
}

void drawSimulation(PanelContext& c) {
  LabModel& m = c.lab.model;
  const int replayFrames = m.replayOpened.empty() ? 0 : static_cast<int>(m.replay.size());
  const SimulationStatus st{m.solver.steps(), c.lab.rates.sps, c.lab.rates.fps, replayFrames};
  TimelineSettings& t = m.state.timeline;
  const auto req = replayFrames ? drawReplayPanel(m.state.simulation, t, st, replayTimeline(m))
                                : drawSimulationPanel(m.state.simulation, st);
  if (req.reset) m.solver.reset();
  if (req.singleStep) m.solver.step();
}

void drawTimeline(PanelContext& c) {
  const ViewTimeline vt = viewTimeline(c.lab, c.side);
  drawTimelinePanel(c.lab.state().timeline, *vt.frame, vt.status, vt.raycaster);
}

void drawKeyframes(PanelContext& c) {
  LabModel& m = c.lab.model;
  AppState& s = m.state;
  const auto req = drawKeyframesPanel(s.animation, c.lab.keyframesEditor);
  const double seconds = animationLength(s.animation) > 0.0 ? animationLength(s.animation) : 4.0;
  if (req.addKey) m.message = addKey(s, m.keyframes);
  if (req.orbit) addOrbitPreset(s, seconds);
  if (req.sweep) {
    const auto keys = keyframeSweepKeys();
    const KeyframesEditor& e = c.lab.keyframesEditor;
    addSweepPreset(s.animation, keys[static_cast<size_t>(e.sweepRow)].first, e.sweepRange[0], e.sweepRange[1], seconds);
  }
  if (req.clear) clearKeys(s, m.keyframes);
  if (req.removeTrack >= 0)
    removeKey(s.animation, static_cast<size_t>(req.removeTrack), static_cast<size_t>(req.removeKey));
  if (req.orbit || req.sweep || req.removeTrack >= 0) m.keyframes.appliedTime = -1.0;  // show the new curve's state
}

void drawIsolines(PanelContext& c) {
  const IsolineStatus st{c.frame.isoSegments, c.frame.isoMs, {c.frame.mapping.clampMin, c.frame.mapping.clampMax}};
  if (drawIsolinesPanel(c.vs.isolines, st).exportFile) c.lab.model.exportIsolines();
}

void drawRaycaster(PanelContext& c) {
  Lab& lab = c.lab;
  VolumePipeline& volume = lab.views(c.side).volume().pipeline();
  const auto req = drawRaycasterPanel(c.vs.raycaster, lab.volumeInfo, lab.rawLayout);
  if (req.loadRaw) {
    const RawLayout& r = lab.rawLayout;
    volume.requestLoadRaw(r.path, {r.dims[0], r.dims[1], r.dims[2]}, static_cast<io::VoxelType>(r.type), r.bigEndian,
                          static_cast<size_t>(r.headerBytes));
    lab.state().view = ViewKind::Volume;
  }
  if (!req.load.empty()) {
    c.vs.raycaster.volume = req.load;    // syncFiles loads it
    lab.model.isoFromVolume = req.load;  // its iso value: the middle of its range, once loaded
    rememberFile(lab, req.load);
    lab.state().view = ViewKind::Volume;
  }
  if (req.cancelLoad) volume.cancelLoad();
}

void drawSurface(PanelContext& c) {
  Lab& lab = c.lab;
  SurfaceModel& surfaces = lab.views(c.side).volume().pipeline().surfaces();
  SurfacePanelState& ps = lab.surfacePanel;
  const auto req = drawSurfacePanel(c.vs.raycaster, lab.volumeInfo, surfaces.status(), ps);
  if (req.cancel) surfaces.cancel();
  if (!req.exportPath.empty()) {
    const std::string error = surfaces.exportSurface(req.exportPath);
    ps.message = error.empty() ? "wrote " + req.exportPath : error;
  }
}

void drawShadertoy(PanelContext& c) {
  Lab& lab = c.lab;
  ShadertoyView& view = lab.views(c.side).shadertoy();
  auto& s = c.vs.shadertoy;
  ShadertoyStatus st;
  auto* program = view.program();
  st.error = (program ? program->error() : std::string()) + view.passErrors();
  st.annotations = &view.annotations();
  st.webglNotes = &view.webglNotes();
  st.inspected = lab.state().view == ViewKind::ShaderToy && lab.viewInput.hovered &&
                 view.inspect(sideInput(lab, lab.viewInput).mouse, st.pixel);
  if (st.inspected)
    for (const auto& p : view.passValues(sideInput(lab, lab.viewInput).mouse))
      st.passValues.push_back({p.pass, p.value});
  const auto& counts = view.invalidCounts();
  st.nanPixels = counts.nan;
  st.infPixels = counts.inf;
  st.belowPixels = counts.below;
  st.abovePixels = counts.above;
  st.nanIn = counts.nanIn;
  st.generatedSource = view.generatedSource();
  st.shaderRoot = lab.opt.shaderRoot;
  const auto req = drawShadertoyPanel(s, st, lab.shaderEditor, lab.model.shadertoyTime);
  const auto toggles = [&] { return shaderToggles(view.annotations(), s.toggles, c.vs.raycaster.render); };
  if (req.loadFile) {
    view.setFile(s.file, lab.watcher, lab.model.clock);
    view.setToggles(toggles());
    lab.views(c.side).loadedShader = s.file;
    rememberFile(lab, s.file);
  }
  if (req.togglesChanged) view.setToggles(toggles());
  if (req.resetTime) lab.model.shadertoyTime = 0.0f;
}

void drawShaderLog(PanelContext& c) {
  std::vector<std::string> failing;
  for (const auto* p : c.lab.watcher.failing()) failing.push_back(p->name());
  if (drawShaderLogPanel(c.lab.watcher.log(), failing)) c.lab.watcher.rebuildAll(c.lab.model.clock);
}

// One row per panel, in the column's order.
const PanelRow kPanels[] = {
    {"Compare",
     "A/B compare: 'Compare' copies the current settings (A) into B; from then on the panels edit A or B "
     "(the toggle) and the view shows both, with the same camera, simulation and time: side by side (each at "
     "half the width), a wipe (A left of the line, B right; drag the line), the difference |A - B| per "
     "channel, multiplied by the gain, or flicker (A, then B, in the same place). The numbers measure the two "
     "pictures as `vislab compare` does: max and mean |A - B| per channel, PSNR, SSIM (luminance, 7 x 7 "
     "windows) and the share of pixels off by more than 1/255. The list names every setting that differs, A's value "
     "first. Sessions "
     "store B as 'compare.b'; a session may name only what B changes.",
     [](const AppState& s) { return s.compare.enabled; }, drawCompare},
    {"Simulation",
     "Stable fluids (Stam, 'A Simple Fluid Solver based on the FFT', 2001). Each step: forces are damped "
     "(x0.85) and added to the velocity (u += dt f); the velocity is advected semi-Lagrangian (trace each "
     "cell back by dt u, sample bilinearly); in Fourier space viscosity damps each wave by exp(-|k|^2 dt "
     "visc) and the projection u_hat -= k (k . u_hat) / |k|^2 removes divergence; finally the density, "
     "damped x0.995, is advected by the new velocity. The grid wraps left-right and top-bottom. A recording "
     "(`vislab smoke --every K --out DIR/`, opened with File > Open, a drop or --replay) replays instead: each frame's "
     "density and velocity go into the solver, so every 2D view and overlay reads them, and pathlines move through "
     "the recorded velocities; Live goes on simulating from the frame shown.",
     fieldView, drawSimulation},
    {"Preprocessing",
     "Order: quantize, blur, gradients (each optional). Quantization: u = round(255 (x - min) / (max - min)), "
     "q = floor(u / 2^(8-n)). Gaussian: 3x3 binomial kernel / 16. Sobel (course kernels as convolutions): "
     "gx = sum over rows of (1, 2, 1)-weighted f(x+1) - f(x-1), gy likewise over columns; magnitude "
     "sqrt(gx^2 + gy^2), direction atan2(gy, gx). All wrap around the periodic grid.",
     never, [](PanelContext& c) { drawPreprocessingPanel(c.vs.preprocessing); }},
    {"Colormap",
     "Values are clamped to [min, max], turned into a position t in [0, 1] (linear, logarithmic, or two "
     "halves around a diverging centre) and coloured with band floor(t N) of an N-colour table. The table "
     "samples the map at t_k = k / (N - 1); for Turbo (Mikhailov, Google 2019) that is position k / (N - 1) * 255 "
     "of the published 256-entry table, interpolated between neighbours. viridis and cividis are perceptually "
     "uniform; 'cyclic' (twilight) suits directions.",
     fieldView,
     [](PanelContext& c) {
       drawColormapPanel(c.vs.colormap, c.frame.shownRange, c.frame.rangeForced,
                         {c.frame.mapping.clampMin, c.frame.mapping.clampMax}, c.lab.presets, c.lab.model.message);
     }},
    {"Height plot",
     "Each grid sample is a vertex at (x, y, s h(x, y)). Normals come from central differences, wrapping "
     "around: n = normalize(-s dh/dx, -s dh/dy, 1) with dh/dx = (h(x+1) - h(x-1)) / 2. The vertex shader "
     "computes Phong's reflection (Gouraud shading); the fragment shader maps the value through the "
     "colormap with clamping, or shows the gradient, or the bivariate map.",
     [](const AppState& s) { return s.view == ViewKind::HeightPlot; },
     [](PanelContext& c) { drawHeightplotPanel(c.vs.heightplot); }},
    {"Isolines",
     "Marching squares: each cell's corners v0 (bottom-left), v1, v2, v3 (counter-clockwise) give a case "
     "index b0 | b1<<1 | b2<<2 | b3<<3 with b_k = v_k > rho; a 16-entry table says which edges the line "
     "crosses. End points sit at edge midpoints, or at t = (rho - va) / (vb - va) along the edge. Segments "
     "that share an edge are joined into polylines; the smoke grid wraps, so cells across the border count too.",
     [](const AppState& s) { return s.a().isolines.enabled; }, drawIsolines},
    {"Vector field",
     "The smoke's velocity (vx, vy) as vectors over the 2D view. Glyphs: a grid of N x M sampled bilinearly at "
     "the cells' centres (periodic, as the simulation), whatever the simulation's size, or jittered within their "
     "cells, or Poisson-disc points (Bridson 2007: random, never closer than a spacing); each glyph's length is "
     "linear in the speed (the fastest 'glyph length' cells long), logarithmic, clamped or fixed, and its colour "
     "the speed through the colormap. The probe shows the velocity and the vorticity (dvy/dx - dvx/dy) under the "
     "cursor. `vislab glyphs` draws the same glyphs headless as SVG.",
     never, [](PanelContext& c) { drawVectorPanel(c.vs.vectors, c.frame); }},
    {"Streamlines",
     "Streamlines of the live velocity: from a grid of seeds, or evenly spaced (Jobard and Lefer 1997: a line stops "
     "where it comes "
     "within half the separation of another, new seeds are taken at the separation beside the accepted lines "
     "until none fits), dp/ds = v / |v| integrated over arc length s with Euler, RK2 "
     "(midpoint), RK4 or RK45 (Dormand and Prince 1980, with error control), forward and backward, stopped by the "
     "step count or where the flow stands still; on the periodic domain a line that leaves one side comes back "
     "on the other. Particles: pathlines carry particles from the seed grid with the changing flow, each "
     "simulation step by the midpoint rule p += h v(p + h/2 v(p)) over that step's velocity (h = n dt), with a "
     "fading trail; streaklines release a particle from each seed every step and join them in order of release. "
     "Lines can be coloured by the speed (the colormap over [0, the largest speed]) and, wider than a pixel, "
     "tapered where the flow is slow. `vislab streamlines` traces the same lines headless (JSON or SVG).",
     [](const AppState& s) {
       return s.a().vectors.streamlines || s.a().vectors.particles != vector::ParticleMode::Off;
     },
     [](PanelContext& c) { drawStreamlinesPanel(c.vs.vectors, c.frame); }},
    {"LIC",
     "Line integral convolution (Cabral and Leedom 1993): a white-noise texture (one value per cell, from the "
     "seed) averaged along the flow, so the picture streaks wherever the velocity points. Each pixel's value is "
     "the mean of the noise over 2L + 1 samples of its streamline, L = kernel length in cells each way, traced "
     "with RK2 steps of one cell over v / |v| (the speed does not matter, only the direction). Fast LIC "
     "(Stalling and Hege 1995): one long line serves every pixel it passes with a running sum, and pixels that "
     "lines already crossed start none of their own; eight lines are traced at once (AVX2). The texture shades "
     "the colormapped field: colour x mix(1, 2 l, strength), l the LIC stretched so that its mean +- 2.5 "
     "standard deviations / contrast span [0, 1]. Animate: the kernel gets a ripple, weights 1 + cos(2 pi m / "
     "wavelength + phase) for the sample m cells along, and the phase follows the lab's clock (2 pi speed t / "
     "wavelength), so the streaks flow downstream at `speed` cells a second (Cabral and Leedom 1993; Forssell "
     "1994); the cosine's running sum slides along the lines as the box's does. `vislab lic` computes the same "
     "headless.",
     [](const AppState& s) { return s.a().vectors.lic; }, [](PanelContext& c) { drawLicPanel(c.vs.vectors, c.frame); }},
    {"Timeline",
     "A series is a volume in time: a 4D NIfTI (its volumes at toffset + k pixdim[4], in the unit of its xyzt_units), "
     "a numbered pattern (run/rho_%04d.vti: the files by their number, which is their time), a glob (run/*.vti, in "
     "natural order), ParaView's .pvd or VTK's .series (the files and times they list). Each frame is read when it "
     "is asked for, the next one ahead of it while it shows, into a cache of at most 8 frames within half the "
     "memory left; a frame being read leaves the last one on screen. Playing steps a frame at a time at most at the "
     "rate, waiting for a frame still being read. `vislab render --frame K` or `--time T` draws one frame headless. "
     "In the 2D views the same Timeline plays the recorded smoke series the Simulation panel replays (`vislab smoke "
     "--every K --out DIR/`), one playhead, rate and end mode for both.",
     [](const AppState& s) {
       if (s.view == ViewKind::Field2D || s.view == ViewKind::HeightPlot) return !s.simulation.replay.empty();
       return s.view == ViewKind::Volume &&
              (io::namesSeries(s.a().raycaster.volume) || s.a().raycaster.frame > 0 || s.timeline.playing);
     },
     drawTimeline},
    {"Keyframes",
     "Any setting a session holds can be animated: a track per session key (raycaster.azimuth, raycaster.tf, "
     "shadertoy.uniforms.speed, raycaster.frame ...) with keys at times. Between keys numbers are held (step), "
     "joined linearly, or follow a cubic Hermite curve with Catmull-Rom tangents m_k = (p_{k+1} - p_{k-1}) / "
     "(t_{k+1} - t_{k-1}) (one-sided at the ends); an ease reshapes each segment (in u^2, out 1 - (1 - u)^2, "
     "in-out 3u^2 - 2u^3). Arrays (colours, a TF's points) are matched element by element when their shapes agree; "
     "names, switches and paths step. Add key compares the settings with the last key's and keys what changed. "
     "`vislab animate --session S.json --out movie.mp4` renders the same frames headless (--print-session K prints "
     "frame K's session: `vislab render --session` of it draws that frame).",
     [](const AppState& s) { return !s.animation.tracks.empty(); }, drawKeyframes},
    {"Raycaster",
     "For each pixel a ray enters the volume box [0, dims - 1] and is sampled every `step` voxels. Slicer: "
     "the plane through the centre facing you. MIP: the largest sample / the volume maximum. Average: the "
     "mean sample. Iso-surface: the first sample >= iso, refined by bisection, Phong-shaded with the gradient "
     "as normal. Composite: front to back, C += (1 - A) a C_i, A += (1 - A) a, until A > 0.99. Bricks of "
     "8^3 voxels that the TF makes transparent are skipped.",
     volumeView, drawRaycaster},
    {"Compositing",
     "How the samples along a ray become a pixel, for the CPU and the GPU ray caster alike. Every `step` voxels "
     "a sample is classified by the TF; its opacity is corrected for the step, a = 1 - (1 - a_tf)^step, and "
     "composited front to back, C += (1 - A) a C_i, A += (1 - A) a, until A exceeds the early-termination "
     "threshold. MIP keeps the largest sample, average the mean, iso-surface the first sample >= iso "
     "(refined by bisection), MIDA (Bruckner and Groller 2009) blends compositing and MIP by gamma. Jitter "
     "shifts each pixel's first sample by a hashed offset in [0, step) against wood-grain rings. The "
     "illustration terms (Rheingans and Ebert 2001) scale the opacity at boundaries and silhouettes and fade "
     "far samples towards the background.",
     volumeView, [](PanelContext& c) { drawCompositingPanel(c.vs.raycaster.render, c.lab.volumeInfo); }},
    {"Surface",
     "The iso-surface of the volume as a triangle mesh (marching cubes, Lorensen and Cline 1987: a vertex where a "
     "cell edge crosses the value, at the linear crossing; ambiguous faces decided alike by both cells, so a closed "
     "surface has no cracks; normals from the volume's gradient), optionally Taubin-smoothed, built on a worker; a "
     "mesh file can be shown beside it. The meshes sit inside the rendered volume: each pixel's ray marches the "
     "volume up to the first surface it meets, composites that surface (lit with the Lighting panel's model, Phong "
     "where the volume is unlit) and marches on behind it, so an opaque bone stops the rays and a translucent one "
     "lets the tissue behind it show (up to 4 surfaces deep). The CPU finds the surfaces with Embree, the GPU by "
     "depth peeling; a test holds the two within 2/255. `vislab render --surface V` and `--mesh FILE` draw the same "
     "headless; `vislab isosurface` writes the mesh. The case inspector shows the cell under the cursor (on the "
     "slicer: "
     "the cell of the slice): its eight corners' values, its case (bit i set where corner i = x + 2y + 4z is at or "
     "above the value), the triangles the table gives as edge numbers, drawn at the edges' crossings t = (value - "
     "v_a) / (v_b - v_a), and its ambiguous faces (diagonal corners alike: decided by keeping the corners above the "
     "value apart, so both cells sharing the face agree). A segmentation's labels lie over the slicer's plane, "
     "filled and outlined within it.",
     volumeView, drawSurface},
    {"Lighting",
     "Shading of samples and iso-surfaces with the gradient as normal, by central ((f(x+1) - f(x-1)) / 2) or "
     "intermediate (f(x+1) - f(x)) differences. Phong: k_a c + k_d c max(N . L, 0) + k_s (R . V)^alpha, two-"
     "sided (N flipped to face the eye); the light shines from the eye or along a fixed direction. Gooch et "
     "al. 1998: cool-to-warm, k_cool = (0, 0, k_blue) + alpha c, k_warm = (k_yellow, k_yellow, 0) + beta c "
     "mixed by (1 + N . L) / 2, with silhouette darkening min(1, |N . V| / edge). Ambient occlusion: the "
     "colour times 1 - strength x the opacity that short rays collect around the sample.",
     never, [](PanelContext& c) { drawLightingPanel(c.vs.raycaster.render, c.lab.volumeInfo); }},
    {"Transfer function",
     "Control points (value, RGBA) in data units; colour and opacity are interpolated linearly between "
     "them and held constant beyond the ends. The ray caster reads a 1024-entry table of this function. "
     "Course default: (0, black, 0), (0.7 max, grey 0.7, 0.03), (max, white, 1).",
     volumeView,
     [](PanelContext& c) {
       drawTransferFunctionPanel(c.vs.raycaster, c.lab.volumeInfo, c.lab.tfEditor, c.lab.presets, c.lab.model.message);
     }},
    {"2D transfer function",
     "Kniss et al. 2002: x = value, y = gradient magnitude; a triangle with its apex at (I, 0) and top "
     "corners at (I +- r, max |grad|). At gradient magnitude g its half-width is w = r g / max, and the "
     "opacity is a (1 - |v - I| / w), largest on the line through the apex. Boundaries between materials "
     "have high gradients, so they light up inside the triangle. Background: log counts of the volume.",
     tf2dVolume, [](PanelContext& c) { drawTf2dPanel(c.vs.raycaster, c.lab.volumeInfo, c.lab.model.message); }},
    {"Ray",
     "The ray inspector: hold Ctrl over the volume view and the CPU ray caster casts the ray of the pixel under "
     "the cursor once more with a recorder (the renders run without it). The plot runs along the ray "
     "parameter t in voxels: the sample value (over the volume's maximum), the TF's opacity, the opacity after "
     "the step's correction 1 - (1 - a)^step, the accumulated opacity and colour (front to back: C += (1 - A) "
     "a c, A += (1 - A) a), the gradient magnitude (over its maximum) and the shading terms. Grey: spans the "
     "empty-space skipping jumped over; a box: the iso-surface's bracket, ticks: its bisection; red: where and "
     "why the ray stopped (left the box, early termination, hit, the volume's maximum). Hover the plot for one "
     "sample's numbers (the view marks it on the ray); while comparing, B's ray is drawn faint. Save CSV "
     "writes what `vislab render ... --trace-pixel X,Y --trace-out ray.csv` writes.",
     never, [](PanelContext& c) { drawRayPanel(c.lab.rayInspector); }},
    {"ShaderToy",
     "A ShaderToy shader defines mainImage(out vec4 fragColor, in vec2 fragCoord). The lab adds a prolog "
     "(shaders/shadertoy_prolog.glsl) that declares iResolution, iTime, iTimeDelta, iFrame, iFrameRate, iMouse, "
     "iDate, "
     "iChannel0..3 and calls mainImage, and maps compile errors back to the shader's own lines. Comments on uniforms "
     "become widgets: // @range MIN MAX = D, // @choice A B C, // @direction, // @color; #define X // @toggle "
     "becomes "
     "a checkbox (the program is rebuilt). Course shaders: compositing (accumulation, MIP, average), lighting "
     "(intermediate or central differences, Blinn-Phong), and both combined. Buffers A..D and Cube A (mainCubemap, "
     "six faces of a cube map, rays as on shadertoy.com) run before the image; channels read pictures, cubemaps, "
     "videos and music (the spectrum and wave of the sound at iTime, which also plays) as the site does. Where "
     "the site's WebGL would draw otherwise (a local without a value, a texture bias in a loop, an integer "
     "division by zero) the panel lists it at its line.",
     [](const AppState& s) { return s.view == ViewKind::ShaderToy; }, drawShadertoy},
    {"Shader log",
     "Every program's files and includes are polled ten times a second. When a file's time or size changes "
     "and its assembled text differs, the program is rebuilt; a failed build keeps the previous program drawing "
     "and its errors appear here as file:line (shaders/lib/x.glsl:42: ...), translated through the include line "
     "map.",
     never, drawShaderLog},
};
}  // namespace

// One Timeline for every view: the volume view plays its volume series, the 2D views (the field, the height plot)
// the recorded 2D series; the ShaderToy view has its own clock (the volume's series meanwhile).
ViewTimeline viewTimeline(Lab& lab, Side side) {
  AppState& s = lab.state();
  if (s.view == ViewKind::Field2D || s.view == ViewKind::HeightPlot)
    return {replayTimeline(lab.model), &s.simulation.replayFrame, nullptr};
  RaycasterSettings& rs = s.side(side).raycaster;
  return {volumeTimeline(lab.views(side).volume().pipeline().seriesStatus()), &rs.frame, &rs};
}

std::span<const PanelRow> panelTable() {
  return kPanels;
}

void checkPanelTable() {
  std::set<std::string> titles;
  for (const PanelRow& p : panelTable()) {
    if (!titles.insert(p.title).second) throw Error(std::string("panel '") + p.title + "'", "two rows of that title");
    if (std::strlen(p.help) < 80)
      throw Error(std::string("panel '") + p.title + "'", "its How it works says too little");
  }
}

}  // namespace vislab::app
