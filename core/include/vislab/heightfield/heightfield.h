#pragma once
#include <vector>

#include <glm/glm.hpp>

#include "vislab/field/grid2d.h"

namespace vislab::heightfield {

// One vertex of a height plot, laid out for direct upload (9 floats).
struct Vertex {
  float x, y, z;     // position: x = column, y = row, z = scale * height
  float nx, ny, nz;  // unit normal
  float value;       // the colour field's value (colormapped in the shader)
  float dx, dy;      // dh/dx and dh/dy of the unscaled height (central, periodic differences)
};

// Per-vertex gradient of the height by central differences, periodic: dx = (h(x+1) - h(x-1)) / 2,
// dy = (h(y+1) - h(y-1)) / 2 (cell side 1).
struct Gradient {
  field::ScalarGrid dx;  // dh/dx
  field::ScalarGrid dy;  // dh/dy
};
Gradient centralGradient(const field::ScalarGrid& h);

// Fills vertices (resized to width * height) of the surface z = scale * h(x, y), with normals
// normalize(-scale dh/dx, -scale dh/dy, 1) from the central, periodic differences. color gives the
// per-vertex value (same size as h, or empty to use h itself). Reuses the vector's storage.
void buildVertices(const field::ScalarGrid& h, const field::ScalarGrid& color, float scale, std::vector<Vertex>& out);

// Triangle indices of a width x height vertex grid (two triangles per cell), counter-clockwise seen from +z.
std::vector<unsigned> gridIndices(int width, int height);

// The same triangles for a vertex buffer whose rows are `stride` vertices apart (vertex (x, y) at y stride + x,
// stride >= width), visited in vertical bands of `band` cells, all rows of a band before the next: the
// vertices a cell shares with the row below were used a band's width earlier, so a small vertex cache
// (Mesa's draw module keeps 256, indexed by vertex number modulo 256) still holds them.
std::vector<unsigned> gridIndicesBanded(int width, int height, int stride, int band);
// A row stride for gridIndicesBanded: width, padded where rows would meet in a cache indexed modulo 256.
int cacheFriendlyStride(int width, int band);

// Bilinear value of g at (x, y) in sample units, clamped to the grid (for lifting lines onto the surface).
float bilinear(const field::ScalarGrid& g, float x, float y);

// Picking: the first point where the ray origin + t dir (t >= 0; grid units: x = column, y = row, z = scale
// x height) meets the surface z = scale h(x, y), bilinear over [0, width - 1] x [0, height - 1]. Marches in
// quarter cells, then bisects the crossing. False when the ray misses the surface.
bool intersectSurface(const field::ScalarGrid& h, float scale, glm::vec3 origin, glm::vec3 dir, glm::vec3& hit);

}  // namespace vislab::heightfield
