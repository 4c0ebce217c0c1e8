// vislab.Volume, read_volume and the volume's writers (README: Python).
#include <cmath>
#include <cstring>
#include <memory>

#include "bindings.h"
#include "common.h"
#include "vislab/io/volume_io.h"
#include "vislab/io/volume_series.h"
#include "vislab/volume/geometry.h"
#include "vislab/volume/volume.h"
#include "volume_handle.h"

namespace vislab::python {

namespace {
using VolumePtr = std::shared_ptr<VolumeHandle>;

// The voxels as a read-only (z, y, x) array of their own type over the volume's storage; `owner` (the Python Volume)
// keeps it alive. Read-only: the volume's range and every derived grid are of these values.
py::array voxelArray(const volume::Volume& v, py::handle owner) {
  const std::vector<py::ssize_t> shape = {v.dims.z, v.dims.y, v.dims.x};
  py::array out = volume::visitVoxels(v, [&](const auto* d) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(d)>>;
    return py::array(py::dtype::of<T>(), shape, {}, d, owner);
  });
  out.attr("flags").attr("writeable") = false;
  return out;
}

py::array matrixArray(const glm::dmat4& m, int n) {
  py::array_t<double> out({n, n});
  auto a = out.mutable_unchecked<2>();
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) a(r, c) = m[c][r];  // glm is column-major
  return out;
}

glm::dvec3 triple(py::handle x, const char* name) {
  const auto s = py::reinterpret_borrow<py::sequence>(x);
  if (!py::isinstance<py::sequence>(x) || py::len(x) != 3)
    throw py::value_error(std::string(name) + ": expected three numbers");
  const glm::dvec3 v{s[0].cast<double>(), s[1].cast<double>(), s[2].cast<double>()};
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    throw py::value_error(std::string(name) + ": expected three finite numbers");
  return v;
}

glm::dmat3 direction(py::handle x) {
  if (x.is_none()) return glm::dmat3(1.0);
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x);
  if (!a || a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3)
    throw py::value_error("direction: expected a 3 x 3 matrix (columns: the world directions of i, j, k)");
  glm::dmat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] = a.at(r, c);
  return m;
}

// The voxels of a C-contiguous (z, y, x) array in v's storage (8- and 16-bit integers as they are, float32 as is).
void copyVoxels(const py::array& a, volume::Volume& v) {
  const auto kind = a.dtype().kind();
  const size_t size = a.dtype().itemsize(), n = v.voxelCount();
  io::VoxelType t = io::VoxelType::F32;
  if (kind == 'u' && size == 1)
    t = io::VoxelType::U8;
  else if (kind == 'i' && size == 1)
    t = io::VoxelType::I8;
  else if (kind == 'u' && size == 2)
    t = io::VoxelType::U16;
  else if (kind == 'i' && size == 2)
    t = io::VoxelType::I16;
  else if (!(kind == 'f' && size == 4))
    throw py::value_error("voxels: " + std::string(py::str(a.dtype())) +
                          " is not uint8, int8, uint16, int16 or float32");
  if (t == io::VoxelType::F32) {
    v.data.resize(n);
    std::memcpy(v.data.data(), a.data(), n * sizeof(float));
    volume::updateRange(v);
    return;
  }
  std::memcpy(io::detail::nativeStorage(v.native, t, n), a.data(), n * size);
  io::detail::finishNative(v, t, false);
}

VolumePtr fromNumpy(const py::array& a, py::handle spacing, py::handle origin, py::handle dir) {
  if (a.ndim() != 3)
    throw py::value_error("voxels: expected a 3D array indexed [z, y, x], got " + std::to_string(a.ndim()) +
                          " dimensions");
  if (!(a.flags() & py::array::c_style)) throw py::value_error("voxels: expected a C-contiguous array");
  const glm::dvec3 step = triple(spacing, "spacing");
  if (!(step.x > 0 && step.y > 0 && step.z > 0)) throw py::value_error("spacing: every voxel size must be above 0");
  auto v = std::make_shared<VolumeHandle>();
  v->geometry = volume::geometryFrom(step, direction(dir), triple(origin, "origin"), false, "direction");
  v->dims = {static_cast<int>(a.shape(2)), static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0))};
  io::detail::checkedVoxelCount(v->dims, "voxels");
  copyVoxels(a, *v);
  return v;
}

