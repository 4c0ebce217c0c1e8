#include "vislab/volume/labels.h"

#include <limits>
#include <utility>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <tbb/parallel_for.h>

#include "vislab/util/error.h"

namespace vislab::volume {

const Label* LabelTable::find(int value) const {
  for (const auto& l : labels)
    if (l.value == value) return &l;
  return nullptr;
}

namespace {
// A whole number in [lo, hi] from word w of a table line, else an error naming the line and what it is.
int wholeIn(const std::string& w, int lo, int hi, const std::string& what, const std::string& where) {
  char* end = nullptr;
  const long v = std::strtol(w.c_str(), &end, 10);
  if (w.empty() || *end || v < lo || v > hi)
    throw Error(where,
                what + " '" + w + "' is not a whole number in " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<int>(v);
}

// ITK-SNAP: IDX R G B A VIS MSH "LABEL" (the name may hold spaces).
Label itkSnapLine(const std::string& line, const std::string& where) {
  const size_t q0 = line.find('"'), q1 = line.rfind('"');
  if (q1 == q0) throw Error(where, "an ITK-SNAP label line ends in its quoted name");
  std::istringstream in(line.substr(0, q0));
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  if (w.size() != 7) throw Error(where, "an ITK-SNAP label line has 7 numbers before its name (IDX R G B A VIS MSH)");
  Label l;
  l.value = wholeIn(w[0], 0, 65535, "label", where);
  for (int c = 0; c < 3; ++c) l.color[c] = static_cast<float>(wholeIn(w[1 + c], 0, 255, "colour", where)) / 255.0f;
  char* end = nullptr;
  l.opacity = std::strtof(w[4].c_str(), &end);
  if (*end || !(l.opacity >= 0.0f && l.opacity <= 1.0f)) throw Error(where, "opacity '" + w[4] + "' is not in 0..1");
  l.visible = wholeIn(w[5], 0, 1, "visibility", where) == 1;
  l.name = line.substr(q0 + 1, q1 - q0 - 1);
  return l;
}

// 3D Slicer: value name r g b a (0-255).
Label slicerLine(const std::vector<std::string>& w, const std::string& where) {
  if (w.size() != 6) throw Error(where, "a colour table line is 'value name r g b a' (6 words)");
  Label l;
  l.value = wholeIn(w[0], 0, 65535, "label", where);
  l.name = w[1];
  for (int c = 0; c < 3; ++c) l.color[c] = static_cast<float>(wholeIn(w[2 + c], 0, 255, "colour", where)) / 255.0f;
  l.opacity = static_cast<float>(wholeIn(w[5], 0, 255, "opacity", where)) / 255.0f;
  l.visible = l.opacity > 0.0f;
  return l;
}
}  // namespace

LabelTable readLabelTable(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw Error(path, "cannot read the label table (no such file?)");
  LabelTable t;
  std::set<int> seen;
  std::string line;
  for (int k = 1; std::getline(f, line); ++k) {
    const size_t start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') continue;
    if (line.back() == '\r') line.pop_back();
    const std::string where = path + ": line " + std::to_string(k);
    std::istringstream in(line);
    std::vector<std::string> w;
    for (std::string x; in >> x;) w.push_back(x);
    const Label l = line.find('"') != std::string::npos ? itkSnapLine(line, where) : slicerLine(w, where);
    if (!seen.insert(l.value).second) throw Error(where, "label " + std::to_string(l.value) + " is named twice");
    t.labels.push_back(l);
  }
  return t;
}

std::vector<int> labelValues(const Volume& v, const std::string& name) {
  std::vector<char> present(65536 * 2, 0);  // -65536 .. 65535
  bool fractional = false, far = false;
  visitVoxels(v, [&](const auto* d) {
    for (size_t i = 0, n = v.voxelCount(); i < n; ++i) {
      const float x = static_cast<float>(d[i]);
      if (x != std::floor(x)) {
        fractional = true;
        return;
      }
      if (!(x >= -65536.0f && x <= 65535.0f)) {
        far = true;
        return;
      }
      present[static_cast<size_t>(static_cast<int>(x) + 65536)] = 1;
    }
  });
  if (fractional) throw Error(name, "a voxel is not a whole number: a label volume holds integers (0: background)");
  if (far) throw Error(name, "a voxel is past the labels' range -65536..65535");
  std::vector<int> out;
  for (size_t i = 0; i < present.size(); ++i)
    if (present[i] && i != 65536) out.push_back(static_cast<int>(i) - 65536);
  return out;
}

glm::vec3 defaultLabelColor(int value) {
  // 12 colours of distinct hue and lightness (ColorBrewer's Paired, reordered so that neighbours differ).
  static const glm::vec3 kPalette[12] = {{0.89f, 0.10f, 0.11f}, {0.20f, 0.63f, 0.17f}, {0.12f, 0.47f, 0.71f},
                                         {1.00f, 0.50f, 0.00f}, {0.42f, 0.24f, 0.60f}, {0.69f, 0.35f, 0.16f},
                                         {0.98f, 0.60f, 0.60f}, {0.70f, 0.87f, 0.54f}, {0.65f, 0.81f, 0.89f},
                                         {0.99f, 0.75f, 0.44f}, {0.79f, 0.70f, 0.84f}, {1.00f, 1.00f, 0.60f}};
  const int k = ((value - 1) % 12 + 12) % 12;
  return kPalette[k];
}

namespace {
// The smallest box of voxels holding every voxel of `value` (lo > hi on some axis where there is none).
std::pair<glm::ivec3, glm::ivec3> labelBox(const Volume& v, float value) {
  glm::ivec3 lo(std::numeric_limits<int>::max()), hi(-1);
  visitVoxels(v, [&](const auto* s) {
    for (int z = 0; z < v.dims.z; ++z)
      for (int y = 0; y < v.dims.y; ++y) {
        const auto* row = s + v.index(0, y, z);
        int first = -1, last = -1;
        for (int x = 0; x < v.dims.x; ++x)
          if (static_cast<float>(row[x]) == value) {
            if (first < 0) first = x;
            last = x;
          }
        if (first < 0) continue;
        lo = glm::min(lo, glm::ivec3(first, y, z));
        hi = glm::max(hi, glm::ivec3(last, y, z));
      }
  });
  return {lo, hi};
}
}  // namespace

Volume labelMask(const Volume& v, int value) {
  const float target = static_cast<float>(value);
  auto [lo, hi] = labelBox(v, target);
  if (hi.x < 0) lo = hi = glm::ivec3(0);  // no such voxel: a mask of 0 alone
  Volume m;
  m.dims = hi - lo + 3;
  m.geometry = v.geometry;
  m.geometry.origin = v.geometry.toWorld(glm::dvec3(lo - 1));  // mask voxel (1, 1, 1) is v's lo
  m.type = "uint8";
  auto& d = m.native.emplace<VoxelVector<uint8_t>>(m.voxelCount() + kNativePadding, uint8_t{0});
  visitVoxels(v, [&](const auto* s) {
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y) {
        const auto* row = s + v.index(lo.x, y, z);
        uint8_t* out = d.data() + m.index(1, y - lo.y + 1, z - lo.z + 1);
        for (int x = 0; x <= hi.x - lo.x; ++x) out[x] = static_cast<float>(row[x]) == target;
      }
  });
  updateRange(m);
  return m;
}

namespace {
// 1 + the position of each of `labels` (ascending copy for the search), 0 for a value none of them is.
struct IndexOf {
  std::vector<std::pair<int, int>> sorted;  // (label, 1 + its position in the list)
  explicit IndexOf(std::span<const int> labels) {
    for (size_t i = 0; i < labels.size(); ++i) sorted.emplace_back(labels[i], static_cast<int>(i) + 1);
    std::sort(sorted.begin(), sorted.end());
  }
  int operator()(float value) const {
    const int l = static_cast<int>(value);
    auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(l, 0));
    return it != sorted.end() && it->first == l ? it->second : 0;
  }
};

template <class T>
void fillIndices(const Volume& seg, const IndexOf& indexOf, Volume& m) {
  auto& d = m.native.emplace<VoxelVector<T>>(m.voxelCount() + kNativePadding, T{0});
  const bool same = seg.dims == m.dims && seg.geometry.indexToWorld() == m.geometry.indexToWorld();
  const glm::dmat4 ontoToSeg = seg.geometry.worldToIndex() * m.geometry.indexToWorld();
  tbb::parallel_for(0, m.dims.z, [&](int z) {
    for (int y = 0; y < m.dims.y; ++y)
      for (int x = 0; x < m.dims.x; ++x) {
        glm::ivec3 i(x, y, z);
        if (!same) {
          i = glm::ivec3(glm::round(glm::dvec3(ontoToSeg * glm::dvec4(x, y, z, 1.0))));
          if (glm::any(glm::lessThan(i, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(i, seg.dims))) continue;
        }
        d[m.index(x, y, z)] = static_cast<T>(indexOf(seg.at(i.x, i.y, i.z)));
      }
  });
}
}  // namespace

Volume labelIndices(const Volume& seg, std::span<const int> labels, const Volume& onto) {
  std::vector<int> all;
  if (labels.empty()) {
    all = labelValues(seg, "labels");
    labels = all;
  }
  Volume m;
  m.dims = onto.dims;
  m.geometry = onto.geometry;
  const IndexOf indexOf(labels);
  if (labels.size() <= 255) {
    m.type = "uint8";
    fillIndices<uint8_t>(seg, indexOf, m);
  } else {
    m.type = "uint16";
    fillIndices<uint16_t>(seg, indexOf, m);
  }
  updateRange(m);
  return m;
}

}  // namespace vislab::volume
