#include "vislab/render/scene_memory.h"

#include "ray_packets.h"

#include <numeric>

#include "vislab/render/march_plan.h"
#include "vislab/render/raycaster.h"

namespace vislab::render {

bool shadesFromVoxels(const RenderSettings& s, bool gpu) {
  return !gpu && s.mode == Mode::Composite && s.shading == Shading::Phong &&
         s.gradientScheme == volume::GradientScheme::Central && detail::packetsTakeSettings(s);
}

SceneNeeds sceneNeeds(const RenderSettings& s, bool gpu, bool secondAxis) {
  SceneNeeds n;
  n.gradientsFromVoxels = shadesFromVoxels(s, gpu);
  n.gradientsSampled =
      s.shading != Shading::None || s.mode == Mode::Tf2d || gpu || s.boundaryK > 0 || s.silhouetteK > 0;
  n.occlusionOpacity = s.aoStrength > 0.0f;
  n.gradients = n.gradientsSampled || n.occlusionOpacity;  // AO: the hemispheres face along the gradient
  n.secondDerivative = s.mode == Mode::Tf2d && secondAxis;
  n.skipBound = usesBoundVolume(s.mode);
  n.voxelBound = gpu && n.skipBound;
  n.compact = !gpu && n.skipBound;
  n.compactGradients = n.compact && s.shading == Shading::Phong && n.gradients;
  return n;
}

SceneNeeds allSceneNeeds() {
  SceneNeeds n;
  n.gradients = n.gradientsSampled = n.secondDerivative = n.skipBound = n.voxelBound = n.compact = true;
  n.compactGradients = true;
  n.histograms = true;
  return n;
}

SceneNeeds withoutStoredGradients(SceneNeeds n) {
  if (n.gradientsFromVoxels) n.gradients = n.gradientsSampled = n.compactGradients = false;
  return n;
}

SceneNeeds withoutCompactCopies(SceneNeeds n) {
  n.compact = n.compactGradients = false;
  return n;
}

const char* sceneBlockName(SceneBlock b) {
  switch (b) {
    case SceneBlock::Voxels:
      return "voxels";
    case SceneBlock::Bricks:
      return "bricks";
    case SceneBlock::Gradients:
      return "gradients";
    case SceneBlock::SecondDerivative:
      return "second derivative";
    case SceneBlock::SkipBound:
      return "skip bound";
    case SceneBlock::Compact:
      return "compact voxels";
    case SceneBlock::CompactGradients:
      return "compact gradients";
    case SceneBlock::OcclusionOpacity:
      return "occlusion opacity";
    case SceneBlock::Histograms:
      return "histograms";
  }
  return "?";
}

std::vector<MemoryItem> memoryEstimate(glm::ivec3 dims, const SceneNeeds& n, size_t bytesPerVoxel) {
  const uint64_t count = static_cast<uint64_t>(dims.x) * dims.y * dims.z;
  const auto bricks = [&](int d) { return static_cast<uint64_t>((d + BrickGrid::kSize - 1) / BrickGrid::kSize); };
  const uint64_t brickCount = bricks(dims.x) * bricks(dims.y) * bricks(dims.z);
  const auto cells = [](int d) {
    return static_cast<uint64_t>((d + volume::BoundGrid::kCell - 1) / volume::BoundGrid::kCell);
  };
  // As the helpers allocate them (their arrays' sizes).
  return sceneMemory([&](SceneBlock b) -> uint64_t {
    switch (b) {
      case SceneBlock::Voxels:  // small volumes are held as float32 (volume::floatWhereSmall)
        return bytesPerVoxel == sizeof(float) || count < volume::kFloatBelowVoxels
                   ? count * sizeof(float)
                   : (count + volume::kNativePadding) * bytesPerVoxel;
      case SceneBlock::Bricks:
        return brickCount * (2 * sizeof(float) + sizeof(uint8_t));
      case SceneBlock::Gradients:
        return n.gradients ? count * sizeof(glm::vec3) : 0;
      case SceneBlock::SecondDerivative:
        return n.secondDerivative ? count * sizeof(float) : 0;
      case SceneBlock::SkipBound:  // the grid; on the GPU the bound per voxel and its packing with the voxels too
        return (n.skipBound ? cells(dims.x) * cells(dims.y) * cells(dims.z) * sizeof(float) : 0) +
               (n.voxelBound ? count * (sizeof(float) + sizeof(glm::vec2)) : 0);
      case SceneBlock::Compact:
        return n.compact && bytesPerVoxel != sizeof(uint16_t) ? (count + 1) * sizeof(uint16_t) : 0;
      case SceneBlock::CompactGradients:
        return n.compactGradients ? 4 * (count + 1) * sizeof(int16_t) : 0;
      case SceneBlock::OcclusionOpacity:
        return n.occlusionOpacity ? count * sizeof(float) : 0;
      case SceneBlock::Histograms:  // 256 bins, two of 256 x 128
        return n.histograms ? (256 + 2 * 256 * 128) * sizeof(double) : 0;
    }
    return 0;
  });
}

uint64_t totalBytes(const std::vector<MemoryItem>& items) {
  return std::accumulate(items.begin(), items.end(), uint64_t{0},
                         [](uint64_t a, const MemoryItem& m) { return a + m.bytes; });
}

uint64_t helperBytes(glm::ivec3 dims, const SceneNeeds& n, size_t bytesPerVoxel) {
  const auto items = memoryEstimate(dims, n, bytesPerVoxel);
  return totalBytes(items) - items.front().bytes;
}
}  // namespace vislab::render
