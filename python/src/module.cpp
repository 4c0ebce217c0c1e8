// The _vislab extension module: vislab_core and the render scene of the command line, bound with pybind11; the
// package python/vislab wraps it (README: Python).
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "vislab/util/error.h"

PYBIND11_MODULE(_vislab, m) {
  m.doc() = "vislab's core from Python (the package `vislab` wraps this module)";
  pybind11::register_exception<vislab::Error>(m, "Error", PyExc_ValueError);
  vislab::python::bindVolume(m);
  vislab::python::bindRender(m);
  vislab::python::bindFields2d(m);
  vislab::python::bindSmoke(m);
  vislab::python::bindVectors(m);
  vislab::python::bindAnimate(m);
  vislab::python::bindSurface(m);
}
