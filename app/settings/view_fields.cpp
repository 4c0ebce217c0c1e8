#include "settings/view_fields.h"

#include <vector>

#include "vislab/color/colormap.h"
#include "vislab/filters/sobel.h"
#include "vislab/isolines/marching_squares.h"

namespace vislab::app {

using fields::field;

const fields::EnumNames& isolineSourceNames() {
  static constexpr const char* kNames[] = {"shown", "density", "velocity", "force"};
  static_assert(std::size(kNames) == static_cast<size_t>(IsolineSource::ForceMagnitude) + 1,
                "a name per value, in order");
  static constexpr const char* kLabels[] = {"shown field", "density", "velocity magnitude", "force magnitude"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}

const fields::EnumNames& heightColorModeNames() {
  static constexpr const char* kNames[] = {"colormap", "gradient", "bivariate"};
  static const fields::EnumNames names{kNames, {}};
  return names;
}

const fields::EnumNames& compareLayoutNames() {
  static constexpr const char* kNames[] = {"side-by-side", "wipe", "difference", "flicker"};
  static_assert(std::size(kNames) == static_cast<size_t>(CompareLayout::Flicker) + 1, "a name per value, in order");
  static constexpr const char* kLabels[] = {"side by side", "wipe", "difference |A - B|", "flicker A / B"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}

std::span<const fields::Field<AppState>> appFields() {
  static const std::vector<fields::Field<AppState>> t = {
      field<&AppState::view>({"view", nullptr, -1, nullptr, "view", "What the main area shows."}, 0, 0, 0,
                             &viewNames()),
  };
  return t;
}

std::span<const fields::Field<SimulationSettings>> simulationFields() {
  using S = SimulationSettings;
  static const std::vector<fields::Field<S>> t = {
      field<&S::running>({"running", nullptr, -1, nullptr, "running", "Play or pause the simulation."}, 0, 1, 0),
      field<&S::field>({"field", nullptr, -1, nullptr, "field shown", "The simulation's field the 2D view shows."}, 0,
                       0, 0, &smoke::smokeFieldNames()),
      field<&S::stepsPerSecond>({"stepsPerSecond", nullptr, -1, nullptr, "steps per second",
                                 "Simulation rate on the lab clock (at most 8 steps a frame)."},
                                1, 240, 0),
      field<&S::autoStir>({"autoStir", nullptr, -1, nullptr, "demo stirring",
                           "A source circling the centre stirs the fluid until you drag the mouse over the field."},
                          0, 1, 0),
      field<&S::replayFrame>({"replayFrame", nullptr, -1, nullptr, "frame",
                              "The recorded frame shown (a replay: the Simulation panel's replay field)."},
                             0, 1e7, 0),
  };
  return t;
}

std::span<const fields::Field<smoke::SmokeParams>> smokeParamsFields() {
  using S = smoke::SmokeParams;
  static const std::vector<fields::Field<S>> t = {
      field<&S::dim>({"dim", nullptr, -1, nullptr, "grid size",
                      "n x n cells (even, 16..512); changing it restarts the simulation. Default 64."},
                     16, 512, 0),
      field<&S::timeStep>({"timeStep", nullptr, -1, nullptr, "time step",
                           "dt of one step. Default 0.4 (the original Smoke framework)."},
                          0.01, 2, 0),
      field<&S::viscosity>({"viscosity", nullptr, -1, nullptr, "viscosity",
                            "Kinematic viscosity: velocity decays by exp(-k^2 dt visc) per step. Default 0.001."},
                           0, 0.1, fields::kLogarithmic),
      field<&S::injectedDensity>({"injectedDensity", nullptr, -1, nullptr, "injected density",
                                  "Density set at the cell under the mouse while dragging. Default 10."},
                                 0.1, 100, 0),
  };
  return t;
}

std::span<const fields::Field<filters::PreprocessOptions>> preprocessingFields() {
  using S = filters::PreprocessOptions;
  static const std::vector<fields::Field<S>> t = {
      field<&S::quantize>({"quantize", nullptr, -1, nullptr, "quantization",
                           "Map the field to integers 0..255, keep the top n bits: q = floor(u / 2^(8-n)). The "
                           "colormap range becomes [0, 2^n - 1]."},
                          0, 1, 0),
      field<&S::bits>({"bits", nullptr, -1, nullptr, "bits", "1, 2, 4 or 8 bits kept (others are treated as 8)."}, 1, 8,
                      0),
      field<&S::blur>({"blur", nullptr, -1, nullptr, "Gaussian blur (3x3)",
                       "Kernel [1 2 1; 2 4 2; 1 2 1] / 16, wrapping at the borders. Try it after 1-bit quantization."},
                      0, 1, 0),
      field<&S::gradients>({"gradients", nullptr, -1, nullptr, "Sobel gradients",
                            "Show the Sobel gradient of the (quantized, blurred) field instead of the field."},
                           0, 1, 0),
      field<&S::gradientPart>({"gradientPart", nullptr, -1, nullptr, "show",
                               "x (gx), y (gy), the magnitude sqrt(gx^2 + gy^2) or the direction atan2(gy, gx) in "
                               "radians."},
                              0, 0, 0, &filters::gradientPartNames()),
  };
  return t;
}

std::span<const fields::Field<ColormapSettings>> colormapFields() {
  using S = ColormapSettings;
  static const std::vector<fields::Field<S>> t = {
      field<&S::kind>({"kind", "name", -1, nullptr, "map", "The colour map."}, 0, 0, 0, &color::colormapNames()),
      field<&S::numColors>({"numColors", nullptr, -1, nullptr, "colours",
                            "N colours sampled evenly from the map (linear interpolation between table entries). "
                            "256 = the full table."},
                           2, 256, 0),
      field<&S::autoRange>({"autoRange", nullptr, -1, nullptr, "auto range",
                            "Follow the shown field's min and max every frame. Quantization forces [0, 2^n - 1]."},
                           0, 1, 0),
      field<&S::linearFilter>({"linearFilter", nullptr, -1, nullptr, "smooth (linear) texture filtering",
                               "Interpolate the 2D view's texture between cells."},
                              0, 1, 0),
  };
  return t;
}

std::span<const fields::Field<color::ColorMapping>> colorMappingFields() {
  using S = color::ColorMapping;
  static const std::vector<fields::Field<S>> t = {
      field<&S::clampMin>({"clampMin", nullptr, -1, nullptr, "clamp min", "Values below are clamped."}, -1e30, 1e30, 0),
      field<&S::clampMax>({"clampMax", nullptr, -1, nullptr, "clamp max", "Values above are clamped."}, -1e30, 1e30, 0),
      field<&S::scaling>({"scaling", nullptr, -1, nullptr, "scaling",
                          "Logarithmic: t = log(1 + v - min) / log(1 + max - min), defined for any range."},
                         0, 0, 0, &color::scalingNames()),
      field<&S::distinctOutOfRange>({"distinctOutOfRange", nullptr, -1, nullptr, "own colours outside range",
                                     "Values outside get their own colours."},
                                    0, 1, 0),
      field<&S::belowColor>({"belowColor", nullptr, -1, nullptr, "below", "Colour below the range."}, 0, 1, 0),
      field<&S::aboveColor>({"aboveColor", nullptr, -1, nullptr, "above", "Colour above the range."}, 0, 1, 0),
      field<&S::nanColor>({"nanColor", nullptr, -1, nullptr, "NaN", "Colour of NaN values."}, 0, 1, 0),
      field<&S::diverging>(
          {"diverging", nullptr, -1, nullptr, "diverging centre", "The centre value maps to the middle of the map."}, 0,
          1, 0),
      field<&S::centerValue>({"centerValue", nullptr, -1, nullptr, "centre", "Centre of a diverging map."}, -1e30, 1e30,
                             0),
  };
  return t;
}

std::span<const fields::Field<HeightplotSettings>> heightplotFields() {
  using S = HeightplotSettings;
  static const std::vector<fields::Field<S>> t = {
      field<&S::heightScale>({"heightScale", nullptr, -1, nullptr, "height scale",
                              "Height of the colormap's clamp range, as a fraction of the plot's width. Default 0.3."},
                             0, 2, 0),
      field<&S::heightSource>({"heightSource", nullptr, -1, nullptr, "height from", "The field that gives the height."},
                              0, 0, 0, &isolineSourceNames()),
      field<&S::colorSource>({"colorSource", nullptr, -1, nullptr, "colour from", "The field that gives the colour."},
                             0, 0, 0, &isolineSourceNames()),
      field<&S::colorMode>(
          {"colorMode", nullptr, -1, nullptr, "colour",
           "Gradient: |dh/dx| in red, |dh/dy| in green. Bivariate: the gradient magnitude, clamped to [0, 1], "
           "mixes grey (0.3, 0.3, 0.3) at 0 to the colormap colour at 1."},
          0, 0, 0, &heightColorModeNames()),
      field<&S::gradientScale>({"gradientScale", nullptr, -1, nullptr, "gradient scale",
                                "Gradients are multiplied by this before display and clamping."},
                               0.01, 100, 0),
      field<&S::shading>({"shading", nullptr, -1, nullptr, "Gouraud shading", "Phong's reflection per vertex."}, 0, 1,
                         0),
      field<&S::material, 0>({"ambient", "material", 0, nullptr, "k_a", "Ambient coefficient."}, 0, 1, 0),
      field<&S::material, 1>({"diffuse", "material", 1, nullptr, "k_d", "Diffuse coefficient."}, 0, 1, 0),
      field<&S::material, 2>({"specular", "material", 2, nullptr, "k_s", "Specular coefficient."}, 0, 1, 0),
      field<&S::material, 3>({"specularPower", "material", 3, nullptr, "alpha",
                              "Phong reflection per vertex: k_a + k_d max(N.L, 0) times the colour, plus k_s "
                              "max(R.V, 0)^alpha. Defaults (0.5, 0.5, 1.0, 5.0) as in the original framework."},
                             1, 200, 0),
      field<&S::light, 0>({"lightX", "light", 0, nullptr, "light x", "Light position (plot 500 wide)."}, -1e4, 1e4, 0),
      field<&S::light, 1>({"lightY", "light", 1, nullptr, "light y", "Light position."}, -1e4, 1e4, 0),
      field<&S::light, 2>({"lightZ", "light", 2, nullptr, "light z", "Light position."}, -1e4, 1e4, 0),
      field<&S::wireframe>({"wireframe", nullptr, -1, nullptr, "wireframe", "Grid lines over the surface."}, 0, 1, 0),
  };
  return t;
}

std::span<const fields::Field<render::OrbitCamera>> orbitCameraFields() {
  using S = render::OrbitCamera;
  static const std::vector<fields::Field<S>> t = {
      field<&S::target>({"target", nullptr, -1, nullptr, "target", "The point looked at."}, -1e6, 1e6, 0),
      field<&S::yawDeg>({"yawDeg", "yaw", -1, nullptr, "yaw", "Rotation about the up axis, degrees."}, -1e6, 1e6, 0),
      field<&S::pitchDeg>({"pitchDeg", "pitch", -1, nullptr, "pitch", "Elevation, degrees."}, -89, 89, 0),
      field<&S::distance>({"distance", nullptr, -1, nullptr, "distance", "From the target."}, 1e-3, 1e6, 0),
      field<&S::fovYDeg>({"fovYDeg", "fovY", -1, nullptr, "field of view", "Vertical, degrees."}, 1, 170, 0),
  };
  return t;
}

const fields::EnumNames& seedModeNames() {
  static constexpr const char* kNames[] = {"grid", "even", "rake", "points"};
  static_assert(std::size(kNames) == static_cast<size_t>(SeedMode::Points) + 1, "a name per value, in order");
  static constexpr const char* kLabels[] = {"grid", "evenly spaced", "rake (Shift+drag)", "points (Shift+click)"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}

namespace {
// The Vector field panel's glyph and streamline rows (vectorFields() continues with the particles and LIC).
std::vector<fields::Field<VectorSettings>> glyphAndStreamlineFields() {
  using S = VectorSettings;
  return {
      field<&S::glyphs>({"glyphs", nullptr, -1, nullptr, "glyphs", "Draw the velocity as glyphs."}, 0, 1, 0),
      field<&S::glyphsX>({"glyphsX", nullptr, -1, nullptr, "glyphs across",
                          "Glyph columns: the velocity is sampled (bilinear) at their centres, whatever the grid."},
                         2, 128, 0),
      field<&S::glyphsY>({"glyphsY", nullptr, -1, nullptr, "glyphs down", "Glyph rows."}, 2, 128, 0),
      field<&S::glyphKind>({"glyphKind", nullptr, -1, nullptr, "glyph", "Hedgehog lines, arrows or triangles."}, 0, 0,
                           0, &vector::glyphKindNames()),
      field<&S::glyphPlacement>({"glyphPlacement", nullptr, -1, nullptr, "placement",
                                 "Grid: the cells' centres; jittered: a random offset within each cell (no grid "
                                 "pattern to read as flow); Poisson disc (Bridson 2007): random points no closer "
                                 "than a spacing, about as many as the grid."},
                                0, 0, 0, &vector::glyphPlacementNames()),
      field<&S::glyphLength>({"glyphLength", nullptr, -1, nullptr, "length",
                              "Linear in the speed; logarithmic (log(1 + 100 s / max) / log 101: slow flow stays "
                              "visible); clamped (full length from half the largest speed on); fixed (the colour "
                              "alone carries the speed)."},
                             0, 0, 0, &vector::glyphLengthNames()),
      field<&S::glyphScale>({"glyphScale", nullptr, -1, nullptr, "glyph length",
                             "The fastest glyph's length in glyph cells; the others scale linearly with the speed "
                             "(colour: the speed through the colormap)."},
                            0.1, 4, 0),
      field<&S::streamlines>({"streamlines", nullptr, -1, nullptr, "streamlines",
                              "Streamlines of the live velocity (periodic), seeded on a grid."},
                             0, 1, 0),
      field<&S::seeding>({"seeding", nullptr, -1, nullptr, "seeding",
                          "A grid of seeds, or evenly spaced lines (Jobard and Lefer 1997): each line stops where it "
                          "comes within half the separation of another, and new seeds are taken at the separation "
                          "beside the lines until the domain is full; a rake of N seeds (Shift+drag on the 2D view "
                          "draws it), or points (Shift+click on the 2D view adds one)."},
                         0, 0, 0, &seedModeNames()),
      field<&S::separation>(
          {"separation", nullptr, -1, nullptr, "separation", "Evenly spaced lines: cells between neighbouring lines."},
          1, 32, 0),
      field<&S::rakeX0>({"rakeX0", nullptr, -1, nullptr, "rake x0", "The rake's first end, cells."}, -1e4, 1e4, 0),
      field<&S::rakeY0>({"rakeY0", nullptr, -1, nullptr, "rake y0", "Cells (y up, as the grid)."}, -1e4, 1e4, 0),
      field<&S::rakeX1>({"rakeX1", nullptr, -1, nullptr, "rake x1", "The rake's other end, cells."}, -1e4, 1e4, 0),
      field<&S::rakeY1>({"rakeY1", nullptr, -1, nullptr, "rake y1", "Cells."}, -1e4, 1e4, 0),
      field<&S::rakeSeeds>({"rakeSeeds", nullptr, -1, nullptr, "seeds on the rake",
                            "Evenly spaced from one end to the other, both included (as --seeds rake:...)."},
                           1, 1000, 0),
      field<&S::seedsX>({"seedsX", nullptr, -1, nullptr, "seeds across", "Seed columns."}, 1, 64, 0),
      field<&S::seedsY>({"seedsY", nullptr, -1, nullptr, "seeds down", "Seed rows."}, 1, 64, 0),
      field<&S::integrator>({"integrator", nullptr, -1, nullptr, "integrator",
                             "Euler, RK2 (midpoint), RK4, or RK45 (Dormand-Prince with error control)."},
                            0, 0, 0, &vector::integratorNames()),
      field<&S::step>({"step", nullptr, -1, nullptr, "step",
                       "Cells of arc length per step over v / |v| (as vtkStreamTracer's length unit)."},
                      0.05, 4, 0),
      field<&S::maxSteps>({"maxSteps", nullptr, -1, nullptr, "max steps", "Steps per line and direction."}, 1, 5000, 0),
      field<&S::bothDirections>(
          {"bothDirections", nullptr, -1, nullptr, "both directions", "Integrate forward and backward from each seed."},
          0, 1, 0),
      field<&S::lineWidth>({"lineWidth", nullptr, -1, nullptr, "line width",
                            "Pixels. 1: streamlines are drawn on the CPU into an overlay the view's shader lays over "
                            "the field (thousands stay fast under software OpenGL); wider: as overlay polygons, "
                            "slower. Trails use it too."},
                           1, 6, 0),
      field<&S::speedColor>({"speedColor", nullptr, -1, nullptr, "colour by speed",
                             "Each point of a line in the colour of its speed, over [0, the largest speed] through "
                             "the colormap (as the glyphs)."},
                            0, 1, 0),
      field<&S::speedWidth>({"speedWidth", nullptr, -1, nullptr, "width by speed",
                             "Lines wider than a pixel taper where the flow is slow: line width x (0.25 + 0.75 "
                             "|v| / largest speed)."},
                            0, 1, 0),
  };
}
}  // namespace

std::span<const fields::Field<VectorSettings>> vectorFields() {
  using S = VectorSettings;
  static const std::vector<fields::Field<S>> t = [] {
    std::vector<fields::Field<S>> rows = glyphAndStreamlineFields();
    rows.insert(
        rows.end(),
        {
            field<&S::particles>(
                {"particles", nullptr, -1, nullptr, "particles",
                 "Pathlines: particles from the seed grid carried by the changing flow, each drawn with "
                 "its trail; streaklines: particles released from each seed every step, joined in order "
                 "(dye from a nozzle). In a steady flow both are streamlines."},
                0, 0, 0, &vector::particleModeNames()),
            field<&S::trail>({"trail", nullptr, -1, nullptr, "trail",
                              "Points kept per pathline (its last steps), particles per streakline."},
                             2, 1000, 0),
            field<&S::lifetime>({"lifetime", nullptr, -1, nullptr, "lifetime",
                                 "Pathlines: steps before a particle starts again from its seed (0: never), so the "
                                 "particles do not all gather where the flow converges."},
                                0, 10000, 0),
            field<&S::streakGap>(
                {"streakGap", nullptr, -1, nullptr, "refine gaps",
                 "Streaklines: where two neighbouring particles drift more than this many cells apart (the flow "
                 "stretches the streak), particles are inserted between them where ones released in between would "
                 "be (a Hermite curve over the release times), so the streak stays a curve. 0: never."},
                0, 8, 0),
            field<&S::lic>({"lic", nullptr, -1, nullptr, "LIC",
                            "Shade the 2D view with the line integral convolution of "
                            "the velocity: white noise smeared along the flow."},
                           0, 1, 0),
            field<&S::licLength>({"licLength", nullptr, -1, nullptr, "kernel length",
                                  "Cells each way along the flow that each pixel averages: longer, smoother streaks."},
                                 1, 100, 0),
            field<&S::licStrength>(
                {"licStrength", nullptr, -1, nullptr, "strength",
                 "0: the colormap alone; 1: the colours times the LIC texture (2 x its brightness)."},
                0, 1, 0),
            field<&S::licContrast>({"licContrast", nullptr, -1, nullptr, "contrast",
                                    "1: the LIC's mean +- 2.5 standard deviations span dark to bright; more: harder."},
                                   0.25, 4, 0),
            field<&S::licSeed>({"licSeed", nullptr, -1, nullptr, "noise seed", "The white noise's seed."}, 1, 1000, 0),
            field<&S::licAnimate>(
                {"licAnimate", nullptr, -1, nullptr, "animate",
                 "A ripple on the kernel (each sample m cells along weighs 1 + cos(2 pi m / wavelength + "
                 "phase)) whose phase follows the lab's clock, so the streaks flow downstream (Cabral and "
                 "Leedom 1993; Forssell 1994). `vislab lic --ripple W --phase P` makes one frame."},
                0, 1, 0),
            field<&S::licRipple>({"licRipple", nullptr, -1, nullptr, "wavelength",
                                  "Cells from one ripple of the kernel to the next: the spacing of the moving "
                                  "pulses."},
                                 2, 64, 0),
            field<&S::licSpeed>({"licSpeed", nullptr, -1, nullptr, "speed",
                                 "Cells per second the picture flows downstream (the phase rises by 2 pi speed t / "
                                 "wavelength); the same for every pixel, whatever the flow's speed."},
                                0, 64, 0),
        });
    return rows;
  }();
  return t;
}

std::span<const fields::Field<IsolineSettings>> isolineFields() {
  using S = IsolineSettings;
  static const std::vector<fields::Field<S>> t = {
      field<&S::enabled>({"enabled", nullptr, -1, nullptr, "show isolines", "Draw the isolines."}, 0, 1, 0),
      field<&S::count>({"count", nullptr, -1, nullptr, "number of lines",
                        "n isovalues rho_k = min + k (max - min) / (n - 1); one line gives rho = min."},
                       1, 50, 0),
      field<&S::rangeMin>({"rangeMin", nullptr, -1, nullptr, "range min",
                           "First isovalue. Cells with a NaN corner give no segment; a constant field gives no line."},
                          -1e30, 1e30, 0),
      field<&S::rangeMax>({"rangeMax", nullptr, -1, nullptr, "range max", "Last isovalue."}, -1e30, 1e30, 0),
      field<&S::useColormapRange>({"useColormapRange", nullptr, -1, nullptr, "use colormap range",
                                   "Follow the colormap's effective range every frame."},
                                  0, 1, 0),
      field<&S::placement>({"placement", "interp", -1, nullptr, "interpolation",
                            "End points at edge midpoints, or interpolated linearly along the edge."},
                           0, 0, 0, &isolines::placementNames()),
      field<&S::decider>({"decider", nullptr, -1, nullptr, "saddle decider",
                          "Cases 5 and 10 (opposite corners above rho) are ambiguous. Midpoint: compare the "
                          "average of the four corners with rho. Asymptotic: compare the bilinear interpolant's "
                          "saddle value (v0 v2 - v1 v3) / (v0 + v2 - v1 - v3)."},
                         0, 0, 0, &isolines::deciderNames()),
      field<&S::source>({"source", nullptr, -1, nullptr, "field", "The field the lines follow."}, 0, 0, 0,
                        &isolineSourceNames()),
      field<&S::colorByValue>(
          {"colorByValue", nullptr, -1, nullptr, "colour by value", "Each line in its value's colour."}, 0, 1, 0),
      field<&S::color>({"color", nullptr, -1, nullptr, "colour", "The lines' single colour."}, 0, 1, 0),
      field<&S::lineWidth>({"lineWidth", nullptr, -1, nullptr, "line width", "Pixels."}, 0.5, 6, 0),
      field<&S::labels>({"labels", nullptr, -1, nullptr, "value labels", "Value labels along the lines."}, 0, 1, 0),
  };
  return t;
}

std::span<const fields::Field<CompareSettings>> compareFields() {
  using S = CompareSettings;
  static const std::vector<fields::Field<S>> t = {
      field<&S::enabled>({"enabled", nullptr, -1, nullptr, "compare A / B",
                          "Show A and B. Turning it on copies the current settings into B. The camera, the "
                          "simulation and the time stay shared."},
                         0, 1, 0),
      field<&S::layout>(
          {"layout", nullptr, -1, nullptr, "layout", "Side by side, a wipe, the difference, or A and B in turn."}, 0, 0,
          0, &compareLayoutNames()),
      field<&S::wipe>({"wipe", nullptr, -1, nullptr, "wipe", "Wipe line, a fraction of the width from the left."}, 0, 1,
                      0),
      field<&S::gain>({"gain", nullptr, -1, nullptr, "gain",
                       "Each channel shows |A - B| x gain, clamped: black where the two agree."},
                      1, 100, 0),
      field<&S::flickerRate>({"flickerRate", nullptr, -1, nullptr, "flicker rate",
                              "A and B alternate this many times a second, in the same place: the eye catches "
                              "small shifts that side by side hides."},
                             0.25, 15, 0),
      field<&S::editB>({"editB", nullptr, -1, nullptr, "edit B", "The panels edit B instead of A."}, 0, 1, 0),
  };
  return t;
}

const fields::EnumNames& playModeNames() {
  static constexpr const char* kNames[] = {"once", "loop", "bounce"};
  static_assert(std::size(kNames) == static_cast<size_t>(PlayMode::Bounce) + 1, "a name per value, in order");
  static constexpr const char* kLabels[] = {"once", "loop", "bounce (back and forth)"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}

std::span<const fields::Field<TimelineSettings>> timelineFields() {
  using S = TimelineSettings;
  static const std::vector<fields::Field<S>> t = {
      field<&S::playing>({"playing", nullptr, -1, nullptr, "playing", "The series plays."}, 0, 1, 0),
      field<&S::framesPerSecond>({"framesPerSecond", "fps", -1, nullptr, "frames per second",
                                  "At most: a frame still being read is waited for (the view shows the last one and "
                                  "says so), never skipped."},
                                 0.1, 120, 0),
      field<&S::mode>({"mode", nullptr, -1, nullptr, "at the end",
                       "Stop at the last frame, start again at the first, or play back and forth."},
                      0, 0, 0, &playModeNames()),
  };
  return t;
}

std::span<const fields::Field<AnimationSettings>> animationFields() {
  using S = AnimationSettings;
  static const std::vector<fields::Field<S>> t = {
      field<&S::duration>({"duration", nullptr, -1, nullptr, "duration",
                           "Seconds the animation lasts (0: up to its last key); `vislab animate` renders this long."},
                          0, 3600, 0),
      field<&S::time>({"time", nullptr, -1, nullptr, "time", "The animation's playhead, seconds."}, 0, 3600, 0),
      field<&S::playing>({"playing", nullptr, -1, nullptr, "playing", "The keyframes play."}, 0, 1, 0),
      field<&S::loop>({"loop", nullptr, -1, nullptr, "loop", "Start again at the end (else stop there)."}, 0, 1, 0),
  };
  return t;
}

std::span<const fields::Field<AnimationKey>> animationKeyFields() {
  using S = AnimationKey;
  static const std::vector<fields::Field<S>> t = {
      field<&S::time>(
          {"time", "t", -1, nullptr, "s", "The key's time, seconds: drag it (or Ctrl+click and type) to move the key."},
          0, 1e5, 0),
  };
  return t;
}

std::span<const fields::Field<AnimationTrack>> animationTrackFields() {
  using S = AnimationTrack;
  static const std::vector<fields::Field<S>> t = {
      field<&S::interp>({"interp", nullptr, -1, nullptr, "interpolation",
                         "Between keys: hold (step), straight (linear) or a smooth curve through them (Catmull-Rom). "
                         "Whole numbers are rounded; names, switches and text always step."},
                        0, 0, 0, &anim::interpNames()),
      field<&S::ease>({"ease", nullptr, -1, nullptr, "ease",
                       "Each segment starts slowly (in), ends slowly (out), or both (in-out)."},
                      0, 0, 0, &anim::easeNames()),
  };
  return t;
}

}  // namespace vislab::app
