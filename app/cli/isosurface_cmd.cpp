// vislab isosurface VOL --value V [--value V2 ...] [--smooth N] [--largest-component] --out mesh.ply|stl|obj|vtp:
// the iso-surface as a triangle mesh.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "vislab/io/mesh_io.h"
#include "vislab/surface/isosurface.h"
#include "vislab/util/error.h"

namespace vislab::cli {

namespace {
struct IsosurfaceOpts {
  std::string volume, normals = "gradient", out;
  surface::IsosurfaceSettings mesh;
  int repeat = 0;
  VolumeArgs read;
};

void runIsosurface(IsosurfaceOpts& o) {
  if (const std::string why = surface::smoothProblem(o.mesh.smooth); !why.empty())
    throw Error("--smooth " + std::to_string(o.mesh.smooth), why);
  if (!io::isMeshFile(o.out)) throw Error("--out " + o.out, "write a mesh as .ply, .stl, .obj or .vtp");
  o.mesh.normals = enumOption<surface::MeshNormals>(surface::meshNormalsNames(), "--normals", o.normals);
  const volume::Volume v = readVolumeWith(o.volume, o.read);
  for (const float iso : o.mesh.values)
    if (!(iso >= v.minValue && iso <= v.maxValue))
      std::fprintf(stderr, "note: --value %g is outside the volume's range [%g, %g]: no surface there\n", iso,
                   v.minValue, v.maxValue);
  surface::Mesh m;
  surface::MeshStats s;
  timedRepeat("isosurface", o.repeat, [&] { m = surface::isosurface(v, o.mesh, &s); });
  io::writeMesh(o.out, m);
  printMeshSummary(o.out, s);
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
  sub->add_option("volume", o->volume, "volume file or builtin:NAME")->required();
  sub->add_option("--value", o->mesh.values, "iso value (repeat for several surfaces in one mesh)")->required();
  sub->add_option("--normals", o->normals,
                  "gradient (the volume's gradient at each vertex, default) | face (each triangle's own, flat) | none");
  sub->add_option("--out", o->out, "mesh.ply (binary) | mesh.stl (binary) | mesh.obj | mesh.vtp (VTK XML PolyData)")
      ->required();
  sub->add_option("--smooth", o->mesh.smooth,
                  "N iterations of Taubin's smoothing (lambda 0.5, mu -0.53: no shrinking; the mesh stays closed)");
  sub->add_flag("--largest-component", o->mesh.largestComponent,
                "keep only the connected piece with the most triangles");
  sub->add_option("--repeat", o->repeat, "extract N more times and print the median time");
  addVolumeReadOptions(sub, o->read);
  sub->callback([o, &run] { run = [o] { runIsosurface(*o); }; });
}

}  // namespace vislab::cli
