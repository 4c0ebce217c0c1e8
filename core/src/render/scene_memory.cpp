#include "vislab/render/scene_memory.h"

#include <numeric>

#include "vislab/render/march_plan.h"
#include "vislab/render/raycaster.h"

namespace vislab::render {

SceneNeeds sceneNeeds(const RenderSettings& s, bool gpu, bool secondAxis) {
  SceneNeeds n;
  n.gradientsSampled =
      s.shading != Shading::None || s.mode == Mode::Tf2d || gpu || s.boundaryK > 0 || s.silhouetteK > 0;
  n.occlusionOpacity = s.aoStrength > 0.0f;
  n.gradients = n.gradientsSampled || n.occlusionOpacity;  // AO: the hemispheres face along the gradient
  n.secondDerivative = s.mode == Mode::Tf2d && secondAxis;
  n.skipBound = usesBoundVolume(s.mode);
  n.compact = !gpu && n.skipBound;
  n.compactGradients = n.compact && s.shading == Shading::Phong && n.gradients;
  return n;
}

SceneNeeds allSceneNeeds() {
  SceneNeeds n;
  n.gradients = n.gradientsSampled = n.secondDerivative = n.skipBound = n.compact = n.compactGradients = true;
  n.histograms = true;
  return n;
}

SceneNeeds withoutCompactCopies(SceneNeeds n) {
  n.compact = n.compactGradients = false;
  return n;
}

std::vector<MemoryItem> memoryEstimate(glm::ivec3 dims, const SceneNeeds& n) {
  const uint64_t count = static_cast<uint64_t>(dims.x) * dims.y * dims.z;
  const auto bricks = [&](int d) { return static_cast<uint64_t>((d + BrickGrid::kSize - 1) / BrickGrid::kSize); };
  const uint64_t brickCount = bricks(dims.x) * bricks(dims.y) * bricks(dims.z);
  std::vector<MemoryItem> items{{"voxels", count * sizeof(float)},
                                {"bricks", brickCount * (2 * sizeof(float) + sizeof(uint8_t))}};
  auto add = [&](bool on, const char* name, uint64_t bytes) {
    if (on) items.push_back({name, bytes});
  };
  add(n.gradients, "gradients", count * sizeof(glm::vec3));
  add(n.secondDerivative, "second derivative", count * sizeof(float));
  add(n.skipBound, "skip bound", count * sizeof(float));
  add(n.compact, "compact voxels and bound", 2 * (count + 1) * sizeof(uint16_t));
  add(n.compactGradients, "compact gradients", 4 * (count + 1) * sizeof(int16_t));
  add(n.occlusionOpacity, "occlusion opacity", count * sizeof(float));
  add(n.histograms, "histograms", (256 + 2 * 256 * 128) * sizeof(double));  // 256 bins, two of 256 x 128
  return items;
}

uint64_t totalBytes(const std::vector<MemoryItem>& items) {
  return std::accumulate(items.begin(), items.end(), uint64_t{0},
                         [](uint64_t a, const MemoryItem& m) { return a + m.bytes; });
}

}  // namespace vislab::render

namespace vislab::render {
uint64_t helperBytes(glm::ivec3 dims, const SceneNeeds& n) {
  const auto items = memoryEstimate(dims, n);
  return totalBytes(items) - items.front().bytes;
}
}  // namespace vislab::render
