#pragma once
// What a mesh goes through before it is handed on: Taubin's smoothing, decimation, and its largest connected piece.
#include <string>

#include "vislab/surface/mesh.h"

namespace vislab::surface {

// Taubin's lambda|mu smoothing (Taubin 1995, "A signal processing approach to fair surface design"): each of the
// `iterations` moves every vertex by lambda times the mean offset of its neighbours (lambda = 0.5), then by mu
// (mu = -0.53, so the surface does not shrink as plain Laplacian smoothing does). The triangles stay as they are
// (a closed mesh stays closed); the normals, where the mesh has them, become the area-weighted mean of the faces'.
Mesh taubinSmooth(const Mesh& m, int iterations, float lambda = 0.5f, float mu = -0.53f);

// Quadric-error decimation (Garland and Heckbert 1997, "Surface simplification using quadric error metrics"), by
// meshoptimizer's meshopt_simplify: edge collapses in the order of the error they add, until `keep` of the
// triangles are left (0 < keep <= 1; fewer collapses where its topology rules allow none). A border stays where it
// is. meshoptimizer keeps the topology of most collapses, not of all: where a thin part folds, the pairs of triangles
// left on the same corners are dropped, and what still opens is counted in `opened` (the edges that were closed
// before and are not after: 0 on a sphere; see docs/surfaces.md). The vertices left keep their order; the normals,
// where the mesh has them, become the area-weighted mean of the faces'. error (when given): the deviation the
// collapses caused, in the mesh's units (meshoptimizer's bound).
Mesh decimate(const Mesh& m, double keep, double* error = nullptr, size_t* opened = nullptr);
// "" for a fraction to keep in (0, 1], else why not.
std::string decimateProblem(double keep);

// The connected piece (triangles sharing vertices) with the most triangles, its vertices renumbered in their order.
Mesh largestComponent(const Mesh& m);

// Per-vertex normals as the area-weighted mean of the faces' around each vertex (unit; zero where none).
void faceWeightedNormals(Mesh& m);

}  // namespace vislab::surface
