#pragma once
#include <array>
#include <string>

namespace vislab::app {

// GUI options from the command line (docs/conventions.md#command-line).
struct LabOptions {
  std::string session;    // --session FILE.json
  std::string volume;     // --volume PATH|builtin:NAME
  std::string replay;     // --replay DIR|PATTERN|FILE.npy: a recorded smoke series instead of the live one
  std::string view;       // --view field2d|heightplot|volume|shadertoy
  std::string shadertoy;  // --shadertoy FILE.glsl | FILE.json (a shadertoy.com export)
  std::string keys;       // --keys "t:code,...": scripted ShaderToy key presses
  std::array<std::string, 4> ichannel;  // --ichannel0..3 KIND[:PATH]
  std::string media;  // --media DIR: the textures a ShaderToy export names (default: media/ next to it)
  int width = 1280;   // --size WxH
  int height = 720;
  int frames = 0;               // --frames N (0: run until closed)
  double seconds = 0.0;         // --seconds S: the live lab closes after S seconds (0: when closed)
  std::string screenshot;       // --screenshot OUT.png (after the last frame)
  bool screenshotView = false;  // --screenshot-view: the view alone, not the whole window
  int screenshotScale = 1;      // --screenshot-scale 1|2: the view rendered at that multiple of its size
  double timeStep = 0.0;        // --time-step S (0: real time; --frames alone implies 1/60)
  std::string record;           // --record DIR (one PNG per frame) | FILE.mp4 | FILE.webm
  bool tracing = false;         // --trace-pixel X,Y: the Ray panel records that view pixel's ray every frame
  int traceX = 0, traceY = 0;   // (as if Ctrl were held over it; for figures and tests)
  bool probing = false;         // --probe-pixel X,Y: the volume view's probe reads that pixel as if hovered
  int probeX = 0, probeY = 0;   // (the Raycaster panel's point, the Surface panel's case inspector; for figures)
  std::string shaderRoot;       // folder that holds shaders/
};

// Opens the window and runs the lab; returns the process exit code.
int runLab(const LabOptions& options);

}  // namespace vislab::app
