// vislab.isosurface: marching cubes on a vislab.Volume (README: Python), as `vislab isosurface` extracts.
#include <cstring>
#include <string>
#include <vector>

#include "bindings.h"
#include "common.h"
#include "vislab/surface/isosurface.h"
#include "vislab/surface/mesh_filters.h"

namespace vislab::python {

namespace {
// An (n, 3) array copied from n rows of three T.
template <typename T, typename Row>
py::array_t<T> rows3(const Row* data, size_t n) {
  py::array_t<T> a({static_cast<py::ssize_t>(n), py::ssize_t{3}});
  if (n) std::memcpy(a.mutable_data(), data, n * 3 * sizeof(T));
  return a;
}

// One iso value or a sequence of them.
std::vector<float> valuesOf(const py::object& values) {
  if (py::isinstance<py::float_>(values) || py::isinstance<py::int_>(values)) return {values.cast<float>()};
  return values.cast<std::vector<float>>();
}

py::dict isosurfaceOf(const volume::Volume& v, const py::object& valueArg, const std::string& normals, int smooth,
                      bool largest, double decimate) {
  if (const std::string why = surface::smoothProblem(smooth); !why.empty()) throw py::value_error("smooth: " + why);
  if (const std::string why = surface::decimateProblem(decimate); !why.empty())
    throw py::value_error("decimate: " + why);
  surface::IsosurfaceSettings settings;
  settings.values = valuesOf(valueArg);
  settings.normals = choice<surface::MeshNormals>(surface::meshNormalsNames(), "normals", normals);
  settings.smooth = smooth;
  settings.largestComponent = largest;
  settings.decimate = decimate;
  surface::Mesh all;
  surface::MeshStats s;
  {
    py::gil_scoped_release free;  // the extraction runs on the cores, not the interpreter
    all = surface::isosurface(v, settings, &s);
  }
  py::dict out;
  out["vertices"] = rows3<float>(all.vertices.data(), all.vertices.size());
  out["triangles"] = rows3<uint32_t>(all.triangles.data(), all.triangles.size());
  out["normals"] = rows3<float>(all.normals.data(), all.normals.size());
  out["area"] = s.area;
  out["volume"] = s.volume;
  out["euler"] = s.euler;
  out["closed"] = s.closed;
  return out;
}
}  // namespace

void bindSurface(py::module_& m) {
  m.def("isosurface", &isosurfaceOf, py::arg("volume"), py::arg("values"), py::arg("normals") = "gradient",
        py::arg("smooth") = 0, py::arg("largest_component") = false, py::arg("decimate") = 1.0,
        "Marching cubes, as `vislab isosurface`: a dict of vertices (N, 3) float32 in world coordinates, triangles "
        "(M, 3) uint32 (counter-clockwise seen from outside, towards lower values), normals (N, 3) float32 (empty "
        "with normals='none'; 'face': three vertices per triangle), and the mesh's area, enclosed volume, Euler "
        "characteristic and whether it is closed. values: one iso value or several (one mesh); smooth: iterations of "
        "Taubin's smoothing; largest_component: only the connected piece with the most triangles; decimate: the "
        "fraction of the triangles to keep (quadric-error decimation that keeps the topology).");
}

}  // namespace vislab::python
