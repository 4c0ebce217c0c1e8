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
// OpenMesh's decimater (Debian's libopenmesh-dev) with its quadric and normal-flipping modules: edge collapses in the
// order of the error they add, each one only where the link condition holds (OpenMesh's is_collapse_ok) and no face
// turns over, until `keep` of the triangles are left (0 < keep <= 1; fewer collapses where none is allowed). So a
// closed surface stays closed, with its Euler characteristic, and thin shells do not fold. A border stays where it
// is; triangles that are not a manifold (an edge of three) are kept as they are, their corners fixed. `opened` counts
// the edges that were closed before and are not after (0). The vertices left keep their order; the normals, where
// the mesh has them, become the area-weighted mean of the faces'. error (when given): the square root of the largest
// collapse's quadric error (the sum of squared distances of the vertex kept to the planes of the faces it stands for),
// in the mesh's units: a bound on how far a vertex moved off those planes.
Mesh decimate(const Mesh& m, double keep, double* error = nullptr, size_t* opened = nullptr);
// "" for a fraction to keep in (0, 1], else why not.
std::string decimateProblem(double keep);

// The connected piece (triangles sharing vertices) with the most triangles, its vertices renumbered in their order.
Mesh largestComponent(const Mesh& m);

// Per-vertex normals as the area-weighted mean of the faces' around each vertex (unit; zero where none).
void faceWeightedNormals(Mesh& m);

}  // namespace vislab::surface
