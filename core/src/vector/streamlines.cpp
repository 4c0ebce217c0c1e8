#include "vislab/vector/streamlines.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <span>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>

#include "streamline_lanes.h"
#include "vislab/util/error.h"
#include "vislab/util/simplify.h"

namespace vislab::vector {

const fields::EnumNames& integratorNames() {
  static constexpr const char* kNames[] = {"euler", "rk2", "rk4", "rk45"};
  static_assert(std::size(kNames) == static_cast<size_t>(Integrator::RK45) + 1, "a name per value, in order");
  static const fields::EnumNames names{kNames, {}};
  return names;
}
const fields::EnumNames& directionNames() {
  static constexpr const char* kNames[] = {"forward", "backward", "both"};
  static_assert(std::size(kNames) == static_cast<size_t>(Direction::Both) + 1, "a name per value, in order");
  static const fields::EnumNames names{kNames, {}};
  return names;
}
const fields::EnumNames& stepUnitNames() {
  static constexpr const char* kNames[] = {"length", "time"};
  static_assert(std::size(kNames) == static_cast<size_t>(StepUnit::Time) + 1, "a name per value, in order");
  static const fields::EnumNames names{kNames, {}};
  return names;
}

namespace {
// The integrated field: v, or v / |v| for arc-length steps; sign -1 integrates backward. `ok` goes false where
// the speed is below the terminal speed (the line stops there).
struct Rhs {
  const VectorGrid& v;
  const StreamlineOptions& o;
  double sign;
  glm::dvec2 operator()(glm::dvec2 p, bool& ok) const {
    const glm::dvec2 u = sampleBilinear(v, p, o.periodic);
    const double speed = glm::length(u);
    if (!(speed >= o.terminalSpeed) || speed == 0.0) {
      ok = false;
      return glm::dvec2(0.0);
    }
    return sign * (o.unit == StepUnit::Length ? u / speed : u);
  }
};

// One fixed step of size h from p (Euler, the midpoint rule, classical RK4).
glm::dvec2 fixedStep(const Rhs& f, Integrator m, glm::dvec2 p, double h, bool& ok) {
  const glm::dvec2 k1 = f(p, ok);
  if (m == Integrator::Euler) return p + h * k1;
  if (m == Integrator::RK2) return p + h * f(p + 0.5 * h * k1, ok);
  const glm::dvec2 k2 = f(p + 0.5 * h * k1, ok), k3 = f(p + 0.5 * h * k2, ok), k4 = f(p + h * k3, ok);
  return p + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// One Dormand-Prince 5(4) step: the fifth-order result and the difference to the embedded fourth-order one
// (Dormand and Prince 1980's tableau).
glm::dvec2 dormandPrince(const Rhs& f, glm::dvec2 p, double h, bool& ok, double& error) {
  const glm::dvec2 k1 = f(p, ok);
  const glm::dvec2 k2 = f(p + h * (1.0 / 5.0) * k1, ok);
  const glm::dvec2 k3 = f(p + h * ((3.0 / 40.0) * k1 + (9.0 / 40.0) * k2), ok);
  const glm::dvec2 k4 = f(p + h * ((44.0 / 45.0) * k1 - (56.0 / 15.0) * k2 + (32.0 / 9.0) * k3), ok);
  const glm::dvec2 k5 = f(
      p + h * ((19372.0 / 6561.0) * k1 - (25360.0 / 2187.0) * k2 + (64448.0 / 6561.0) * k3 - (212.0 / 729.0) * k4), ok);
  const glm::dvec2 k6 = f(p + h * ((9017.0 / 3168.0) * k1 - (355.0 / 33.0) * k2 + (46732.0 / 5247.0) * k3 +
                                   (49.0 / 176.0) * k4 - (5103.0 / 18656.0) * k5),
                          ok);
  const glm::dvec2 y5 = p + h * ((35.0 / 384.0) * k1 + (500.0 / 1113.0) * k3 + (125.0 / 192.0) * k4 -
                                 (2187.0 / 6784.0) * k5 + (11.0 / 84.0) * k6);
  const glm::dvec2 k7 = f(y5, ok);
  const glm::dvec2 y4 = p + h * ((5179.0 / 57600.0) * k1 + (7571.0 / 16695.0) * k3 + (393.0 / 640.0) * k4 -
                                 (92097.0 / 339200.0) * k5 + (187.0 / 2100.0) * k6 + (1.0 / 40.0) * k7);
  error = glm::length(y5 - y4);
  return y5;
}

// Ends a line at exactly maxLength of arc length, as vtkStreamTracer shortens its last step: the step that passes
// the length is cut where the polyline reaches it (the tracers stop after that step).
void endAtLength(Streamline& l, double maxLength) {
  double length = 0.0;
  for (size_t i = 1; i < l.points.size(); ++i) {
    const double d = glm::length(l.points[i] - l.points[i - 1]);
    if (length + d > maxLength) {
      l.points[i] = l.points[i - 1] + ((maxLength - length) / d) * (l.points[i] - l.points[i - 1]);
      l.points.resize(i + 1);
      return;
    }
    length += d;
  }
}

}  // namespace

Streamline traceStreamline(const VectorGrid& v, glm::dvec2 seed, const StreamlineOptions& o, bool backward,
                           const std::function<bool(glm::dvec2)>& accept) {
  Streamline line;
  line.seed = glm::vec2(seed);
  line.backward = backward;
  line.points.push_back(seed);
  const Rhs f{v, o, backward ? -1.0 : 1.0};
  glm::dvec2 p = seed;
  double length = 0.0, h = std::clamp(static_cast<double>(o.step), 1e-6, 1e6);
  for (int steps = 0; steps < o.maxSteps && length < o.maxLength;) {
    bool ok = true;
    glm::dvec2 next;
    if (o.integrator == Integrator::RK45) {
      double error = 0.0;
      next = dormandPrince(f, p, h, ok, error);
      if (!ok) break;
      const double tol = o.tolerance, lo = o.minStep, hi = o.maxStep;
      const double scale = error > 0.0 ? 0.9 * std::pow(tol / error, 0.2) : 2.0;  // the error goes as h^5
      if (error > tol && h > lo) {                                                // rejected: retry smaller
        h = std::max(lo, h * std::max(0.2, scale));
        continue;
      }
      h = std::clamp(h * std::clamp(scale, 0.2, 5.0), lo, hi);
    } else {
      next = fixedStep(f, o.integrator, p, h, ok);
      if (!ok) break;
    }
    if (!insideDomain(v, next, o.periodic) || (accept && !accept(next))) break;
    length += glm::length(next - p);
    p = next;
    line.points.push_back(p);
    ++steps;
  }
  endAtLength(line, o.maxLength);
  return line;
}

namespace {
std::vector<float> parseNumbers(const std::string& text, const std::string& what) {
  std::vector<float> out;
  size_t at = 0;
  while (at <= text.size()) {
    const size_t comma = text.find(',', at);
    const std::string part = text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    char* end = nullptr;
    const float x = std::strtof(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(x))
      throw Error("--seeds " + what, "'" + part + "' is no number");
    out.push_back(x);
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return out;
}
}  // namespace

namespace {
// Fixed-step lines traced kLanes at a time, each stage of the step for every lane before the next stage: the
// stages of one line wait on each other (a sample, a square root, a division), those of different lines do not, so
// the processor overlaps them. The same operations in the same order as traceStreamline, so the same points.
constexpr int kLanes = 8;

class LaneTracer {
 public:
  LaneTracer(const VectorGrid& v, const StreamlineOptions& o, std::vector<Streamline>& out)
      : v_(v), o_(o), out_(out), h_(std::clamp(static_cast<double>(o.step), 1e-6, 1e6)) {}

