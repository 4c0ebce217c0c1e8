#pragma once
// Triangle meshes written as the tools people hand them to read them (binary little-endian PLY for 3D Slicer, MeshLab
// and Blender, binary STL for printers, Wavefront OBJ with normals, VTK XML PolyData for ParaView), and read from
// what those tools write.

#include <string>

#include "vislab/surface/mesh.h"

namespace vislab::io {

// Whether path ends in an extension writeMesh writes (.ply, .stl, .obj, .vtp; any case).
bool isMeshFile(const std::string& path);
// Writes m in the format of path's extension: the vertices and triangles as they are, the normals where m has them
// (STL: each triangle's own, from its corners). Throws vislab::Error naming the file on another extension or when
// it cannot be written.
void writeMesh(const std::string& path, const surface::Mesh& m);
// Reads a mesh in the format of path's extension, as other tools write them: PLY (ascii, binary little- and
// big-endian; x y z, and nx ny nz where all three are there; faces' vertex_indices), STL (binary or ASCII; equal
// corners welded into one vertex), OBJ (v, vn, f in every corner form, negative indices; normals where every corner
// has one, each vertex's the mean of its corners') and VTK XML PolyData (ascii, base64, raw appended, zlib; Polys
// and Strips; the PointData's Normals). Polygons become triangle fans; other elements (lines, texture coordinates,
// materials) are read past. Throws vislab::Error(path, why) for a file that is truncated, lies about its counts,
// names a vertex it does not have or holds a vertex that is not finite.
surface::Mesh readMesh(const std::string& path);

}  // namespace vislab::io
