#pragma once
// Segmentations: a volume of integer labels beside the scan (as 3D Slicer, ITK-SNAP and nnU-Net write them, NIfTI
// or NRRD), the table of their colours and names (ITK-SNAP's label description file, 3D Slicer's colour table), the
// labels present and each one's mask.
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/volume/volume.h"

namespace vislab::volume {

struct Label {
  int value = 0;
  glm::vec3 color{1.0f};  // in [0, 1]
  float opacity = 1.0f;
  std::string name;
  bool visible = true;
};

struct LabelTable {
  std::vector<Label> labels;
  const Label* find(int value) const;  // null where the table does not name it
};

// A label table file, told apart by its lines: ITK-SNAP's label description (`IDX R G B A VIS MSH "LABEL"`: colours
// 0-255, opacity 0-1, visibility 0/1, the name quoted) or 3D Slicer's colour table (.ctbl / .txt: `value name r g
// b a`, all 0-255; a name without spaces). '#' starts a comment; blank lines are skipped. Throws vislab::Error(path,
// "line K: why") for a line of neither shape, a value out of range or a label named twice.
LabelTable readLabelTable(const std::string& path);

// The labels in v: its voxels' values other than 0 (the background), ascending. Throws vislab::Error(name, why) where
// a voxel is not a whole number (an intensity volume given as labels).
std::vector<int> labelValues(const Volume& v, const std::string& name);

// The colour of a label no table names: one of 12 distinct colours, by value (1 red, 2 green, 3 blue, ...).
glm::vec3 defaultLabelColor(int value);

// Label `value`'s mask in v over the smallest box of voxels that holds the label: uint8 voxels, 1 inside and 0
// elsewhere (its surface is at 0.5), with one voxel of 0 more on every side (the box + 2, its origin one voxel before
// the box along each axis: the same world) so that a label touching the volume's border still gives a closed surface.
// Marching cubes then walks the label's box, not the whole volume. A label v lacks gives a 3^3 mask of 0.
Volume labelMask(const Volume& v, int value);

// The labels of seg on onto's grid: at each of onto's voxel centres seg's nearest voxel (through both affines, so a
// segmentation on another grid than the scan lies where it lies), as 1 + the position of its label in `labels`; 0
// where it is none of them or outside seg. uint8 voxels for up to 255 labels, uint16 beyond. render::Scene::keep
// counts the non-zero voxels as kept; render::SliceLabels colours each by its index. An empty `labels` stands for
// every label seg holds, ascending (labelValues; it refuses voxels that are not whole numbers).
Volume labelIndices(const Volume& seg, std::span<const int> labels, const Volume& onto);

}  // namespace vislab::volume
