#pragma once
// A segmentation's labels over the slicer's plane (Mode::Slicer): each label shown filled in its colour, outlined, or
// both, as a segmentation is read over its scan in 3D Slicer or ITK-SNAP.
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/volume/labels.h"
#include "vislab/volume/volume.h"

namespace vislab::render {

enum class LabelOverlay { None, Fill, Outline, Both };

struct SliceLabels {
  // On the volume's grid: 0 none, k >= 1 the label of colors[k - 1] (volume::labelIndices, uint8 or uint16).
  const volume::Volume* indices = nullptr;
  std::vector<glm::vec4> colors;  // each index's colour and opacity (0: hidden)
  LabelOverlay overlay = LabelOverlay::Both;
  float fill = 0.4f;  // the fill's opacity, times the label's
};

// SliceLabels::colors of a segmentation's labels in index order: each one's colour and opacity, 0 where its table
// hides it.
std::vector<glm::vec4> labelColors(std::span<const volume::Label> labels);

// Two directions of one voxel within the slicer's plane, whose normal in voxel coordinates is n: u across the axis
// n is least along (the first of equals), w = n x u (normalised n). For a plane across an axis they are the other two.
void planeSteps(glm::vec3 n, glm::vec3& u, glm::vec3& w);

// The overlay at voxel position p on a plane with in-plane steps u and w (planeSteps), straight alpha: the nearest
// voxel's label, on its outline in the plane (the nearest voxel of p + u, p - u, p + w or p - w inside the grid holds
// another index) at the label's opacity, inside it at fill times that; nothing where the voxel holds no label shown.
// The slicer blends it over the grey: mix(grey, rgb, w).
glm::vec4 sliceLabelColor(const SliceLabels& l, glm::vec3 p, glm::vec3 u, glm::vec3 w);

}  // namespace vislab::render
