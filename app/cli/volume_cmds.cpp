// vislab info / convert / sample: the volume subcommands.
#include <cmath>
#include <cstdio>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/commands.h"
#include "cli/progress_line.h"
#include "vislab/io/mesh_io.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_format.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"
#include "vislab/volume/sampling.h"

namespace vislab::cli {

namespace {
nlohmann::json rows(const glm::dmat4& m, int n) {
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < n; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < n; ++c) row.push_back(m[c][r]);
    out.push_back(row);
  }
  return out;
}
// The JSON object of `vislab info --json` (index (i, j, k) = (x, y, z); world in RAS for anatomical formats).
nlohmann::json volumeInfo(const volume::Volume& v) {
  const auto& g = v.geometry;
  nlohmann::json j = {{"dims", {v.dims.x, v.dims.y, v.dims.z}},
                      {"type", v.type},
                      {"range", {v.minValue, v.maxValue}},
                      {"spacing", {g.spacing.x, g.spacing.y, g.spacing.z}},
                      {"origin", {g.origin.x, g.origin.y, g.origin.z}},
                      {"direction", rows(glm::dmat4(g.direction), 3)},
                      {"index_to_world", rows(g.indexToWorld(), 4)},
                      {"orientation", volume::orientationCode(g)}};
  const bool series = v.arrayKind == "series";
  if (!v.arrayName.empty()) j[series ? "series" : "array"] = v.arrayName;
  if (!v.arrays.empty()) j[series ? "series_list" : "arrays"] = v.arrays;
  return j;
}
// A series' time steps in `info --json`: "frames", "times" and "time_unit" ("" where the data name none).
void addTimes(nlohmann::json& j, const io::VolumeSeries& s) {
  nlohmann::json times = nlohmann::json::array();
  for (const auto& f : s.frames) times.push_back(f.time);
  j["frames"] = s.size();
  j["times"] = times;
  j["time_unit"] = s.timeUnit;
}
void printTimes(const io::VolumeSeries& s) {
  if (s.size() < 2) return;
  const std::string unit = s.timeUnit.empty() ? "" : " " + s.timeUnit;
  std::printf("time steps: %zu, t = %g .. %g%s\n", s.size(), s.frames.front().time, s.frames.back().time, unit.c_str());
}
// x with -0 as 0: an origin of -0 (a flipped axis of 0) reads as the 0 it is.
double noNegativeZero(double x) {
  return x == 0.0 ? 0.0 : x;
}
void printInfo(const volume::Volume& v) {
  const auto& g = v.geometry;
  const auto z = noNegativeZero;
  std::printf("dims: %d %d %d\nspacing: %g %g %g\ntype: %s\nrange: %g %g\norigin: %g %g %g\n", v.dims.x, v.dims.y,
              v.dims.z, g.spacing.x, g.spacing.y, g.spacing.z, v.type.c_str(), z(v.minValue), z(v.maxValue),
              z(g.origin.x), z(g.origin.y), z(g.origin.z));
  std::printf("direction (columns: i, j, k):\n");
  for (int r = 0; r < 3; ++r)
    std::printf("  %9.6f %9.6f %9.6f\n", z(g.direction[0][r]), z(g.direction[1][r]), z(g.direction[2][r]));
  const std::string code = volume::orientationCode(g);
  std::printf("orientation: %s\n", code.empty() ? "(no anatomical frame)" : (code + " (world: RAS)").c_str());
  if (!v.arrays.empty()) {
    std::printf("%s:", v.arrayKind == "series" ? "series" : "arrays");
    for (const auto& a : v.arrays) std::printf(" %s%s", a.c_str(), a == v.arrayName ? " (read)" : "");
    std::printf("\n");
  }
}
// `info` of a mesh file: its summary, or (json) vertices, triangles, area, volume, closed, euler, bounds, normals.
void meshInfo(const std::string& path, bool json) {
  const surface::Mesh m = io::readMesh(path);
  const surface::MeshStats s = surface::measure(m);
  if (!json) {
    printMeshSummary(path, s);
    std::printf("normals: %s\n", m.normals.empty() ? "none" : "per vertex");
    return;
  }
  const nlohmann::json j = {{"vertices", s.vertices},
                            {"triangles", s.triangles},
                            {"area", s.area},
                            {"volume", s.volume},
                            {"closed", s.closed},
                            {"euler", s.euler},
                            {"bounds", {{s.lo.x, s.lo.y, s.lo.z}, {s.hi.x, s.hi.y, s.hi.z}}},
                            {"normals", !m.normals.empty()}};
  std::printf("%s\n", j.dump().c_str());
}
}  // namespace

