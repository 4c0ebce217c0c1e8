// vislab.streamlines and vislab.lic: the vector field side of the core on (H, W, 2) arrays (README: Python).
#include <cstring>

#include "bindings.h"
#include "common.h"
#include "vislab/vector/glyphs.h"
#include "vislab/vector/lic.h"
#include "vislab/vector/streamlines.h"
#include "vislab/vector/vector_field.h"

namespace vislab::python {

namespace {
// An (H, W, 2) array of (vx, vy) per cell, rows = y, as `vislab streamlines FIELD.npy` reads it.
vector::VectorGrid vectorsOf(const py::array& in) {
  const auto a = realArray(in, "field");
  if (!a || a.ndim() != 3 || a.shape(2) != 2 || a.shape(0) < 2 || a.shape(1) < 2)
    throw py::value_error("field: expected an (H, W, 2) array of (vx, vy) per cell, H and W at least 2");
  vector::VectorGrid v(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
  std::memcpy(v.data.data(), a.data(), v.size() * sizeof(glm::vec2));
  return v;
}

// Seeds as an (N, 2) array of (x, y) or the command line's "rake:x0,y0,x1,y1,N" / "grid:NxM".
std::vector<glm::vec2> seedsOf(py::handle seeds, const vector::VectorGrid& v) {
  if (py::isinstance<py::str>(seeds)) return vector::parseSeeds(seeds.cast<std::string>(), v.width, v.height);
  const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(seeds);
  if (!a || a.ndim() != 2 || a.shape(1) != 2) throw py::value_error("seeds: expected an (N, 2) array of (x, y)");
  std::vector<glm::vec2> out(static_cast<size_t>(a.shape(0)));
  for (size_t i = 0; i < out.size(); ++i) out[i] = {a.at(i, 0), a.at(i, 1)};
  return out;
}

struct LineArgs {
  std::string integrator = "rk4", unit = "length", direction = "forward";
  vector::StreamlineOptions o;
};

py::list streamlinesOf(const py::array& field, py::handle seeds, const LineArgs& q) {
  const vector::VectorGrid v = vectorsOf(field);
  vector::StreamlineOptions o = q.o;
  o.integrator = choice<vector::Integrator>(vector::integratorNames(), "integrator", q.integrator);
  o.unit = choice<vector::StepUnit>(vector::stepUnitNames(), "unit", q.unit);
  o.direction = choice<vector::Direction>(vector::directionNames(), "direction", q.direction);
  if (!(o.step > 0.0f)) throw py::value_error("step: must be above 0");
  const auto s = seedsOf(seeds, v);
  std::vector<vector::Streamline> lines;
  {
    py::gil_scoped_release release;
    lines = vector::traceStreamlines(v, s, o);
  }
  py::list out;
  for (const auto& l : lines) {
    py::array_t<double> a({static_cast<py::ssize_t>(l.points.size()), py::ssize_t{2}});
    std::memcpy(a.mutable_data(), l.points.data(), l.points.size() * sizeof(glm::dvec2));
    out.append(a);
  }
  return out;
}

py::array licOf(const py::array& field, const vector::LicOptions& o) {
  if (!(o.length >= 0.0f && o.length <= 256.0f)) throw py::value_error("length: must be in [0, 256]");
  if (!(o.step >= 0.05f && o.step <= 1.0f)) throw py::value_error("step: must be in [0.05, 1]");
  const vector::VectorGrid v = vectorsOf(field);
  field::ScalarGrid g;
  {
    py::gil_scoped_release release;
    g = vector::lineIntegralConvolution(v, o);
  }
  py::array_t<float> out({g.height, g.width});
  std::memcpy(out.mutable_data(), g.data.data(), g.size() * sizeof(float));
  return out;
}

// The glyphs of `vislab glyphs` as arrays: base (N, 2), tip (N, 2), speed (N,); the longest glyph for the field's
// largest speed (or max_speed).
py::dict glyphsOf(const py::array& field, const vector::GlyphOptions& o, const std::string& placement,
                  const std::string& length, py::handle maxSpeed) {
  const vector::VectorGrid v = vectorsOf(field);
  vector::GlyphOptions g = o;
  if (g.columns < 1 || g.rows < 1 || g.columns > 4096 || g.rows > 4096)
    throw py::value_error("grid: each side must be within 1..4096");
  if (!(g.scale > 0.0f && g.scale <= 100.0f)) throw py::value_error("scale: must be in (0, 100]");
  g.placement = choice<vector::GlyphPlacement>(vector::glyphPlacementNames(), "placement", placement);
  g.length = choice<vector::GlyphLength>(vector::glyphLengthNames(), "length", length);
  float top = 0.0f;
  if (maxSpeed.is_none()) {
    for (float x : vector::magnitude(v).data)
      if (std::isfinite(x)) top = std::max(top, x);
  } else {
    top = maxSpeed.cast<float>();
  }
  const auto glyphs = vector::makeGlyphs(v, g, top);
  const auto n = static_cast<py::ssize_t>(glyphs.size());
  py::array_t<float> base({n, py::ssize_t{2}}), tip({n, py::ssize_t{2}}), speed(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& x = glyphs[static_cast<size_t>(i)];
    base.mutable_at(i, 0) = x.base.x, base.mutable_at(i, 1) = x.base.y;
    tip.mutable_at(i, 0) = x.tip.x, tip.mutable_at(i, 1) = x.tip.y;
    speed.mutable_at(i) = x.speed;
  }
  py::dict out;
  out["base"] = base, out["tip"] = tip, out["speed"] = speed;
  return out;
}
}  // namespace

void bindVectors(py::module_& m) {
  m.def(
      "streamlines",
      [](const py::array& field, py::handle seeds, const std::string& integrator, float step, const std::string& unit,
         float maxLength, int maxSteps, float terminalSpeed, const std::string& direction, bool periodic,
         float tolerance) {
        LineArgs q{integrator, unit, direction, {}};
        q.o.step = step, q.o.maxLength = maxLength, q.o.maxSteps = maxSteps, q.o.terminalSpeed = terminalSpeed;
        q.o.periodic = periodic, q.o.tolerance = tolerance;
        return streamlinesOf(field, seeds, q);
      },
      py::arg("field"), py::arg("seeds"), py::arg("integrator") = "rk4", py::arg("step") = 0.2f,
      py::arg("unit") = "length", py::arg("max_length") = 1000.0f, py::arg("max_steps") = 2000,
      py::arg("terminal_speed") = 1e-6f, py::arg("direction") = "forward", py::arg("periodic") = false,
      py::arg("tolerance") = 1e-6f,
      "Streamlines of an (H, W, 2) field from seeds ((N, 2) of (x, y), or \"rake:x0,y0,x1,y1,N\" / \"grid:NxM\"), "
      "as `vislab streamlines`: a list of (M, 2) float64 arrays in integration order (direction \"both\": each "
      "seed's forward line, then its backward one).");
  m.def(
      "lic",
      [](const py::array& field, float length, float step, uint32_t seed, bool periodic, float ripple, float phase) {
        vector::LicOptions o;
        o.length = length, o.step = step, o.seed = seed, o.periodic = periodic, o.ripple = ripple, o.phase = phase;
        return licOf(field, o);
      },
      py::arg("field"), py::arg("length") = 20.0f, py::arg("step") = 1.0f, py::arg("seed") = 1,
      py::arg("periodic") = true, py::arg("ripple") = 0.0f, py::arg("phase") = 0.0f,
      "Line integral convolution of an (H, W, 2) field: (H, W) float32 in [0, 1], as `vislab lic`.");
  m.def(
      "glyphs",
      [](const py::array& field, std::pair<int, int> grid, const std::string& placement, const std::string& length,
         float scale, float clampAt, uint32_t seed, bool periodic, py::handle maxSpeed) {
        vector::GlyphOptions o;
        o.columns = grid.first, o.rows = grid.second, o.scale = scale, o.clampAt = clampAt, o.seed = seed;
        o.periodic = periodic;
        return glyphsOf(field, o, placement, length, maxSpeed);
      },
      py::arg("field"), py::arg("grid") = std::pair<int, int>{24, 24}, py::arg("placement") = "grid",
      py::arg("length") = "linear", py::arg("scale") = 1.0f, py::arg("clamp_at") = 0.5f, py::arg("seed") = 1,
      py::arg("periodic") = true, py::arg("max_speed") = py::none(),
      "Glyphs of an (H, W, 2) field as `vislab glyphs` places them: a dict of base and tip ((N, 2), x = column, "
      "y = row) and speed (N,); the longest (scale glyph cells) at the largest speed (or max_speed); none where "
      "the flow stands still.");
}

}  // namespace vislab::python