VolumePtr readVolume(const std::string& path, py::handle frame, const std::string& array, py::handle time) {
  io::LoadProgress progress;
  auto v = std::make_shared<VolumeHandle>();
  const int k = frame.is_none() ? -1 : frame.cast<int>();
  const std::optional<double> t = time.is_none() ? std::nullopt : std::optional<double>(time.cast<double>());
  if (k < -1) throw py::value_error("frame: " + std::to_string(k) + " must be 0 or more");
  runInterruptible(
      [&] {
        io::ReadOptions o;
        o.array = array;
        const io::VolumeSeries s = io::openSeries(path);
        const size_t at = k >= 0 ? static_cast<size_t>(k) : t ? io::frameAtTime(s, *t) : 0;
        static_cast<volume::Volume&>(*v) = io::readFrame(s, at, &progress, o);
      },
      progress.cancel);
  return v;
}

// A series' frame k (negative: from the end, as Python indexes), read off the GIL, held to frame 0's shape and
// geometry.
VolumePtr seriesFrame(const io::VolumeSeries& s, long k) {
  const long n = static_cast<long>(s.size());
  if (k < 0) k += n;
  if (k < 0 || k >= n) throw py::index_error("frame " + std::to_string(k) + " of a series of " + std::to_string(n));
  auto v = std::make_shared<VolumeHandle>();
  io::LoadProgress progress;
  runInterruptible(
      [&] {
        const volume::Volume first = k > 0 ? io::readFrame(s, 0) : volume::Volume{};
        static_cast<volume::Volume&>(*v) =
            io::readFrame(s, static_cast<size_t>(k), &progress, {}, k > 0 ? &first : nullptr);
      },
      progress.cancel);
  return v;
}

void bindSeries(py::module_& m) {
  py::class_<io::VolumeSeries>(m, "Series",
                               "Volumes in time (a 4D NIfTI, 'dir/rho_%04d.vti', 'dir/*.vti', a .pvd or a .series "
                               "file), read one frame at a time: series[k] is a Volume.")
      .def("__len__", &io::VolumeSeries::size)
      .def("__getitem__", &seriesFrame, py::arg("k"))
      .def_property_readonly(
          "times",
          [](const io::VolumeSeries& s) {
            std::vector<double> t;
            for (const auto& f : s.frames) t.push_back(f.time);
            return t;
          },
          "Each frame's data time, in time_unit.")
      .def_property_readonly("time_unit", [](const io::VolumeSeries& s) { return s.timeUnit; })
      .def_property_readonly("files",
                             [](const io::VolumeSeries& s) {
                               std::vector<std::string> f;
                               for (const auto& x : s.frames) f.push_back(x.path);
                               return f;
                             })
      .def(
          "frame_at", [](const io::VolumeSeries& s, double t) { return io::frameAtTime(s, t); }, py::arg("time"),
          "The frame shown at data time t: the last at or before it.")
      .def(
          "value_range",
          [](const io::VolumeSeries& s) {
            io::LoadProgress progress;
            io::SeriesValues r;
            runInterruptible([&] { r = io::seriesValues(s, &progress); }, progress.cancel);
            return py::make_tuple(r.lo, r.hi);
          },
          "The least minimum and the largest maximum over every frame (each read in turn).")
      .def(
          "histogram",
          [](const io::VolumeSeries& s, int bins) {
            if (bins < 1 || bins > 65536) throw py::value_error("bins: from 1 to 65536");
            io::LoadProgress progress;
            io::SeriesValues r;
            runInterruptible([&] { r = io::seriesValues(s, &progress, {}, bins); }, progress.cancel);
            return py::make_tuple(
                py::array_t<double>(static_cast<py::ssize_t>(r.histogram.counts.size()), r.histogram.counts.data()),
                r.lo, r.hi);
          },
          py::arg("bins") = 256,
          "(counts, lo, hi): the voxel values of every frame in `bins` equal bins over [lo, hi], the range over the "
          "series (each frame counted in 4096 bins over its own range and re-binned).")
      .def("__repr__", [](const io::VolumeSeries& s) {
        return "<vislab.Series " + s.source + ", " + std::to_string(s.size()) + " frames>";
      });
  m.def(
      "read_series",
      [](const std::string& spec) {
        py::gil_scoped_release release;
        return io::openSeries(spec);
      },
      py::arg("spec"), "The frames a series names (README: Time), without reading them.");
}

