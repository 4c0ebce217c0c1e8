// vislab isosurface VOL --value V [--value V2 ...] [--smooth N] [--largest-component] --out mesh.ply|stl|obj|vtp:
// the iso-surface as a triangle mesh.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "vislab/io/mesh_io.h"
#include "vislab/surface/marching_cubes.h"
#include "vislab/surface/mesh_filters.h"
#include "vislab/util/error.h"

namespace vislab::cli {

namespace {
struct IsosurfaceOpts {
  std::string volume, normals = "gradient", out;
  std::vector<float> values;
  int smooth = 0, repeat = 0;
  bool largest = false;
  VolumeArgs read;
};

// The surfaces of every value as one mesh (each value's vertices after the previous one's).
surface::Mesh surfacesOf(const volume::Volume& v, const std::vector<float>& values, surface::Normals n) {
  surface::Mesh all;
  for (const float iso : values) {
    surface::Mesh m = surface::marchingCubes(v, iso, n);
    const auto base = static_cast<uint32_t>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), m.vertices.begin(), m.vertices.end());
    all.normals.insert(all.normals.end(), m.normals.begin(), m.normals.end());
    for (auto t : m.triangles) all.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return all;
}

void runIsosurface(const IsosurfaceOpts& o) {
  if (o.smooth < 0 || o.smooth > 1000) throw Error("--smooth " + std::to_string(o.smooth), "must be in 0..1000");
  if (!io::isMeshFile(o.out)) throw Error("--out " + o.out, "write a mesh as .ply, .stl, .obj or .vtp");
  if (o.normals != "gradient" && o.normals != "face" && o.normals != "none")
    throw Error("--normals " + o.normals, "choose gradient, face or none");
  const volume::Volume v = readVolumeWith(o.volume, o.read);
  for (const float iso : o.values)
    if (!(iso >= v.minValue && iso <= v.maxValue))
      std::fprintf(stderr, "note: --value %g is outside the volume's range [%g, %g]: no surface there\n", iso,
                   v.minValue, v.maxValue);
  const auto kind = o.normals == "gradient" ? surface::Normals::Gradient : surface::Normals::None;
  surface::Mesh m;
  timedRepeat("isosurface", o.repeat, [&] { m = surfacesOf(v, o.values, kind); });
  if (o.largest) m = surface::largestComponent(m);
  if (o.smooth > 0) m = surface::taubinSmooth(m, o.smooth);
  if (o.normals == "face") m = surface::withFaceNormals(m);
  io::writeMesh(o.out, m);
  const surface::MeshStats s = surface::measure(m);
  std::printf(
      "%s: %zu triangles, %zu vertices, area %.6g, enclosed volume %.6g (world units), %s, Euler "
      "characteristic %lld\n",
      o.out.c_str(), s.triangles, s.vertices, s.area, s.volume, s.closed ? "closed" : "open", s.euler);
  std::printf("bounds: %.6g %.6g %.6g .. %.6g %.6g %.6g\n", s.lo.x, s.lo.y, s.lo.z, s.hi.x, s.hi.y, s.hi.z);
}
}  // namespace

void addIsosurfaceCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<IsosurfaceOpts>();
  auto* sub =
      app.add_subcommand("isosurface", "Extract iso-surfaces as a triangle mesh (marching cubes, world coordinates)");
  sub->add_option("volume", o->volume, "volume file or builtin:NAME")->required();
  sub->add_option("--value", o->values, "iso value (repeat for several surfaces in one mesh)")->required();
  sub->add_option("--normals", o->normals,
                  "gradient (the volume's gradient at each vertex, default) | face (each triangle's own, flat) | none");
  sub->add_option("--out", o->out, "mesh.ply (binary) | mesh.stl (binary) | mesh.obj | mesh.vtp (VTK XML PolyData)")
      ->required();
  sub->add_option("--smooth", o->smooth,
                  "N iterations of Taubin's smoothing (lambda 0.5, mu -0.53: no shrinking; the mesh stays closed)");
  sub->add_flag("--largest-component", o->largest, "keep only the connected piece with the most triangles");
  sub->add_option("--repeat", o->repeat, "extract N more times and print the median time");
  addVolumeReadOptions(sub, o->read);
  sub->callback([o, &run] { run = [o] { runIsosurface(*o); }; });
}

}  // namespace vislab::cli
