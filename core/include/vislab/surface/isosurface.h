#pragma once
// An iso-surface as it is handed on: the surfaces of one or more iso values as one mesh, then its largest piece,
// Taubin's smoothing and flat normals where asked for. What `vislab isosurface` and `vislab.isosurface` both run.
#include <atomic>
#include <string>
#include <vector>

#include "vislab/surface/mesh.h"
#include "vislab/util/fields.h"
#include "vislab/volume/volume.h"

namespace vislab::surface {

// Per-vertex normals from the volume's gradient, each triangle's own (three vertices a triangle), or none.
enum class MeshNormals { Gradient, Face, None };
const fields::EnumNames& meshNormalsNames();  // "gradient", "face", "none"

constexpr int kMaxSmoothIterations = 1000;
// "" for a smoothing count in 0 .. kMaxSmoothIterations, else why not ("must be in 0..1000").
std::string smoothProblem(int iterations);

struct IsosurfaceSettings {
  std::vector<float> values;  // one surface each, in this order (each value's vertices after the previous one's)
  MeshNormals normals = MeshNormals::Gradient;
  int smooth = 0;  // Taubin iterations, 0 .. kMaxSmoothIterations
  bool largestComponent = false;
  double decimate = 1.0;  // the fraction of the triangles kept by quadric-error decimation, in (0, 1] (1: all)
  const std::atomic<bool>* cancel = nullptr;  // set: the extraction stops with vislab::Error "cancelled"
};

// The surfaces of s.values in v (marchingCubes each), merged; then the largest connected piece, smoothing,
// decimation and face normals as s asks, in that order. stats (when given): the mesh's measures before face normals
// split its vertices (three a triangle, so no longer shared: the split mesh would read open); decimation (when
// given): the triangles before and after it and a bound of the deviation it caused, in world units. Throws
// vislab::Error for a smoothing count or a fraction to keep out of its range.
struct DecimationReport {
  size_t before = 0, after = 0;  // triangles
  double deviation = 0.0;
  size_t opened = 0;  // edges closed before and not after (surface::decimate)
};
Mesh isosurface(const volume::Volume& v, const IsosurfaceSettings& s, MeshStats* stats = nullptr,
                DecimationReport* decimation = nullptr);

// The volume view's surface (render --surface, the Surface panel): v's surface at `value`, Taubin-smoothed `smooth`
// times, stopped by `cancel`; `note` (when given) says why it is empty where value lies outside v's values.
Mesh viewSurface(const volume::Volume& v, float value, int smooth, const std::atomic<bool>* cancel = nullptr,
                 MeshStats* stats = nullptr, std::string* note = nullptr);

}  // namespace vislab::surface
