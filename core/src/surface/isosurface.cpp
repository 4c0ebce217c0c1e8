#include "vislab/surface/isosurface.h"

#include <cstdio>

#include <iterator>
#include <string>
#include <utility>

#include "vislab/surface/marching_cubes.h"
#include "vislab/surface/mesh_filters.h"
#include "vislab/util/error.h"
#include "vislab/util/format.h"

namespace vislab::surface {

const fields::EnumNames& meshNormalsNames() {
  static constexpr const char* kNames[] = {"gradient", "face", "none"};
  static_assert(std::size(kNames) == static_cast<size_t>(MeshNormals::None) + 1, "a name per value, in order");
  static const fields::EnumNames names{kNames, {}};
  return names;
}

namespace {
// b's vertices after a's, its triangles renumbered.
void append(Mesh& a, const Mesh& b) {
  const auto base = static_cast<uint32_t>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}
}  // namespace

std::string smoothProblem(int iterations) {
  if (iterations >= 0 && iterations <= kMaxSmoothIterations) return "";
  return "must be in 0.." + std::to_string(kMaxSmoothIterations);
}

Mesh isosurface(const volume::Volume& v, const IsosurfaceSettings& s, MeshStats* stats, DecimationReport* decimation) {
  if (const std::string why = smoothProblem(s.smooth); !why.empty())
    throw Error("smoothing " + std::to_string(s.smooth), why);
  if (const std::string why = decimateProblem(s.decimate); !why.empty())
    throw Error("decimation " + util::formatNumber(s.decimate), why);
  const Normals each = s.normals == MeshNormals::Gradient ? Normals::Gradient : Normals::None;
  Mesh all;
  for (size_t i = 0; i < s.values.size(); ++i) {
    Mesh m = marchingCubes(v, s.values[i], each, s.cancel);
    if (i == 0)
      all = std::move(m);
    else
      append(all, m);
  }
  if (s.cancel && s.cancel->load()) throw Error("iso-surface", "cancelled");
  if (s.largestComponent) all = largestComponent(all);
  if (s.smooth > 0) all = taubinSmooth(all, s.smooth);
  DecimationReport d{all.triangles.size(), 0, 0.0, 0};
  all = decimate(all, s.decimate, &d.deviation, &d.opened);
  d.after = all.triangles.size();
  if (decimation) *decimation = d;
  if (stats) *stats = measure(all);
  if (s.normals == MeshNormals::Face) all = withFaceNormals(all);
  return all;
}

Mesh viewSurface(const volume::Volume& v, float value, int smooth, const std::atomic<bool>* cancel, MeshStats* stats,
                 std::string* note) {
  IsosurfaceSettings s;
  s.values = {value};
  s.smooth = smooth;
  s.cancel = cancel;
  Mesh m = isosurface(v, s, stats);
  if (m.empty() && note) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "no surface at %g: the volume's values are %g .. %g", value, v.minValue, v.maxValue);
    *note = buf;
  }
  return m;
}

}  // namespace vislab::surface
