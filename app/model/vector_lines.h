#pragma once
// What the vector panels draw as GL lines in a view's picture, in cells: plain data from the model to the views.
#include <vector>

#include <glm/glm.hpp>

namespace vislab::app {

// Segments (two points each) and filled triangles (three each), with a colour per point; colors is empty where
// every segment is the 2D view's white.
struct VectorLines {
  std::vector<glm::vec2> segments;
  std::vector<glm::vec4> colors;
  std::vector<glm::vec2> triangles;
  std::vector<glm::vec4> triangleColors;
};

}  // namespace vislab::app
