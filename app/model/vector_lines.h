#pragma once
// What the vector panels draw as lines in a view's picture, in cells: plain data from the model to the views.
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace vislab::app {

// Segments (two points each) and filled triangles (three each), with a colour per point; colors is empty where
// every segment is the 2D view's white.
struct VectorLines {
  // The 2D view's white streamlines, borrowed from the frame that holds them (valid while it is, not copied: a
  // thousand lines are hundreds of thousands of points a frame). Set only where segments is empty.
  std::span<const glm::vec2> borrowed;
  std::vector<glm::vec2> segments;
  std::vector<glm::vec4> colors;
  std::vector<glm::vec2> triangles;
  // The segments' points as drawn: the borrowed lines where set, else segments.
  std::span<const glm::vec2> points() const {
    return borrowed.empty() ? std::span<const glm::vec2>(segments) : borrowed;
  }
  std::vector<glm::vec4> triangleColors;
};

}  // namespace vislab::app
