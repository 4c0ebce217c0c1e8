#pragma once
// The module's parts, one binding file each (module.cpp puts them together).
#include <pybind11/pybind11.h>

namespace vislab::python {
void bindVolume(pybind11::module_& m);
void bindRender(pybind11::module_& m);
void bindFields2d(pybind11::module_& m);
void bindSmoke(pybind11::module_& m);
void bindVectors(pybind11::module_& m);
void bindAnimate(pybind11::module_& m);
void bindSurface(pybind11::module_& m);
}  // namespace vislab::python