  // Traces out[first, last): entry i is the line of out[i].seed, backward where out[i].backward.
  void run(size_t first, size_t last) {
    next_ = first;
    last_ = last;
    int busy = 0;
    for (int j = 0; j < kLanes; ++j) busy += start(j);
    while (busy > 0) {
      step();
      for (int j = 0; j < kLanes; ++j)
        if (line_[j] && !advance(j)) busy -= start(j) ? 0 : 1;
    }
  }

 private:
  bool start(int j) {
    line_[j] = nullptr;
    if (next_ == last_) return false;
    Streamline& l = out_[next_++];
    l.points.assign(1, glm::dvec2(l.seed));
    line_[j] = &l;
    p_[j] = glm::dvec2(l.seed);
    length_[j] = 0.0;
    steps_[j] = 0;
    if (!(steps_[j] < o_.maxSteps && length_[j] < o_.maxLength)) return start(j);
    return true;
  }

  glm::dvec2 rhs(int j, glm::dvec2 p) { return Rhs{v_, o_, line_[j]->backward ? -1.0 : 1.0}(p, ok_[j]); }

  // One step of every busy lane into next_[j] (fixedStep's arithmetic, stage by stage).
  void step() {
    const double h = h_;
    const Integrator m = o_.integrator;
    glm::dvec2 k1[kLanes], k2[kLanes], k3[kLanes];
    for (int j = 0; j < kLanes; ++j)
      if (line_[j]) ok_[j] = true, k1[j] = rhs(j, p_[j]);
    if (m == Integrator::Euler) {
      for (int j = 0; j < kLanes; ++j)
        if (line_[j]) to_[j] = p_[j] + h * k1[j];
      return;
    }
    if (m == Integrator::RK2) {
      for (int j = 0; j < kLanes; ++j)
        if (line_[j]) to_[j] = p_[j] + h * rhs(j, p_[j] + 0.5 * h * k1[j]);
      return;
    }
    for (int j = 0; j < kLanes; ++j)
      if (line_[j]) k2[j] = rhs(j, p_[j] + 0.5 * h * k1[j]);
    for (int j = 0; j < kLanes; ++j)
      if (line_[j]) k3[j] = rhs(j, p_[j] + 0.5 * h * k2[j]);
    for (int j = 0; j < kLanes; ++j)
      if (line_[j]) {
        const glm::dvec2 k4 = rhs(j, p_[j] + h * k3[j]);
        to_[j] = p_[j] + (h / 6.0) * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4);
      }
  }

