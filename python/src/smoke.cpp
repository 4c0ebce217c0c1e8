// vislab.smoke.Simulation: the stable-fluids solver of the lab's smoke view, its parameters the Simulation panel's
// rows (README: Python).
#include <cstring>
#include <memory>

#include "bindings.h"
#include "common.h"
#include "settings/view_fields.h"
#include "vislab/field/grid2d.h"
#include "vislab/smoke/solver.h"

namespace vislab::python {

namespace {
// A grid as a new (n, n) float32 array, rows = y (the solver swaps its buffers each step, so no view outlives one).
py::array copyOf(const field::ScalarGrid& g) {
  py::array_t<float> out({g.height, g.width});
  std::memcpy(out.mutable_data(), g.data.data(), g.size() * sizeof(float));
  return out;
}

smoke::SmokeParams paramsOf(const py::kwargs& kw, smoke::SmokeParams p) {
  for (const auto& [k, x] : kw) {
    const std::string name = py::str(k);
    if (!setFromPython(app::smokeParamsFields(), name, x, p))
      throw py::type_error("Simulation() got an unexpected keyword argument '" + name +
                           "' (vislab.smoke.settings() lists them)");
  }
  return p;
}

}  // namespace

void bindSmoke(py::module_& m) {
  auto sm = m.def_submodule("smoke", "The live smoke simulation (Stam's stable fluids, FFTW)");
  py::class_<smoke::SmokeSolver>(sm, "Simulation",
                                 "A periodic n x n stable-fluids simulation; keywords: dim, timeStep, viscosity, "
                                 "injectedDensity (the Simulation panel's rows).")
      .def(py::init([](const py::kwargs& kw) { return std::make_unique<smoke::SmokeSolver>(paramsOf(kw, {})); }))
      .def(
          "step",
          [](smoke::SmokeSolver& s, int n, bool scripted) {
            if (n < 0) throw py::value_error("n: " + std::to_string(n) + " must be 0 or more");
            py::gil_scoped_release release;
            for (int i = 0; i < n; ++i) {
              if (scripted) smoke::scriptedStir(s, s.steps());
              s.step();
            }
          },
          py::arg("n") = 1, py::arg("scripted") = false,
          "n time steps; scripted=True stirs as `vislab smoke` does before each (a rotating source).")
      .def(
          "stir", [](smoke::SmokeSolver& s, int x, int y, float dx, float dy) { s.stir(x, y, dx, dy); }, py::arg("x"),
          py::arg("y"), py::arg("dx"), py::arg("dy"),
          "The mouse drag of the lab: a force along (dx, dy) and the injected density at cell (x, y) (wraps).")
      .def("reset", &smoke::SmokeSolver::reset)
      .def(
          "set", [](smoke::SmokeSolver& s, const py::kwargs& kw) { s.setParams(paramsOf(kw, s.params())); },
          "Changes parameters (a new dim restarts the simulation).")
      .def_property_readonly(
          "density", [](const smoke::SmokeSolver& s) { return copyOf(s.density()); },
          "(n, n) float32, rows = y (a copy).")
      .def_property_readonly(
          "velocity",
          [](const smoke::SmokeSolver& s) {
            const int n = s.dim();
            py::array_t<float> out({n, n, 2});
            float* d = out.mutable_data();
            for (size_t i = 0; i < s.velocityX().size(); ++i)
              d[2 * i] = s.velocityX().data[i], d[2 * i + 1] = s.velocityY().data[i];
            return out;
          },
          "(n, n, 2) float32: (vx, vy) per cell, rows = y (a copy).")
      .def_property_readonly("steps", &smoke::SmokeSolver::steps)
      .def_property_readonly("dim", &smoke::SmokeSolver::dim)
      .def_property_readonly("total_density", &smoke::SmokeSolver::totalDensity);
  sm.def("settings", [] { return describeRows(app::smokeParamsFields(), smoke::SmokeParams{}); });
}

}  // namespace vislab::python
