#pragma once
#include <string>
#include <vector>

#include "vislab/volume/volume.h"

namespace vislab::volume {

// Names of the built-in volumes: lighting-scene, marschner-lobb, shepp-logan, ct-phantom.
const std::vector<std::string>& builtinNames();
// Makes a built-in volume ("builtin:" prefix optional); size is the voxels along its longest axis
// (8..512). Throws vislab::Error for an unknown name.
Volume makeBuiltin(const std::string& name, int size = 64);

}  // namespace vislab::volume
