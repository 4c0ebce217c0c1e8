#include "vislab/surface/label_surfaces.h"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

namespace vislab::surface {

namespace {
std::string dimsText(glm::ivec3 d) {
  return std::to_string(d.x) + " x " + std::to_string(d.y) + " x " + std::to_string(d.z);
}

// What the mask and the overlay make of a segmentation on another grid than the scan's (labelIndices resamples it).
std::string gridNote(const volume::Volume& seg, const volume::Volume& onto, const volume::Volume& onGrid) {
  if (seg.dims == onto.dims && seg.geometry.indexToWorld() == onto.geometry.indexToWorld()) return "";
  if (!(onGrid.maxValue > 0.0f)) return "no label shown (of " + dimsText(seg.dims) + ") falls on the scan's voxels";
  return "the labels' grid (" + dimsText(seg.dims) + ") is not the scan's (" + dimsText(onto.dims) +
         "): resampled to it, nearest voxel";
}
}  // namespace

volume::Label labelLook(const volume::LabelTable& table, int value) {
  if (const volume::Label* l = table.find(value)) return *l;
  return {value, volume::defaultLabelColor(value), 1.0f, std::to_string(value), true};
}

std::vector<LabelSurface> labelSurfaces(const volume::Volume& seg, const std::string& name,
                                        const volume::LabelTable& table, std::span<const int> only,
                                        IsosurfaceSettings s, std::vector<int>* missing) {
  std::vector<int> values = volume::labelValues(seg, name);
  if (missing) {
    missing->clear();
    for (const int l : only)
      if (std::find(values.begin(), values.end(), l) == values.end()) missing->push_back(l);
  }
  if (!only.empty()) std::erase_if(values, [&](int l) { return std::find(only.begin(), only.end(), l) == only.end(); });
  // An intensity volume of whole numbers (a CT) reads as thousands of labels: a mesh each would take minutes.
  if (values.size() > kMostLabelSurfaces)
    throw Error(name, std::to_string(values.size()) + " labels (an intensity volume?): pick at most " +
                          std::to_string(kMostLabelSurfaces) + " of them (--label 3,5)");
  s.values = {0.5f};
  std::vector<LabelSurface> out;
  out.reserve(values.size());
  for (const int value : values) {
    if (s.cancel && s.cancel->load()) throw Error(name, "cancelled");
    LabelSurface ls;
    ls.label = labelLook(table, value);
    ls.mesh = isosurface(volume::labelMask(seg, value), s, &ls.stats);
    out.push_back(std::move(ls));
  }
  return out;
}

Segmentation readSegmentation(const std::string& path, const std::string& tablePath, const std::string& shown,
                              bool surfaces, const volume::Volume* onto, const IsosurfaceSettings& s) {
  Segmentation sg;
  sg.labels = io::readVolume(path);
  sg.table = tablePath.empty() ? volume::LabelTable{} : volume::readLabelTable(tablePath);
  const std::vector<int> only = parseLabelList(shown);
  if (onto) {
    const std::vector<int> onGrid = only.empty() ? volume::labelValues(sg.labels, path) : only;
    sg.onGrid = volume::labelIndices(sg.labels, onGrid, *onto);
    for (const int l : onGrid) sg.gridLabels.push_back(labelLook(sg.table, l));
    sg.gridNote = gridNote(sg.labels, *onto, sg.onGrid);
  }
  if (surfaces) sg.surfaces = labelSurfaces(sg.labels, path, sg.table, only, s, &sg.missing);
  return sg;
}

std::vector<int> parseLabelList(const std::string& text) {
  std::vector<int> out;
  const char* p = text.c_str();
  while (*p) {
    if (*p == ',' || *p == ' ') {
      ++p;
      continue;
    }
    char* end = nullptr;
    const long v = std::strtol(p, &end, 10);
    if (end == p || (*end && *end != ',' && *end != ' ') || v < -2147483647L || v > 2147483647L)
      throw Error("labels '" + text + "'", "expected whole numbers separated by commas, e.g. 3,5");
    out.push_back(static_cast<int>(v));
    p = end;
  }
  return out;
}

}  // namespace vislab::surface
