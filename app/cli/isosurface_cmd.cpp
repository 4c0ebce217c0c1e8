// vislab isosurface VOL --value V [--value V2 ...] [--smooth N] [--largest-component] --out mesh.ply|stl|obj|vtp:
// the iso-surface as a triangle mesh; vislab isosurface --labels SEG [--label 3,5] --out DIR/: one mesh a label.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "vislab/io/mesh_io.h"
#include "vislab/surface/isosurface.h"
#include "vislab/surface/label_surfaces.h"
#include "vislab/surface/mesh_filters.h"
#include "vislab/util/error.h"
#include "vislab/util/format.h"
#include "vislab/volume/labels.h"

namespace vislab::cli {

namespace {
struct IsosurfaceOpts {
  std::string volume, normals = "gradient", out;
  surface::IsosurfaceSettings mesh;
  int repeat = 0;
  VolumeArgs read;
  std::string labels, labelTable, format = "ply";
  std::vector<int> only;  // --label: these labels alone
};

// A label's file name: its value and, where the table names it, the name in letters, digits, '-' and '_'.
std::string labelFile(const volume::Label* l, int value, const std::string& format) {
  std::string name = std::to_string(value);
  if (l && !l->name.empty()) {
    name += '_';
    for (const char c : l->name) name += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  }
  return name + "." + format;
}

// What the decimation did, and the edges it left open where a thin part folded.
void printDecimation(const surface::DecimationReport& d) {
  const double kept = d.before ? double(d.after) / double(d.before) : 1.0;
  std::printf("decimated: %zu of %zu triangles (%.1f%%), deviation below %.3g (world units)\n", d.after, d.before,
              100.0 * kept, d.deviation);
  if (d.opened)
    std::fprintf(stderr,
                 "note: decimation left %zu edge%s open where thin parts folded (--decimate closer to 1 "
                 "keeps more)\n",
                 d.opened, d.opened == 1 ? "" : "s");
}

// --labels: one mesh a label (its mask's surface at 0.5), written into the folder --out.
void runLabels(IsosurfaceOpts& o) {
  if (!io::isMeshFile("x." + o.format)) throw Error("--format " + o.format, "ply, stl, obj or vtp");
  const volume::Volume seg = readVolumeWith(o.labels, o.read);
  const volume::LabelTable table = o.labelTable.empty() ? volume::LabelTable{} : volume::readLabelTable(o.labelTable);
  std::filesystem::create_directories(o.out);
  std::vector<int> missing;
  const auto surfaces = surface::labelSurfaces(seg, o.labels, table, o.only, o.mesh, &missing);
  for (const int l : missing)
    std::fprintf(stderr, "note: label %d is not in %s: no mesh for it\n", l, o.labels.c_str());
  for (const auto& ls : surfaces) {
    const int value = ls.label.value;
    const std::string path = (std::filesystem::path(o.out) / labelFile(table.find(value), value, o.format)).string();
    io::writeMesh(path, ls.mesh);
    printMeshSummary(path, ls.stats);
  }
  std::printf("%zu label%s\n", surfaces.size(), surfaces.size() == 1 ? "" : "s");
}

void runIsosurface(IsosurfaceOpts& o) {
  if (const std::string why = surface::smoothProblem(o.mesh.smooth); !why.empty())
    throw Error("--smooth " + std::to_string(o.mesh.smooth), why);
  if (const std::string why = surface::decimateProblem(o.mesh.decimate); !why.empty())
    throw Error("--decimate " + util::formatNumber(o.mesh.decimate), why);
  o.mesh.normals = enumOption<surface::MeshNormals>(surface::meshNormalsNames(), "--normals", o.normals);
  if (!o.labels.empty()) return runLabels(o);
  if (o.volume.empty() || o.mesh.values.empty())
    throw Error("isosurface", "give a volume and --value V, or --labels SEG for one mesh a label");
  if (!io::isMeshFile(o.out)) throw Error("--out " + o.out, "write a mesh as .ply, .stl, .obj or .vtp");
  const volume::Volume v = readVolumeWith(o.volume, o.read);
  for (const float iso : o.mesh.values)
    if (!(iso >= v.minValue && iso <= v.maxValue))
      std::fprintf(stderr, "note: --value %g is outside the volume's range [%g, %g]: no surface there\n", iso,
                   v.minValue, v.maxValue);
  surface::Mesh m;
  surface::MeshStats s;
  surface::DecimationReport d;
  timedRepeat("isosurface", o.repeat, [&] { m = surface::isosurface(v, o.mesh, &s, &d); });
  io::writeMesh(o.out, m);
  printMeshSummary(o.out, s);
  if (o.mesh.decimate < 1.0) printDecimation(d);
}
}  // namespace

void printMeshSummary(const std::string& name, const surface::MeshStats& s) {
  std::printf(
      "%s: %zu triangles, %zu vertices, area %.6g, enclosed volume %.6g (world units), %s, Euler "
      "characteristic %lld\n",
      name.c_str(), s.triangles, s.vertices, s.area, s.volume, s.closed ? "closed" : "open", s.euler);
  std::printf("bounds: %.6g %.6g %.6g .. %.6g %.6g %.6g\n", s.lo.x, s.lo.y, s.lo.z, s.hi.x, s.hi.y, s.hi.z);
}

void addIsosurfaceCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<IsosurfaceOpts>();
  auto* sub =
      app.add_subcommand("isosurface", "Extract iso-surfaces as a triangle mesh (marching cubes, world coordinates)");
  sub->add_option("volume", o->volume, "volume file or builtin:NAME (not with --labels)");
  sub->add_option("--value", o->mesh.values, "iso value (repeat for several surfaces in one mesh)");
  sub->add_option("--labels", o->labels,
                  "a label volume (integer voxels, 0 the background): one mesh a label, written into the folder "
                  "--out as VALUE[_NAME].FORMAT");
  sub->add_option("--label", o->only, "with --labels: these labels alone (e.g. --label 3,5)")->delimiter(',');
  sub->add_option("--label-table", o->labelTable,
                  "with --labels: the labels' names (ITK-SNAP label description or 3D Slicer colour table)");
  sub->add_option("--format", o->format, "with --labels: the meshes' format, ply (default) | stl | obj | vtp");
  sub->add_option("--normals", o->normals,
                  "gradient (the volume's gradient at each vertex, default) | face (each triangle's own, flat) | none");
  sub->add_option("--out", o->out,
                  "mesh.ply (binary) | mesh.stl (binary) | mesh.obj | mesh.vtp (VTK XML PolyData); with --labels a "
                  "folder")
      ->required();
  sub->add_option("--smooth", o->mesh.smooth,
                  "N iterations of Taubin's smoothing (lambda 0.5, mu -0.53: no shrinking; the mesh stays closed)");
  sub->add_option("--decimate", o->mesh.decimate,
                  "keep this fraction of the triangles, in (0, 1] (quadric-error edge collapses, after smoothing; a "
                  "border stays; edges a fold leaves open are counted in a note)");
  sub->add_flag("--largest-component", o->mesh.largestComponent,
                "keep only the connected piece with the most triangles");
  sub->add_option("--repeat", o->repeat, "extract N more times and print the median time");
  addVolumeReadOptions(sub, o->read);
  sub->callback([o, &run] { run = [o] { runIsosurface(*o); }; });
}

}  // namespace vislab::cli
