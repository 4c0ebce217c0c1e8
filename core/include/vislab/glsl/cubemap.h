#pragma once
// ShaderToy's cube maps: the ray direction of every face texel (what a Cube A pass draws with), and the six faces
// of a cubemap picture (one cross-layout image, six files, or ShaderToy's name, name_1 .. name_5).
#include <array>
#include <glm/glm.hpp>
#include <string>

#include "vislab/io/png.h"

namespace vislab::glsl {

// Faces in OpenGL's order (GL_TEXTURE_CUBE_MAP_POSITIVE_X + i), which ShaderToy's Cube A pass and its cubemap
// inputs use as well.
inline constexpr int kCubeFaces = 6;
inline constexpr const char* kCubeFaceNames[kCubeFaces] = {"+x", "-x", "+y", "-y", "+z", "-z"};

// M with direction = M * (2s - 1, 2t - 1, 1) for the point (s, t) of face f (s, t in 0..1 from the face's first
// texel, t along its rows): the inverse of OpenGL's cube map face selection (the OpenGL 3.3 specification's table
// 3.21: +x takes sc = -rz, tc = -ry; +y sc = rx, tc = rz; +z sc = rx, tc = -ry; ...), so that a lookup along the
// direction finds the texel that was drawn for it. ShaderToy's corner table gives the same directions.
glm::mat3 cubeFaceBasis(int face);
// The (not normalised) direction through the point (s, t) of face f.
glm::vec3 cubeFaceDirection(int face, float s, float t);

// The six faces (+x, -x, +y, -y, +z, -z), each with its first row at the top as in the file, as a cube map texture
// takes them (uploaded without a flip).
using CubeFaces = std::array<io::Image, kCubeFaces>;
// Splits a cross-layout picture: horizontal (4 x 3 squares: +y above +z; -x, +z, +x, -z in the middle row; -y
// below +z) or vertical (3 x 4: the same top three rows, then -z below -y, turned by 180 degrees). A square picture
// is every face at once. vislab::Error(name, why) for any other shape.
CubeFaces cubeFacesOfCross(const io::Image& cross, const std::string& name);
// The six files of a cubemap at `path`: a folder with px/nx/py/ny/pz/nz, posx/negx/.., or right/left/top/bottom/
// front/back pictures (any extension); or a file name.ext with name_1.ext .. name_5.ext beside it (shadertoy.com's
// media); an empty array for a single picture (a cross). vislab::Error for a folder without the six.
std::array<std::string, kCubeFaces> cubeFaceFiles(const std::string& path);

}  // namespace vislab::glsl
