#include "model/field_frame.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "vislab/color/colormap.h"
#include "vislab/filters/pipeline.h"
#include "vislab/isolines/marching_squares.h"
#include "vislab/vector/even_streamlines.h"

namespace vislab::app {

void updateShownField(const smoke::SmokeSolver& solver, smoke::SmokeField field, const ViewSettings& vs,
                      FieldFrame& f) {
  const auto r = filters::preprocess(solver.scalarField(field), vs.preprocessing);
  f.shown = r.field;
  f.shownRange = field::finiteRange(f.shown);
  f.rangeForced = r.forcedRange.has_value();
  f.mapping = vs.colormap.mapping;
  f.table = colormapTableOf(vs.colormap);
  if (r.forcedRange) {
    f.mapping.clampMin = r.forcedRange->min;
    f.mapping.clampMax = r.forcedRange->max;
  } else if (vs.colormap.autoRange) {
    f.mapping.clampMin = f.shownRange.min;
    f.mapping.clampMax = std::max(f.shownRange.max, f.shownRange.min + 1e-6f);
  }
}

const field::ScalarGrid& sourceField(const smoke::SmokeSolver& solver, const FieldFrame& f, IsolineSource src,
                                     field::ScalarGrid& storage) {
  if (src == IsolineSource::Shown) return f.shown;
  const smoke::SmokeField k = src == IsolineSource::Density             ? smoke::SmokeField::Density
                              : src == IsolineSource::VelocityMagnitude ? smoke::SmokeField::VelocityMagnitude
                                                                        : smoke::SmokeField::ForceMagnitude;
  storage = solver.scalarField(k);
  return storage;
}

namespace {
// The LIC of the velocity and the mean and deviation the view's shading stretches around.
void updateLic(const VectorSettings& s, double clock, FieldFrame& f) {
  const auto t0 = std::chrono::steady_clock::now();
  vector::LicOptions o;
  o.length = s.licLength;
  if (s.licAnimate && s.licRipple > 0.0f) {  // the phase of speed x clock cells downstream, within one period
    o.ripple = s.licRipple;
    o.phase = static_cast<float>(2.0 * std::numbers::pi * std::fmod(s.licSpeed * clock / s.licRipple, 1.0));
  }
  o.seed = static_cast<uint32_t>(std::max(1, s.licSeed));
  o.periodic = true;  // the smoke's domain
  vector::lineIntegralConvolution(f.velocity, o, f.licWork, f.lic);
  double sum = 0.0, squares = 0.0;
  for (float x : f.lic.data) {
    sum += x;
    squares += static_cast<double>(x) * x;
  }
  const double n = std::max<size_t>(1, f.lic.data.size());
  f.licMean = static_cast<float>(sum / n);
  f.licDeviation = static_cast<float>(std::sqrt(std::max(0.0, squares / n - (sum / n) * (sum / n))));
  f.licMs = std::chrono::duration<float, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

float licScale(const VectorSettings& s, const FieldFrame& f) {
  return s.licContrast * 0.2f / std::max(f.licDeviation, 1e-6f);
}

// The particles follow the simulation's steps since the last frame (at most 8, with this frame's velocity);
// they start again when the mode, the seeds or the trail change, or the simulation was reset.
void updateParticles(const smoke::SmokeSolver& solver, const VectorSettings& s, FieldFrame& f) {
  vector::ParticleOptions o;
  o.mode = s.particles;
  o.trail = s.trail;
  o.lifetime = s.lifetime;
  o.maxGap = s.streakGap;
  const auto seeds = vector::gridSeeds(s.seedsX, s.seedsY, f.velocity.width, f.velocity.height);
  if (f.particleStep < 0 || solver.steps() < f.particleStep || seeds != f.particleSeeds ||
      !(f.particles.options() == o)) {
    f.particles.reset(seeds, o);
    f.particleSeeds = seeds;
    f.particleStep = solver.steps();
  }
  const double h = static_cast<double>(solver.dim()) * solver.params().timeStep;  // cells per unit velocity
  for (long i = 0; i < std::min<long>(8, solver.steps() - f.particleStep); ++i) f.particles.advance(f.velocity, h);
  f.particleStep = solver.steps();
}

void updateVectors(const smoke::SmokeSolver& solver, const ViewSettings& vs, double clock, FieldFrame& f) {
  const VectorSettings& s = vs.vectors;
  if (!s.streamlines) f.streamlines.clear();  // else traced into the kept lines below
  f.streamlineSegments.clear();
  f.streamlineSpeeds.clear();
  if (!s.lic) f.lic = field::ScalarGrid();
  const bool particles = s.particles != vector::ParticleMode::Off;
  if (!particles) f.particleStep = -1;
  if (!s.glyphs && !s.streamlines && !s.lic && !particles) return;
  const auto& vx = solver.velocityX();
  const auto& vy = solver.velocityY();
  f.velocity = vector::VectorGrid(vx.width, vx.height);
  f.maxSpeed = 0.0f;
  for (size_t i = 0; i < f.velocity.data.size(); ++i) {
    f.velocity.data[i] = {vx.data[i], vy.data[i]};
    f.maxSpeed = std::max(f.maxSpeed, glm::length(f.velocity.data[i]));
  }
  if (s.lic) updateLic(s, clock, f);
  if (particles) updateParticles(solver, s, f);
  if (!s.streamlines) return;
  vector::StreamlineOptions o;
  o.integrator = s.integrator;
  o.step = s.step;
  o.maxSteps = s.maxSteps;
  o.periodic = true;  // the smoke's domain
  o.direction = s.bothDirections ? vector::Direction::Both : vector::Direction::Forward;
  o.terminalSpeed = 1e-6f * std::max(f.maxSpeed, 1e-12f);
  o.singlePrecision = true;  // for drawing: float lanes
  if (s.seeding == SeedMode::Even) {
    vector::EvenSpacing e;
    e.separation = s.separation;
    f.streamlines = vector::evenlySpacedStreamlines(f.velocity, o, e);
  } else {
    vector::traceStreamlines(f.velocity, seedsOf(s, f.velocity), o, f.streamlines);
  }
  // Lines wider than a pixel are overlay polygons, which pay per segment: simplified to 0.02 cells. One-pixel
  // lines are drawn on the CPU (they pay per pixel) and the height plot cuts lines into half cells anyway.
  const float tolerance = s.lineWidth > 1.0f ? 0.02f : 0.0f;
  vector::wrappedSegments(f.streamlines, f.velocity.width, f.velocity.height, tolerance, f.streamlineSegments);
  if (s.speedColor || s.speedWidth)
    for (const glm::vec2 p : f.streamlineSegments)
      f.streamlineSpeeds.push_back(glm::length(vector::sampleBilinear(f.velocity, p, true)));
}

std::vector<glm::vec2> seedsOf(const VectorSettings& s, const vector::VectorGrid& v) {
  switch (s.seeding) {
    case SeedMode::Rake:
      return vector::rakeSeeds({s.rakeX0, s.rakeY0}, {s.rakeX1, s.rakeY1}, s.rakeSeeds);
    case SeedMode::Points:
      return s.seedPoints;
    default:
      return vector::gridSeeds(s.seedsX, s.seedsY, v.width, v.height);
  }
}

void particleSegments(const FieldFrame& f, std::vector<glm::vec2>& segments, std::vector<glm::vec4>& colors) {
  const glm::dvec2 size(f.velocity.width, f.velocity.height);
  for (const auto& t : f.particles.trails()) {
    const size_t n = t.points.size();
    // Opacity by age: a streak's by release time (refined streaks hold particles between the steps), a
    // pathline's by its points.
    const bool byRelease = t.released.size() == n && n > 1 && t.released.back() > t.released.front();
    const auto alpha = [&](size_t k) {
      return byRelease
                 ? static_cast<float>((t.released[k] - t.released.front()) / (t.released.back() - t.released.front()))
                 : static_cast<float>(k) / static_cast<float>(n - 1);
    };
    for (size_t k = 1; k < n; ++k) {
      const glm::dvec2 a = t.points[k - 1], b = t.points[k];
      const glm::dvec2 wrap = glm::floor((b + 0.5) / size) * size;
      if (wrap != glm::floor((a + 0.5) / size) * size) continue;  // across the border
      segments.emplace_back(a - wrap);
      segments.emplace_back(b - wrap);
      colors.emplace_back(1.0f, 0.86f, 0.47f, alpha(k - 1));
      colors.emplace_back(1.0f, 0.86f, 0.47f, alpha(k));
    }
  }
}

std::vector<vector::Glyph> glyphsOf(const VectorSettings& s, const FieldFrame& f) {
  vector::GlyphOptions o;
  o.columns = s.glyphsX;
  o.rows = s.glyphsY;
  o.placement = s.glyphPlacement;
  o.length = s.glyphLength;
  o.scale = s.glyphScale;
  return vector::makeGlyphs(f.velocity, o, f.maxSpeed);
}

namespace {
void addGlyphs(const VectorSettings& s, const FieldFrame& f, VectorLines& out) {
  for (const vector::Glyph& g : glyphsOf(s, f)) {
    const color::Rgb c = speedColor(f, g.speed);
    const glm::vec4 rgba(c.r, c.g, c.b, 0.95f);
    const vector::GlyphOutline shape = vector::glyphOutline(g, s.glyphKind);
    if (shape.hasLine) {
      out.segments.insert(out.segments.end(), {shape.line[0], shape.line[1]});
      out.colors.insert(out.colors.end(), 2, rgba);
    }
    if (shape.hasTriangle) {
      out.triangles.insert(out.triangles.end(), {shape.triangle[0], shape.triangle[1], shape.triangle[2]});
      out.triangleColors.insert(out.triangleColors.end(), 3, rgba);
    }
  }
}
}  // namespace

VectorLines vectorLines(const VectorSettings& s, const FieldFrame& f, bool heightplot) {
  VectorLines out;
  vectorLines(s, f, heightplot, out);
  out.segments.insert(out.segments.begin(), out.borrowed.begin(), out.borrowed.end());  // owned: no borrowing
  out.borrowed = {};
  return out;
}

void vectorLines(const VectorSettings& s, const FieldFrame& f, bool heightplot, VectorLines& out) {
  out.borrowed = {};
  out.segments.clear();
  out.colors.clear();
  out.triangles.clear();
  out.triangleColors.clear();
  if (!heightplot && s.lineWidth > 1.0f) return;
  const bool particles = s.particles != vector::ParticleMode::Off;
  if (s.streamlines && !heightplot && !particles && !s.speedColor) {  // white lines alone: the frame's own
    out.borrowed = f.streamlineSegments;
    return;
  }
  if (s.streamlines) out.segments.assign(f.streamlineSegments.begin(), f.streamlineSegments.end());
  if (particles || s.speedColor || heightplot) {  // a colour per point
    const bool bySpeed = s.speedColor && f.streamlineSpeeds.size() == out.segments.size();
    for (size_t i = 0; i < out.segments.size(); ++i) {
      const color::Rgb c = bySpeed ? speedColor(f, f.streamlineSpeeds[i]) : color::Rgb{1.0f, 1.0f, 1.0f};
      out.colors.emplace_back(c.r, c.g, c.b, bySpeed ? 0.9f : (heightplot ? 1.0f : 0.8f));
    }
  }
  if (particles) particleSegments(f, out.segments, out.colors);
  if (heightplot && s.glyphs && !f.velocity.empty()) addGlyphs(s, f, out);
}

color::Rgb speedColor(const FieldFrame& f, float speed) {
  if (f.table.empty()) return {1.0f, 1.0f, 1.0f};
  const float t = f.maxSpeed > 0.0f ? std::clamp(speed / f.maxSpeed, 0.0f, 1.0f) : 0.0f;
  return f.table[static_cast<size_t>(t * static_cast<float>(f.table.size() - 1) + 0.5f)];
}

void updateIsolines(const smoke::SmokeSolver& solver, const ViewSettings& vs, FieldFrame& f) {
  const IsolineSettings& is = vs.isolines;
  // Follow the colour range every frame, panel open or not.
  f.isolineRange = is.useColormapRange ? field::Range{f.mapping.clampMin, f.mapping.clampMax}
                                       : field::Range{is.rangeMin, is.rangeMax};
  f.isoLevels.clear();
  f.isoLines.clear();
  f.isoSegments = 0;
  if (!is.enabled) return;
  const auto t0 = std::chrono::steady_clock::now();
  field::ScalarGrid storage;
  f.isoSource = sourceField(solver, f, is.source, storage);
  isolines::Options opt;
  opt.placement = is.placement;
  opt.decider = is.decider;
  opt.periodic = true;  // the smoke grid wraps
  for (float v : isolines::isolineLevels(is.count, f.isolineRange.min, f.isolineRange.max)) {
    f.isoLevels.push_back({v, isolines::marchingSquares(f.isoSource, v, opt)});
    f.isoSegments += f.isoLevels.back().segments.size();
    f.isoLines.push_back(isolines::stitch(f.isoLevels.back().segments));
  }
  f.isoMs = std::chrono::duration<float, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

ColormapSettings shownColormap(const ViewSettings& vs, const FieldFrame& f) {
  ColormapSettings c = vs.colormap;
  c.mapping = f.mapping;
  return c;
}

std::string isolinesFileText(const FieldFrame& f, const ViewSettings& vs, const std::string& path) {
  const bool svg = path.size() >= 4 && path.compare(path.size() - 4, 4, ".svg") == 0;
  if (!svg) return isolines::toJson(f.isoLevels);
  const auto& table = f.table;
  std::vector<std::string> colors;
  for (const auto& l : f.isoLevels) {
    const color::Rgb c =
        vs.isolines.colorByValue ? color::mapValue(f.mapping, table, l.value) : color::Rgb{0.1f, 0.1f, 0.1f};
    char b[8];
    std::snprintf(b, sizeof b, "#%02x%02x%02x", int(c.r * 255), int(c.g * 255), int(c.b * 255));
    colors.push_back(b);
  }
  return isolines::toSvg(f.isoLevels, f.shown.width, f.shown.height, colors);
}

}  // namespace vislab::app