  // Takes lane j's step; false when its line is done.
  bool advance(int j) {
    if (!ok_[j] || !insideDomain(v_, to_[j], o_.periodic)) return false;
    length_[j] += glm::length(to_[j] - p_[j]);
    p_[j] = to_[j];
    line_[j]->points.push_back(p_[j]);
    ++steps_[j];
    return steps_[j] < o_.maxSteps && length_[j] < o_.maxLength;
  }

  const VectorGrid& v_;
  const StreamlineOptions& o_;
  std::vector<Streamline>& out_;
  double h_;
  size_t next_ = 0, last_ = 0;
  Streamline* line_[kLanes] = {};
  glm::dvec2 p_[kLanes], to_[kLanes];
  double length_[kLanes] = {};
  int steps_[kLanes] = {};
  bool ok_[kLanes] = {};
};
}  // namespace

std::vector<Streamline> traceStreamlines(const VectorGrid& v, const std::vector<glm::vec2>& seeds,
                                         const StreamlineOptions& o) {
  std::vector<Streamline> out;
  traceStreamlines(v, seeds, o, out);
  return out;
}

void traceStreamlines(const VectorGrid& v, const std::vector<glm::vec2>& seeds, const StreamlineOptions& o,
                      std::vector<Streamline>& out) {
  // Each line into its own slot (the forward line of a seed, then its backward one), blocks of them in
  // parallel: the same lines in the same order whatever the threads. The tracers start each line's points afresh.
  const bool forward = o.direction != Direction::Backward, backward = o.direction != Direction::Forward;
  const size_t per = (forward ? 1 : 0) + (backward ? 1 : 0);
  out.resize(seeds.size() * per);
  for (size_t i = 0; i < seeds.size(); ++i) {
    if (forward) out[per * i].seed = seeds[i], out[per * i].backward = false;
    if (backward) out[per * i + per - 1].seed = seeds[i], out[per * i + per - 1].backward = true;
  }
  const bool floatLanes = o.integrator != Integrator::RK45 && o.singlePrecision && detail::floatLanesAvailable();
  // The corner table costs a pass over the field: it pays where the lines take more samples than it has cells.
  const int stages = o.integrator == Integrator::RK4 ? 4 : o.integrator == Integrator::RK2 ? 2 : 1;
  const double samples = static_cast<double>(out.size()) * std::max(o.maxSteps, 0) * stages;
  const bool table = floatLanes && samples >= 2.0 * static_cast<double>(v.width) * v.height;
  const std::vector<float> corners = table ? detail::cellCorners(v, o.periodic) : std::vector<float>{};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, out.size(), 4 * kLanes), [&](const tbb::blocked_range<size_t>& r) {
    if (floatLanes)
      detail::traceFloatLanes(v, corners, o, out, r.begin(), r.end());
    else if (o.integrator != Integrator::RK45)
      LaneTracer(v, o, out).run(r.begin(), r.end());
    for (size_t i = r.begin(); i != r.end(); ++i)
      if (floatLanes || o.integrator != Integrator::RK45)
        endAtLength(out[i], o.maxLength);
      else
        out[i] = traceStreamline(v, glm::dvec2(out[i].seed), o, out[i].backward);
  });
}

