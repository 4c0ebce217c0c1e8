#pragma once
// Iso-surfaces of a volume by marching cubes (Lorensen and Cline 1987) with a topology decided face by face: where a
// cell face is ambiguous (its diagonal corners alike) the corners at or above the iso value are kept apart, a rule
// that reads the face's four values only, so the two cells sharing it agree and a closed surface has no cracks. The
// case table is derived from that rule (loops of face segments, fanned into triangles), not typed in.
#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "vislab/surface/mesh.h"
#include "vislab/volume/volume.h"

namespace vislab::surface {

// The triangles of one cube case (bit i set: corner i = x + 2y + 4z at or above the iso value), as edge numbers:
// edges 0-3 along x (corners (0,1) (2,3) (4,5) (6,7)), 4-7 along y ((0,2) (1,3) (4,6) (5,7)), 8-11 along z ((0,4)
// (1,5) (2,6) (3,7)). Each triangle is counter-clockwise seen from the side below the iso value.
const std::vector<std::array<uint8_t, 3>>& cubeCase(int config);
// The corners of edge e (0-11).
std::array<int, 2> edgeCorners(int e);

enum class Normals { Gradient, None };

// The surface where v crosses iso, in world coordinates (v's affine): a vertex on each cell edge whose ends lie on
// both sides (value >= iso inside), at the linear crossing, shared by the cells around that edge; triangles facing
// away from the inside (towards lower values). Deterministic: the same mesh, in the same order, for any number of
// threads (vertices in the order of their edges, plane by plane; triangles cell by cell). Normals::Gradient: the
// volume's central-difference gradient at each vertex, interpolated along its edge and turned out. An iso value
// outside the range gives an empty mesh. `cancel` (when given) set mid-way stops the tasks: vislab::Error "cancelled".
Mesh marchingCubes(const volume::Volume& v, float iso, Normals normals = Normals::Gradient,
                   const std::atomic<bool>* cancel = nullptr);

}  // namespace vislab::surface
