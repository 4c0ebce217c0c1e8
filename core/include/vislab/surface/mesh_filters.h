#pragma once
// What a mesh goes through before it is handed on: Taubin's smoothing, and its largest connected piece.
#include "vislab/surface/mesh.h"

namespace vislab::surface {

// Taubin's lambda|mu smoothing (Taubin 1995, "A signal processing approach to fair surface design"): each of the
// `iterations` moves every vertex by lambda times the mean offset of its neighbours (lambda = 0.5), then by mu
// (mu = -0.53, so the surface does not shrink as plain Laplacian smoothing does). The triangles stay as they are
// (a closed mesh stays closed); the normals, where the mesh has them, become the area-weighted mean of the faces'.
Mesh taubinSmooth(const Mesh& m, int iterations, float lambda = 0.5f, float mu = -0.53f);

// The connected piece (triangles sharing vertices) with the most triangles, its vertices renumbered in their order.
Mesh largestComponent(const Mesh& m);

// Per-vertex normals as the area-weighted mean of the faces' around each vertex (unit; zero where none).
void faceWeightedNormals(Mesh& m);

}  // namespace vislab::surface