std::vector<glm::vec2> rakeSeeds(glm::vec2 a, glm::vec2 b, int n) {
  std::vector<glm::vec2> out;
  for (int i = 0; i < n; ++i) out.push_back(n == 1 ? a : glm::mix(a, b, static_cast<float>(i) / (n - 1)));
  return out;
}

std::vector<glm::vec2> gridSeeds(int nx, int ny, int w, int h) {
  std::vector<glm::vec2> out;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      out.push_back({(i + 0.5f) * static_cast<float>(w - 1) / nx, (j + 0.5f) * static_cast<float>(h - 1) / ny});
  return out;
}

std::vector<glm::vec2> parseSeeds(const std::string& text, int w, int h) {
  if (text.rfind("rake:", 0) == 0) {
    const auto n = parseNumbers(text.substr(5), text);
    if (n.size() != 5 || n[4] < 1 || n[4] > 1e6 || n[4] != std::floor(n[4]))
      throw Error("--seeds " + text, "expected rake:x0,y0,x1,y1,N with N a count of at least 1");
    return rakeSeeds({n[0], n[1]}, {n[2], n[3]}, static_cast<int>(n[4]));
  }
  if (text.rfind("grid:", 0) == 0) {
    int nx = 0, ny = 0;
    char rest = 0;
    if (std::sscanf(text.c_str() + 5, "%dx%d%c", &nx, &ny, &rest) != 2 || nx < 1 || ny < 1 || nx * ny > 1000000)
      throw Error("--seeds " + text, "expected grid:NxM with N, M at least 1");
    return gridSeeds(nx, ny, w, h);
  }
  throw Error("--seeds " + text, "expected rake:x0,y0,x1,y1,N, grid:NxM or a seeds .json file");
}

