#pragma once
// Triangle meshes written as the tools people hand them to read them: binary little-endian PLY (3D Slicer, MeshLab,
// Blender), binary STL (printers), Wavefront OBJ with normals, and VTK XML PolyData (.vtp, ParaView).
#include <string>

#include "vislab/surface/mesh.h"

namespace vislab::io {

// Whether path ends in an extension writeMesh writes (.ply, .stl, .obj, .vtp; any case).
bool isMeshFile(const std::string& path);
// Writes m in the format of path's extension: the vertices and triangles as they are, the normals where m has them
// (STL: each triangle's own, from its corners). Throws vislab::Error naming the file on another extension or when
// it cannot be written.
void writeMesh(const std::string& path, const surface::Mesh& m);

}  // namespace vislab::io
