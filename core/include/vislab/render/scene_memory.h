#pragma once
// What a volume and the helpers a render reads beside it (render::Scene) take in memory: the one list of which
// helpers a render builds, the estimate made before anything is allocated, and the bytes in use once built.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/render/settings.h"

namespace vislab::render {

// The helpers a scene holds beside the float voxels (each one of Scene's optional members).
struct SceneNeeds {
  bool gradients = false;         // volume::GradientVolume: shading, the 2D TF, illustration, AO, the GPU
  bool gradientsSampled = false;  // the render reads them (Scene::gradients), not only the occlusion grid
  // The gradients may be left out (withoutStoredGradients): the render only shades with them, in the CPU Phong
  // packets, which can differentiate the voxels where they sample instead (Scene::gradientsFromVoxels). Stored
  // ones make a frame 10-20% faster; differentiating saves their 12 bytes per voxel and the time to compute them.
  bool gradientsFromVoxels = false;
  bool secondDerivative = false;  // volume::SecondDerivativeVolume: the 2D TF's third axis
  bool skipBound = false;         // volume::BoundGrid: MIP and compositing skip ahead by it (CPU)
  bool voxelBound = false;        // the GPU's bound per voxel (volume::voxelSkipBound), packed with the voxels
  bool compact = false;           // volume::CompactVolume: the voxels in 16 bits (CPU packets), where exact
  bool compactGradients = false;  // volume::CompactGradients: gradients in 16 bits (CPU Phong packets), where exact
  bool occlusionOpacity = false;  // the opacity per voxel the ambient-occlusion grid is computed from (transient)
  bool histograms = false;        // the Raycaster panel's 1D and 2D histograms
};

// Stored gradients make a Phong frame faster than differentiating the voxels only while they are small enough to
// stay largely in cache: the stent CT (4.2 M voxels) 17% faster, the MRI head (7.1 M) 10%, a 256^3 CT (16.8 M) the
// same, and the 512^3 CT (134 M) 1.5x slower (63 against 43 ms a frame: 8 bytes a voxel gathered instead of 2).
constexpr size_t kStoredGradientsBelowVoxels = size_t{1} << 24;
inline bool storedGradientsPay(glm::ivec3 dims) {
  return static_cast<size_t>(dims.x) * dims.y * dims.z < kStoredGradientsBelowVoxels;
}
// Whether a render of s can shade from the voxels instead of a gradient volume: Phong compositing in the CPU
// packets (trilinear, skipping, no term the packets leave to castRay) with central differences, and nothing else
// that reads gradients.
bool shadesFromVoxels(const RenderSettings& s, bool gpu);
// What a render of s builds: gradients where shading, the 2D TF, illustration, ambient occlusion or the GPU read
// them; the second derivative where the 2D TF uses its third axis; the skip bound for MIP and compositing; the
// compact copies (optional speed-ups, built only where exact and where they fit) on the CPU.
SceneNeeds sceneNeeds(const RenderSettings& s, bool gpu, bool secondAxis);
// Everything (the lab's Raycaster view, which offers every mode without reloading).
SceneNeeds allSceneNeeds();

// One block of memory: what it is ("voxels", "gradients", ...) and its bytes.
struct MemoryItem {
  std::string name;
  uint64_t bytes = 0;
};
// The blocks a scene holds, the voxels first: the one list that the estimate before a load and the bytes held
// after it (the lab's Raycaster panel) both go through, so neither can leave one out (their switches over it are
// checked by -Wswitch).
enum class SceneBlock {
  Voxels,
  Bricks,
  Gradients,
  SecondDerivative,
  SkipBound,
  Compact,
  CompactGradients,
  OcclusionOpacity,
  Histograms
};
inline constexpr SceneBlock kSceneBlocks[] = {
    SceneBlock::Voxels,           SceneBlock::Bricks,           SceneBlock::Gradients,
    SceneBlock::SecondDerivative, SceneBlock::SkipBound,        SceneBlock::Compact,
    SceneBlock::CompactGradients, SceneBlock::OcclusionOpacity, SceneBlock::Histograms};
const char* sceneBlockName(SceneBlock b);  // "voxels", "bricks", "gradients", ...
// One item per block, in kSceneBlocks' order, with bytes(block); blocks of 0 bytes are left out, the voxels never.
template <typename Bytes>
std::vector<MemoryItem> sceneMemory(Bytes&& bytes) {
  std::vector<MemoryItem> items;
  for (const SceneBlock b : kSceneBlocks)
    if (const uint64_t n = bytes(b); n > 0 || b == SceneBlock::Voxels) items.push_back({sceneBlockName(b), n});
  return items;
}
// The bytes of the voxels of a dims volume (bytesPerVoxel each: 4 as float32, 1 or 2 in their native type, with its
// padding) and of each helper in n, voxels first, as the helpers allocate them (sizes of their arrays; the 8^3 brick
// grid is always there; no 16-bit copy of voxels that are 16-bit already).
std::vector<MemoryItem> memoryEstimate(glm::ivec3 dims, const SceneNeeds& n, size_t bytesPerVoxel = sizeof(float));
// n without the compact copies: what must fit before a volume is read (the copies are added where they fit).
SceneNeeds withoutCompactCopies(SceneNeeds n);
// n without a gradient volume and its copy where n.gradientsFromVoxels allows it; n itself otherwise.
SceneNeeds withoutStoredGradients(SceneNeeds n);
uint64_t totalBytes(const std::vector<MemoryItem>& items);
// The bytes of n's helpers alone (memoryEstimate without the voxels).
uint64_t helperBytes(glm::ivec3 dims, const SceneNeeds& n, size_t bytesPerVoxel = sizeof(float));

}  // namespace vislab::render