namespace {
// The period a point lies in along one axis, floor((p + 0.5) / n) (cells span [-0.5, n - 0.5)), without a call.
inline int periodOf(float p, float inverse) {
  const float q = (p + 0.5f) * inverse;
  const int i = static_cast<int>(q);
  return i - (q < static_cast<float>(i) ? 1 : 0);
}

// The segments of a line that lie in one period, each moved into the domain: emit(a, b) for each, in order. Each
// point's period is found once (a segment's end is the next one's start).
template <typename Point, typename Emit>
void forEachWrapped(std::span<const Point> line, int w, int h, Emit&& emit) {
  const float iw = 1.0f / static_cast<float>(w), ih = 1.0f / static_cast<float>(h);
  const auto finite = [](glm::vec2 p) { return std::abs(p.x) < 1e7f && std::abs(p.y) < 1e7f; };
  if (line.empty()) return;
  glm::vec2 a(line[0]);
  bool aOk = finite(a);
  // Periods of points held inside +-1e7 (NaN too: min(limit, NaN) is the limit), so no int comes from a float out
  // of range; such points are dropped anyway.
  const auto period = [](float p, float inverse) { return periodOf(std::max(-1e7f, std::min(1e7f, p)), inverse); };
  int ax = period(a.x, iw), ay = period(a.y, ih);
  for (size_t k = 1; k < line.size(); ++k) {
    const glm::vec2 b(line[k]);
    const bool bOk = finite(b);
    const int bx = period(b.x, iw), by = period(b.y, ih);
    if (aOk && bOk && ax == bx && ay == by) {  // not across the border
      const glm::vec2 shift(static_cast<float>(bx * w), static_cast<float>(by * h));
      emit(a - shift, b - shift);
    }
    a = b, aOk = bOk, ax = bx, ay = by;
  }
}
}  // namespace

std::vector<glm::vec2> wrappedSegments(const std::vector<Streamline>& lines, int w, int h, float tolerance) {
  std::vector<glm::vec2> out;
  wrappedSegments(lines, w, h, tolerance, out);
  return out;
}

void wrappedSegments(const std::vector<Streamline>& lines, int w, int h, float tolerance, std::vector<glm::vec2>& out) {
  // Simplified lines first (when asked), then in parallel: each line's segments counted, the counts summed into
  // offsets, each line's segments written at its offset: the same segments in the same order whatever the threads.
  std::vector<std::vector<glm::vec2>> simplified(tolerance > 0.0f ? lines.size() : 0);
  const auto pointsOf = [&](size_t i, auto&& use) {
    if (tolerance > 0.0f) return use(std::span<const glm::vec2>(simplified[i]));
    return use(std::span<const glm::dvec2>(lines[i].points));
  };
  std::vector<size_t> offset(lines.size() + 1, 0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, lines.size(), 16), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) {
      if (tolerance > 0.0f) {
        const std::vector<glm::vec2> line(lines[i].points.begin(), lines[i].points.end());
        simplified[i] = util::simplifyPolyline(line, tolerance);
      }
      pointsOf(i, [&](auto line) { forEachWrapped(line, w, h, [&](glm::vec2, glm::vec2) { offset[i + 1] += 2; }); });
    }
  });
  for (size_t i = 0; i < lines.size(); ++i) offset[i + 1] += offset[i];
  out.resize(offset.back());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, lines.size(), 16), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) {
      glm::vec2* at = out.data() + offset[i];
      pointsOf(i,
               [&](auto line) { forEachWrapped(line, w, h, [&](glm::vec2 a, glm::vec2 b) { *at++ = a, *at++ = b; }); });
    }
  });
}

std::string streamlinesJson(const std::vector<Streamline>& lines) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& l : lines) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : l.points) pts.push_back({p.x, p.y});
    a.push_back({{"seed", {l.seed.x, l.seed.y}}, {"points", pts}});
  }
  return nlohmann::json{{"streamlines", a}}.dump() + "\n";
}

std::string streamlinesSvg(const std::vector<Streamline>& lines, int w, int h) {
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"-0.5 -0.5 " + std::to_string(w) + " " +
                    std::to_string(h) + "\">\n";
  char buf[64];
  for (const auto& l : lines) {
    out += "<polyline fill=\"none\" stroke=\"black\" stroke-width=\"0.1\" points=\"";
    for (const auto& p : l.points) {
      std::snprintf(buf, sizeof buf, "%.4g,%.4g ", p.x, (h - 1) - p.y);
      out += buf;
    }
    out += "\"/>\n";
  }
  return out + "</svg>\n";
}

}  // namespace vislab::vector
