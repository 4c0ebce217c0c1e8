#pragma once
// What every binding file of the module shares: vislab::Error as ValueError, long work off the GIL with Ctrl+C
// honoured, and settings rows (vislab/util/fields.h) set from keyword arguments.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "vislab/util/error.h"
#include "vislab/util/fields.h"

namespace vislab::python {

namespace py = pybind11;

// Runs work() on a worker thread with the GIL released; every 50 ms the caller's thread checks for a signal (Ctrl+C),
// and on one sets `cancel` (which the work polls: renderImage's cancel, LoadProgress::cancel), waits for the worker and
// raises KeyboardInterrupt. The worker's exception is rethrown here (vislab::Error becomes ValueError through the
// module's translator). Work must not touch Python objects.
void runInterruptible(const std::function<void()>& work, std::atomic<bool>& cancel);

// in as a C-contiguous float32 array (converted where it is another real type); ValueError("<what>: ...") for complex
// and non-numeric arrays, whose conversion would drop or invent values.
inline py::array_t<float, py::array::c_style | py::array::forcecast> realArray(const py::array& in, const char* what) {
  const char kind = in.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
    throw py::value_error(std::string(what) + ": a " + std::string(py::str(in.dtype())) +
                          " array; expected real numbers (float or integer)");
  return py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(in);
}

// x as a double (int, float, numpy scalars); fail(why) otherwise.
template <typename Fail>
double number(py::handle x, const Fail& fail) {
  if (py::isinstance<py::str>(x) || py::isinstance<py::bool_>(x)) fail("is not a number");
  try {
    return x.cast<double>();
  } catch (const py::cast_error&) {
    fail("is not a number");
  }
  return 0.0;
}

// The enum value that `name` names among names; else ValueError "<what>: '<name>' is not a choice: choose ...".
template <typename E>
E choice(const fields::EnumNames& names, const char* what, const std::string& name) {
  const int i = names.find(name);
  if (i < 0) throw py::value_error(std::string(what) + ": '" + name + "' is not a choice: choose " + names.choices());
  return static_cast<E>(i);
}

// Converts a Python value into a row's value: a name for an enum (its choices listed otherwise), True/False for a
// switch, a whole number for an integer, a number, or a sequence of 3 or 4 numbers; then checks the row's range.
// Throws ValueError("<name>: <why>").
template <typename S>
fields::Value valueFromPython(const fields::Field<S>& f, const std::string& name, py::handle x) {
  fields::Value v;
  v.n = fields::components(f.kind);
  const std::string text = py::str(py::repr(x));
  auto fail = [&](const std::string& why) { throw py::value_error(name + ": " + text + " " + why); };
  if (f.kind == fields::Kind::Enum) {
    const int i = py::isinstance<py::str>(x) && f.names ? f.names->find(x.cast<std::string>()) : -1;
    if (i < 0) fail("is not a choice: choose " + (f.names ? f.names->choices() : std::string("?")));
    v.v[0] = i;
    return v;
  }
  if (f.kind == fields::Kind::Bool) {
    if (!py::isinstance<py::bool_>(x) && !py::isinstance(x, py::module_::import("numpy").attr("bool_")))
      fail("is not True or False");
    v.v[0] = PyObject_IsTrue(x.ptr()) == 1 ? 1.0 : 0.0;
    return v;
  }
  if (v.n > 1) {
    if (!py::isinstance<py::sequence>(x) || py::isinstance<py::str>(x) || py::len(x) != static_cast<size_t>(v.n))
      fail("is not a sequence of " + std::to_string(v.n) + " numbers");
    const auto seq = py::reinterpret_borrow<py::sequence>(x);
    for (int i = 0; i < v.n; ++i) v.v[i] = number(seq[i], fail);
  } else {
    v.v[0] = number(x, fail);
    if (f.kind == fields::Kind::Int && v.v[0] != std::floor(v.v[0])) fail("is not a whole number");
  }
  bool changed = false;
  fields::clampValue(f, v, changed);
  if (changed) fail("must be in " + fields::rangeText(f));
  return v;
}

// Sets the row(s) called `name` in s: a row's own name ("ambient", "azimuth") or its session key ("interp",
// "material" for all of its rows at once, as a sequence in their order). False when no row of the table has that name.
template <typename S>
bool setFromPython(std::span<const fields::Field<S>> table, const std::string& name, py::handle x, S& s) {
  std::vector<const fields::Field<S>*> parts;  // the rows of an array-valued session key
  for (const auto& f : table) {
    const bool key = f.key && name == f.key;
    if (name == f.name || (key && f.index < 0)) {
      f.set(s, valueFromPython(f, name, x));
      return true;
    }
    if (key) parts.push_back(&f);
  }
  if (parts.empty()) return false;
  if (!py::isinstance<py::sequence>(x) || py::isinstance<py::str>(x) || py::len(x) != parts.size())
    throw py::value_error(name + ": " + std::string(py::str(py::repr(x))) + " is not a sequence of " +
                          std::to_string(parts.size()) + " values");
  const auto seq = py::reinterpret_borrow<py::sequence>(x);
  for (const auto* f : parts)
    f->set(s, valueFromPython(*f, name + "[" + std::to_string(f->index) + "]", seq[f->index]));
  return true;
}

// A row's value as Python: the enum's name, a bool, an int, a float or a tuple.
template <typename S>
py::object valueToPython(const fields::Field<S>& f, const fields::Value& v) {
  if (f.kind == fields::Kind::Enum) return py::str(f.names ? f.names->name(static_cast<int>(v.v[0])) : "");
  if (f.kind == fields::Kind::Bool) return py::bool_(v.v[0] != 0.0);
  if (f.kind == fields::Kind::Int) return py::int_(static_cast<long>(v.v[0]));
  if (v.n == 1) return py::float_(v.v[0]);
  py::tuple t(v.n);
  for (int i = 0; i < v.n; ++i) t[i] = py::float_(v.v[i]);
  return t;
}

// The rows as Python dicts (name, key, index, kind, default, min, max, choices, help, cli): what docstrings and
// the type stubs are written from.
template <typename S>
py::list describeRows(std::span<const fields::Field<S>> table, const S& defaults) {
  static const char* const kKinds[] = {"bool", "int", "float", "enum", "vec3", "vec4"};
  py::list out;
  for (const auto& f : table) {
    py::dict d;
    d["name"] = f.name;
    d["key"] = f.key ? f.key : f.name;
    d["index"] = f.index;
    d["kind"] = kKinds[static_cast<int>(f.kind)];
    d["default"] = valueToPython(f, f.get(defaults));
    d["min"] = f.min;
    d["max"] = f.max;
    py::list choices;
    if (f.kind == fields::Kind::Enum && f.names)
      for (int i = 0; i < f.names->count(); ++i) choices.append(f.names->name(i));
    d["choices"] = choices;
    d["label"] = f.label;
    d["help"] = f.help;
    d["cli"] = f.cli ? py::object(py::str(f.cli)) : py::object(py::none());
    out.append(d);
  }
  return out;
}

}  // namespace vislab::python