std::string repr(const volume::Volume& v) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "<vislab.Volume %d x %d x %d %s, range [%g, %g]%s%s>", v.dims.x, v.dims.y, v.dims.z,
                v.type.c_str(), v.minValue, v.maxValue, v.geometry.anatomical ? ", " : "",
                v.geometry.anatomical ? volume::orientationCode(v.geometry).c_str() : "");
  return buf;
}
}  // namespace

void bindVolume(py::module_& m) {
  // The volume's data (the properties) as a base of Volume, which adds the render cache (volume_handle.h).
  py::class_<volume::Volume, std::shared_ptr<volume::Volume>>(m, "_VolumeData")
      .def_property_readonly(
          "voxels", [](py::object self) { return voxelArray(self.cast<const volume::Volume&>(), self); },
          "The voxels as a read-only numpy array (z, y, x) of the file's own type (uint8, int16, "
          "float32, ...), a view of the volume's storage: no copy. `.T` is nibabel's (x, y, z).")
      .def_property_readonly(
          "dims", [](const volume::Volume& v) { return py::make_tuple(v.dims.x, v.dims.y, v.dims.z); },
          "Voxels along x, y, z (i, j, k).")
      .def_property_readonly("shape",
                             [](const volume::Volume& v) { return py::make_tuple(v.dims.z, v.dims.y, v.dims.x); })
      .def_property_readonly(
          "type", [](const volume::Volume& v) { return v.type; }, "The voxel type the file had.")
      .def_property_readonly(
          "range", [](const volume::Volume& v) { return py::make_tuple(v.minValue, v.maxValue); },
          "Smallest and largest voxel (NaN ignored).")
      .def_property_readonly(
          "affine", [](const volume::Volume& v) { return matrixArray(v.geometry.indexToWorld(), 4); },
          "4 x 4 index (i, j, k, 1) to world; RAS+ for anatomical formats, as nibabel.")
      .def_property_readonly("spacing",
                             [](const volume::Volume& v) {
                               const auto& s = v.geometry.spacing;
                               return py::make_tuple(s.x, s.y, s.z);
                             })
      .def_property_readonly("origin",
                             [](const volume::Volume& v) {
                               const auto& o = v.geometry.origin;
                               return py::make_tuple(o.x, o.y, o.z);
                             })
      .def_property_readonly(
          "direction", [](const volume::Volume& v) { return matrixArray(glm::dmat4(v.geometry.direction), 3); },
          "3 x 3: columns are the world directions of the i, j and k axes.")
      .def_property_readonly(
          "orientation", [](const volume::Volume& v) { return volume::orientationCode(v.geometry); },
          "nibabel's axis codes (\"RAS\", \"LPS\", ...); \"\" when the format has no anatomical frame.")
      .def_property_readonly("anatomical", [](const volume::Volume& v) { return v.geometry.anatomical; })
      .def_property_readonly("array_name", [](const volume::Volume& v) { return v.arrayName; })
      .def_property_readonly("arrays", [](const volume::Volume& v) { return v.arrays; })
      .def_property_readonly(
          "warnings", [](const volume::Volume& v) { return v.warnings; }, "What the reader changed or left out.")
      .def(
          "write",
          [](const volume::Volume& v, const std::string& path) {
            py::gil_scoped_release release;
            io::writeVolume(path, v);
          },
          py::arg("path"), "Writes the volume by the path's format (as `vislab convert`).")
      .def("__repr__", [](const volume::Volume& v) { return repr(v); });
  py::class_<VolumeHandle, volume::Volume, VolumePtr>(
      m, "Volume",
      "A scalar volume: voxels indexed [k, j, i] = [z, y, x] (x fastest "
      "in memory), placed in the world by `affine` (index (i, j, k, 1) "
      "to world).")
      .def_static("_from_numpy", &fromNumpy, py::arg("voxels"), py::arg("spacing"), py::arg("origin"),
                  py::arg("direction"))
      .def(
          "release_scene",
          [](VolumeHandle& h) {
            std::lock_guard lock(h.sceneMutex);
            h.scene.reset();
          },
          "Frees what the last render derived (gradients, bricks, copies); the next render derives it again.");
  bindSeries(m);
  m.def("_read_volume", &readVolume, py::arg("path"), py::arg("frame"), py::arg("array"), py::arg("time"));
}

}  // namespace vislab::python
