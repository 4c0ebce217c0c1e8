#include "vislab/volume/half_resolution.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace vislab::volume {

Volume halfResolution(const Volume& v) {
  Volume h;
  if (v.empty()) return h;
  const glm::ivec3 d = v.dims, hd = (d + 1) / 2;
  h.dims = hd;
  h.data.resize(h.voxelCount());
  tbb::parallel_for(0, hd.z, [&](int z) {
    const int z0 = 2 * z, z1 = std::min(2 * z + 1, d.z - 1);
    for (int y = 0; y < hd.y; ++y) {
      const int y0 = 2 * y, y1 = std::min(2 * y + 1, d.y - 1);
      for (int x = 0; x < hd.x; ++x) {
        const int x0 = 2 * x, x1 = std::min(2 * x + 1, d.x - 1);
        const float s = v.at(x0, y0, z0) + v.at(x1, y0, z0) + v.at(x0, y1, z0) + v.at(x1, y1, z0) + v.at(x0, y0, z1) +
                        v.at(x1, y0, z1) + v.at(x0, y1, z1) + v.at(x1, y1, z1);
        h.set(x, y, z) = 0.125f * s;
      }
    }
  });
  const Geometry& g = v.geometry;
  h.geometry = g;
  h.geometry.spacing = 2.0 * g.spacing;
  h.geometry.origin = g.toWorld(glm::dvec3(0.5));
  h.type = v.type;
  h.arrayName = v.arrayName;
  h.arrays = v.arrays;
  h.arrayKind = v.arrayKind;
  h.warnings = v.warnings;
  updateRange(h);
  return h;
}

}  // namespace vislab::volume
