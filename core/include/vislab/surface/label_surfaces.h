#pragma once
// One surface a label of a segmentation: each label's mask (volume::labelMask, over the label's own box) at 0.5
// through the iso-surface chain, in the label volume's world, with the label's look from its table.
#include <span>
#include <vector>

#include "vislab/surface/isosurface.h"
#include "vislab/volume/labels.h"

namespace vislab::surface {

struct LabelSurface {
  volume::Label label;  // the table's entry, or the default colour and the value's number where it names none
  Mesh mesh;
  MeshStats stats;
};

// Label `value`'s entry in the table, or the default colour (volume::defaultLabelColor), opaque, named by its number.
volume::Label labelLook(const volume::LabelTable& table, int value);

// The most label surfaces one call makes (AAL has 116 labels, FreeSurfer's aseg about 45).
constexpr size_t kMostLabelSurfaces = 1000;

// The surfaces of seg's labels in ascending value (only those in `only` where it is not empty), with s's normals,
// smoothing and decimation (its values are set to 0.5). `missing` (when given): the labels of `only` seg lacks.
// Throws vislab::Error where seg holds a value that is not a whole number, or more than kMostLabelSurfaces labels.
std::vector<LabelSurface> labelSurfaces(const volume::Volume& seg, const std::string& name,
                                        const volume::LabelTable& table, std::span<const int> only,
                                        IsosurfaceSettings s, std::vector<int>* missing = nullptr);
// A segmentation file as the volume view shows it: the label volume at `path` (any volume format the lab reads), its
// table at tablePath ("" : the default colours), the surfaces of the labels `shown` ("3,5"; "" : all) where
// `surfaces` is set (`missing`: those of `shown` it lacks), and where `onto` is given those labels on onto's grid
// (volume::labelIndices: the mask of render::Scene::keep, the slicer's overlay) with each index's look. Throws
// vislab::Error as the readers, labelSurfaces and parseLabelList do.
struct Segmentation {
  volume::Volume labels;
  volume::LabelTable table;
  std::vector<LabelSurface> surfaces;
  std::vector<int> missing;
  volume::Volume onGrid;                  // empty without `onto`
  std::vector<volume::Label> gridLabels;  // gridLabels[k - 1]: the label of onGrid's index k
  // Where the labels' grid is not onto's: that they were resampled to it (nearest voxel), or that they lie outside it.
  std::string gridNote;
};
Segmentation readSegmentation(const std::string& path, const std::string& tablePath, const std::string& shown,
                              bool surfaces, const volume::Volume* onto, const IsosurfaceSettings& s);
// "3,5" (or "3 5") as labels; "" gives none (every label shown). Throws vislab::Error naming the text.
std::vector<int> parseLabelList(const std::string& text);

}  // namespace vislab::surface