void addInfoCommand(CLI::App& app, Runner& run) {
  struct Opts {
    std::string path;
    bool json = false;
    VolumeArgs read;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand(
      "info", "Print a volume's dims, voxel type, value range and geometry, or a mesh's counts and measures");
  sub->add_option("volume", o->path,
                  "volume file (" + io::extensionList(false) +
                      ", a DICOM folder), builtin:NAME, or a mesh (.ply, .stl, .obj, .vtp)")
      ->required();
  sub->add_flag("--json", o->json,
                "print one JSON object: dims, type, range, spacing, origin, direction (3 rows), index_to_world (4 "
                "rows), orientation (nibabel's code, \"\" without an anatomical frame), frames, times and time_unit "
                "(a series: its time steps; one frame at 0 otherwise); of a mesh: vertices, triangles, area, volume, "
                "closed, euler, bounds (two corners) and normals");
  addVolumeReadOptions(sub, o->read);
  sub->callback([o, &run] {
    run = [o] {
      if (io::isMeshFile(o->path)) return meshInfo(o->path, o->json);
      io::VolumeSeries series;
      const auto v = readVolumeWith(o->path, o->read, nullptr, &series);
      if (o->json) {
        nlohmann::json j = volumeInfo(v);
        addTimes(j, series);
        std::printf("%s\n", j.dump().c_str());
      } else {
        printInfo(v);
        printTimes(series);
      }
    };
  });
}

namespace {
struct ConvertOpts {
  std::string in, out;
  VolumeArgs read;
};

// Every frame of the input series written out: to a pattern's files (frame k as number k), or as .vti files beside
// a .pvd that lists them with their times. Each frame is held to the first one's shape and geometry.
void convertSeries(const ConvertOpts& o) {
  const io::VolumeSeries s = io::openSeries(o.in);
  const bool pvd = io::detail::extensionOf(o.out) == ".pvd";
  const std::string pattern = pvd ? (std::filesystem::path(o.out).replace_extension("").string() + "_%04d.vti") : o.out;
  const io::ReadOptions options = readOptionsOf(o.read);
  std::vector<io::SeriesFrame> written;
  volume::Volume first;
  for (size_t k = 0; k < s.size(); ++k) {
    const volume::Volume v = io::readFrame(s, k, nullptr, options, k ? &first : nullptr);
    if (k == 0) first.dims = v.dims, first.geometry = v.geometry;
    const std::string file = io::patternFile(pattern, static_cast<int>(k));
    io::writeVolume(file, v);
    written.push_back({file, -1, s.frames[k].time});
    std::fprintf(stderr, "\rconvert: frame %zu of %zu", k + 1, s.size());
  }
  std::fprintf(stderr, "\n");
  if (pvd) io::writeCollection(o.out, written);
}

// A mesh file into another mesh format (the vertices and triangles as read; normals where both formats hold them).
void convertMesh(const ConvertOpts& o) {
  if (!io::isMeshFile(o.in) || !io::isMeshFile(o.out))
    throw Error("convert " + o.in + " " + o.out, "a mesh converts to a mesh: both .ply, .stl, .obj or .vtp");
  const surface::Mesh m = io::readMesh(o.in);
  io::writeMesh(o.out, m);
  printMeshSummary(o.out, surface::measure(m));
}

// A series of several frames into a .nii / .nii.gz without --frame or --time: one 4D NIfTI of them all.
bool convertToNifti4d(const ConvertOpts& o) {
  const std::string ext = io::detail::extensionOf(o.out);
  if ((ext != ".nii" && ext != ".nii.gz") || o.read.frame >= 0 || o.read.time) return false;
  const io::VolumeSeries s = io::openSeries(o.in);
  if (s.size() < 2) return false;
  std::vector<std::string> warnings;
  io::writeNiftiSeries(o.out, s, readOptionsOf(o.read), warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s: %s\n", o.out.c_str(), w.c_str());
  std::fprintf(stderr, "convert: %zu frames into one 4D image\n", s.size());
  return true;
}
}  // namespace

void addConvertCommand(CLI::App& app, Runner& run) {
  using Opts = ConvertOpts;
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand(
      "convert",
      "Convert a volume between formats (chosen by extension), geometry kept; or a mesh between .ply, .stl, "
      ".obj and .vtp");
  sub->add_option("input", o->in,
                  "volume file, a series (all its frames with an output pattern or .pvd) or builtin:NAME")
      ->required();
  sub->add_option(
         "output", o->out,
         "output: " + io::extensionList(true) +
             "; for every frame of a series: a pattern ('out/f_%04d.nrrd': frame k as number k) or a .pvd "
             "(frames as .vti beside it, <name>_0000.vti ..., with their times) or a .nii / .nii.gz (one 4D image: "
             "float32, the step from their times)")
      ->required();
  addVolumeReadOptions(sub, o->read);
  sub->callback([o, &run] {
    run = [o] {
      if (io::isMeshFile(o->in) || io::isMeshFile(o->out)) return convertMesh(*o);
      const std::string name = std::filesystem::path(o->out).filename().string();
      if (name.find('%') != std::string::npos || io::detail::extensionOf(o->out) == ".pvd") return convertSeries(*o);
      if (convertToNifti4d(*o)) return;
      io::LoadProgress progress;  // the memory check counts what writing holds beside the voxels
      progress.helperBytes = [&](glm::ivec3 dims, size_t bytesPerVoxel) {
        return io::writeBufferBytes(o->out, dims, bytesPerVoxel);
      };
      ProgressLine line(o->in, progress);
      const auto v = readVolumeWith(o->in, o->read, &progress);
      line.step("writing");
      if (const std::string loss = io::geometryLoss(o->out, v.geometry); !loss.empty())
        std::fprintf(stderr, "warning: %s: %s\n", o->out.c_str(), loss.c_str());
      const bool keptType = io::detail::extensionOf(o->out) == ".npy" && v.isNative();  // .npy keeps 8/16-bit types
      if (v.type != "float32" && !keptType)  // the other writers store float32: a wider file, or a narrower type
        std::fprintf(stderr, "note: %s: the %s voxels are written as float32\n", o->out.c_str(), v.type.c_str());
      io::writeVolume(o->out, v);
    };
  });
}

void addSampleCommand(CLI::App& app, Runner& run) {
  struct Opts {
    std::string volume, points, interp = "linear", out;
    int repeat = 0;
    bool world = false;
    VolumeArgs read;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand("sample", "Sample a volume at points (x y z voxel coordinates); 0 outside the box");
  sub->add_flag("--world", o->world,
                "the points are world coordinates (the file's geometry; RAS for anatomical formats)");
  addVolumeReadOptions(sub, o->read);
  sub->add_option("volume", o->volume, "volume file or builtin:NAME")->required();
  sub->add_option("--points", o->points, "float .npy of shape (M, 3): x y z per row")->required();
  sub->add_option("--interp", o->interp, "nearest | linear (trilinear) | cubic (Catmull-Rom); default linear");
  sub->add_option("--out", o->out, "float32 .npy of shape (M,)")->required();
  sub->add_option("--repeat", o->repeat, "run N more times and print the median time");
  sub->callback([o, &run] {
    run = [o] {
      const auto interp = volume::interpolationFromName(o->interp);
      const auto v = readVolumeWith(o->volume, o->read);
      auto pts = io::readNpy(o->points);
      if (pts.shape.size() != 2 || pts.shape[1] != 3) throw Error(o->points, "expected a float array of shape (M, 3)");
      const size_t m = pts.shape[0];
      if (o->world)  // to index coordinates once, before the timed sampling
        for (size_t i = 0; i < m; ++i) {
          float* p = pts.data.data() + 3 * i;
          const glm::dvec3 q = v.geometry.toIndex({p[0], p[1], p[2]});
          p[0] = static_cast<float>(q.x), p[1] = static_cast<float>(q.y), p[2] = static_cast<float>(q.z);
        }
      std::vector<float> values(m);
      timedRepeat("sample", o->repeat, [&] { volume::sampleMany(v, pts.data.data(), m, interp, values.data()); });
      io::writeNpy(o->out, {m}, values.data());
    };
  });
}

}  // namespace vislab::cli
