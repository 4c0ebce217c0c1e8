#pragma once
// Streamlines of a 2D vector field (vector_field.h): fixed-step Euler, RK2 (midpoint) and RK4, and RK45
// (Dormand and Prince 1980) with error control, as vtkStreamTracer offers them; forward, backward or both,
// stopped by length, steps, speed or leaving a non-periodic domain.
#include <functional>
#include <string>
#include <vector>

#include "vislab/util/fields.h"
#include "vislab/vector/vector_field.h"

namespace vislab::vector {

enum class Integrator { Euler, RK2, RK4, RK45 };
const fields::EnumNames& integratorNames();  // "euler", "rk2", "rk4", "rk45"
enum class Direction { Forward, Backward, Both };
const fields::EnumNames& directionNames();  // "forward", "backward", "both"
// Length: a step of size S follows the normalised field v / |v| (every stage normalises), so S is arc length
// in cells as vtkStreamTracer's length unit has it; Time: S is a time step over the field as given.
enum class StepUnit { Length, Time };
const fields::EnumNames& stepUnitNames();  // "length", "time"

struct StreamlineOptions {
  Integrator integrator = Integrator::RK4;
  float step = 0.2f;  // cells of arc length (or time); RK45's initial step
  StepUnit unit = StepUnit::Length;
  float maxLength = 1000.0f;    // arc length, cells
  int maxSteps = 2000;          // accepted steps
  float terminalSpeed = 1e-6f;  // stop where |v| falls below this
  Direction direction = Direction::Forward;
  bool periodic = false;                  // the grid wraps; otherwise a line stops where it leaves the domain
  float tolerance = 1e-6f;                // RK45: largest local error per step, cells
  float minStep = 1e-3f, maxStep = 2.0f;  // RK45's step range
  // Fixed steps in float, eight lines at once with AVX2 where the processor has it (else as in double): within
  // about 1e-4 cells of the double lines over hundreds of steps, for drawing a thousand lines every frame.
  bool singlePrecision = false;
};

struct Streamline {
  glm::vec2 seed{0.0f};
  std::vector<glm::dvec2> points;  // in integration order from the seed (the seed first); periodic lines are
                                   // unwrapped (continuous), so a line that crosses a border leaves [0, W)
  bool backward = false;
};

// One streamline from seed, forward or backward; accept (optional) is asked about every new point, and the
// line stops before the first one it refuses (evenly spaced lines stop near their neighbours so).
Streamline traceStreamline(const VectorGrid& v, glm::dvec2 seed, const StreamlineOptions& o, bool backward,
                           const std::function<bool(glm::dvec2)>& accept = {});
// One streamline per seed and direction (Both: the forward line, then the backward one, as two entries).
std::vector<Streamline> traceStreamlines(const VectorGrid& v, const std::vector<glm::vec2>& seeds,
                                         const StreamlineOptions& o);
// The same into out, whose lines keep their point buffers: a caller tracing every frame allocates them once (fresh
// buffers cost a thousand allocations and the kernel's fresh pages every frame).
void traceStreamlines(const VectorGrid& v, const std::vector<glm::vec2>& seeds, const StreamlineOptions& o,
                      std::vector<Streamline>& out);

// n seeds evenly spaced from a to b, both ends included (n = 1: a).
std::vector<glm::vec2> rakeSeeds(glm::vec2 a, glm::vec2 b, int n);
// nx x ny seeds at the centres of an even partition of [0, w - 1] x [0, h - 1].
std::vector<glm::vec2> gridSeeds(int nx, int ny, int w, int h);
// "rake:x0,y0,x1,y1,N" or "grid:NxM" (for a w x h field); throws vislab::Error("--seeds ...", why).
std::vector<glm::vec2> parseSeeds(const std::string& text, int w, int h);

// The lines as segments (two points each) inside the periodic w x h domain: each unwrapped line shifted back by
// whole periods, a segment whose ends fall in different periods left out (it crosses the border). What the
// views draw segment by segment. tolerance > 0 first simplifies each line (util::simplifyPolyline, in cells): a
// software rasteriser pays per segment, and a fraction of a pixel does not show.
std::vector<glm::vec2> wrappedSegments(const std::vector<Streamline>& lines, int w, int h, float tolerance = 0.0f);
// The same into out (resized; its buffer is kept, so a caller drawing every frame allocates it once).
void wrappedSegments(const std::vector<Streamline>& lines, int w, int h, float tolerance, std::vector<glm::vec2>& out);

// {"streamlines": [{"seed": [x, y], "points": [[x, y], ...]}, ...]}
std::string streamlinesJson(const std::vector<Streamline>& lines);
// The lines as SVG polylines over a w x h field (row 0 at the bottom, as the isolines' SVG).
std::string streamlinesSvg(const std::vector<Streamline>& lines, int w, int h);

}  // namespace vislab::vector
