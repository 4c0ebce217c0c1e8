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

// The lab's movie of the view (README: Time) as ParaView's animation: n frames at t_k = seconds k / n, each with its
// camera (as camera keyframes, one a frame, so ParaView's spline passes through the lab's path at every frame) and the
// data time of the series frame it shows (a step track on a ForceTime filter); none of either: they stand still.
struct ParaViewAnimation {
  int frames = 0;  // 0: a still, no animation
  double seconds = 0.0;
  int fps = 25;
  std::vector<CameraSpec> cameras;  // one a frame, or empty
  std::vector<double> dataTimes;    // one a frame, or empty (not a series)
  double stillTime = 0.0;           // a series' data time the still shows
  bool series = false;              // the data file is a .pvd of time steps
};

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
  ParaViewAnimation animation;
  std::vector<std::string> skipped;  // the lab's settings without a ParaView counterpart, one line each
  std::string madeBy;                // the command or session it came from (a comment)
};

// The script. Run as `pvbatch view.py [--screenshot out.png] [--size WxH] [--animate frames/frame.png | movie.avi]`;
// without --screenshot it renders once (an interactive pvpython session can go on from there); --animate saves the
// animation's frames through SaveAnimation (frame.0000.png ...).
std::string paraViewScript(const ParaViewView& view);

}  // namespace vislab::render
