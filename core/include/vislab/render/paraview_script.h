#pragma once
// A lab volume view as a pvpython / pvbatch script: the same data, transfer functions, camera, background and
// image size in a ParaView pipeline, runnable unchanged under mpiexec.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "vislab/render/camera_spec.h"

namespace vislab::render {

// What ParaView draws: a volume representation with a blend mode, a Contour filter, or a Slice.
enum class ParaViewMode { Composite, Mip, Average, Contour, Slice };

// Everything the script states. Transfer-function values are in data units.
struct ParaViewView {
  std::string dataFile;  // relative to the script: volume.vti or volume.pvti
  std::string arrayName = "values";
  ParaViewMode mode = ParaViewMode::Composite;
  std::vector<double> rgbPoints;      // x r g b ... (ParaView's RGBPoints)
  std::vector<double> opacityPoints;  // x a midpoint sharpness ... (Points)
  float opacityUnitDistance = 1.0f;   // ScalarOpacityUnitDistance, world units
  float sampleDistance = 0.0f;        // world units; 0: ParaView's own choice
  CameraSpec camera;
  glm::vec3 background{0.0f};
  int width = 512, height = 512;
  bool shade = false;  // Phong with a headlight: Ambient, Diffuse, Specular, SpecularPower
  glm::vec4 material{0.1f, 0.7f, 0.2f, 100.0f};
  float contourValue = 0.0f;  // ParaViewMode::Contour
  glm::vec3 contourColor{1.0f};
  glm::vec3 sliceOrigin{0.0f}, sliceNormal{0.0f, 0.0f, 1.0f};  // ParaViewMode::Slice
  std::vector<std::string> skipped;  // the lab's settings without a ParaView counterpart, one line each
  std::string madeBy;                // the command or session it came from (a comment)
};

// The script. Run as `pvbatch view.py [--screenshot out.png] [--size WxH]`; without --screenshot it renders
// once (an interactive pvpython session can go on from there).
std::string paraViewScript(const ParaViewView& view);

}  // namespace vislab::render
