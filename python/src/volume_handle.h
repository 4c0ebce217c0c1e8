#pragma once
// What a Python vislab.Volume holds: the volume and the scene its last render derived (gradients, bricks, the skip
// bound, 16-bit copies), reused while the settings that shape it stay the same, so that a loop over cameras costs
// what `vislab render --repeat` costs.
#include <memory>
#include <mutex>
#include <string>

#include "cli/render_scene.h"
#include "vislab/render/settings.h"
#include "vislab/volume/volume.h"

namespace vislab::python {

// A render's derived scene, immutable once built: renders on other threads keep theirs while a new one replaces it.
struct CachedScene {
  std::string key;                  // the TFs and every render setting it was built for (sceneKey)
  volume::Volume floatCopy;         // a small volume's voxels as float32, as `vislab render` holds them
  cli::SceneData data;              // points at floatCopy or the handle's volume
  render::RenderSettings settings;  // as deriveScene left them (an unset iso value at the range's middle)
};

struct VolumeHandle : volume::Volume {
  std::mutex sceneMutex;
  std::shared_ptr<const CachedScene> scene;  // guarded by sceneMutex
};

}  // namespace vislab::python
