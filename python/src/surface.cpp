// vislab.isosurface: marching cubes on a vislab.Volume (README: Python), as `vislab isosurface` extracts; and
// vislab.read_mesh / write_mesh: the mesh files `vislab info` and `convert` read and write.
#include <cstring>
#include <string>
#include <vector>

#include "bindings.h"
#include "common.h"
#include "vislab/io/mesh_io.h"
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

// The dict isosurface and read_mesh give: the arrays and the measures.
py::dict meshDict(const surface::Mesh& all, const surface::MeshStats& s) {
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

// An (n, 3) array of `what` from the dict, as T (numpy converts), n checked by the caller.
template <typename T>
py::array_t<T, py::array::c_style | py::array::forcecast> rowsOf(const py::dict& mesh, const char* key, bool required) {
  if (!mesh.contains(key)) {
    if (required) throw py::value_error(std::string("mesh: no '") + key + "' array");
    return py::array_t<T, py::array::c_style | py::array::forcecast>(std::vector<py::ssize_t>{0, 3});
  }
  auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(mesh[key]);
  if (!a || a.ndim() != 2 || (a.shape(0) > 0 && a.shape(1) != 3))
    throw py::value_error(std::string("mesh['") + key + "']: an (n, 3) array");
  return a;
}

surface::Mesh meshOf(const py::dict& d) {
  const auto v = rowsOf<float>(d, "vertices", true), n = rowsOf<float>(d, "normals", false);
  const auto t = rowsOf<int64_t>(d, "triangles", true);
  surface::Mesh m;
  m.vertices.resize(static_cast<size_t>(v.shape(0)));
  if (v.shape(0)) std::memcpy(m.vertices.data(), v.data(), m.vertices.size() * sizeof(glm::vec3));
  if (n.shape(0) && n.shape(0) != v.shape(0)) throw py::value_error("mesh['normals']: one a vertex, or none");
  m.normals.resize(static_cast<size_t>(n.shape(0)));
  if (n.shape(0)) std::memcpy(m.normals.data(), n.data(), m.normals.size() * sizeof(glm::vec3));
  m.triangles.resize(static_cast<size_t>(t.shape(0)));
  for (size_t i = 0; i < m.triangles.size(); ++i)
    for (size_t k = 0; k < 3; ++k) {
      const int64_t x = t.data()[3 * i + k];
      if (x < 0 || x >= v.shape(0))
        throw py::value_error("mesh['triangles']: triangle " + std::to_string(i) + " names vertex " +
                              std::to_string(x) + " of " + std::to_string(v.shape(0)));
      m.triangles[i][k] = static_cast<uint32_t>(x);
    }
  return m;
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
  return meshDict(all, s);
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
        "fraction of the triangles to keep (quadric-error decimation, a border locked).");
  m.def(
      "read_mesh",
      [](const std::string& path) {
        const surface::Mesh mesh = io::readMesh(path);
        return meshDict(mesh, surface::measure(mesh));
      },
      py::arg("path"),
      "A mesh file (.ply, .stl, .obj, .vtp, as `vislab info` reads them) as isosurface's dict: vertices, triangles, "
      "normals (empty where the file has none), area, volume, euler, closed.");
  m.def(
      "write_mesh", [](const std::string& path, const py::dict& mesh) { io::writeMesh(path, meshOf(mesh)); },
      py::arg("path"), py::arg("mesh"),
      "Writes a dict of vertices (n, 3), triangles (m, 3) and optional normals (n, 3) (what isosurface and read_mesh "
      "give) as .ply, .stl, .obj or .vtp, by the extension.");
}

}  // namespace vislab::python
