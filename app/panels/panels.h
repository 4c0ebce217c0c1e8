#pragma once
// One ImGui panel per task, each a free function over plain settings (the imgui_demo shape). Panels
// never call OpenGL; what they cannot do themselves they return as a request.
#include <string>
#include <vector>

#include "gl/shader_watcher.h"
#include "state.h"
#include "vislab/field/grid2d.h"

namespace vislab::app {

// What the Simulation panel shows besides settings.
struct SimulationStatus {
  long steps = 0;               // steps since reset
  float stepsPerSecond = 0.0f;  // measured simulation rate
  float framesPerSecond = 0.0f; // measured frame rate
};
// Buttons the Simulation panel pressed this frame.
struct SimulationRequests {
  bool reset = false;      // clear the fields
  bool singleStep = false; // one step while paused
};
SimulationRequests drawSimulationPanel(SimulationSettings& s, const SimulationStatus& status);

void drawPreprocessingPanel(filters::PreprocessOptions& p);

// dataRange: range of the shown field (for the auto button); forced: quantization's [0, L], if any.
void drawColormapPanel(ColormapSettings& c, field::Range dataRange, bool rangeForced);

void drawHeightplotPanel(HeightplotSettings& h);
// What the Isolines panel shows and asks for.
struct IsolineStatus {
  size_t segments = 0;      // segments drawn this frame
  float extractMs = 0.0f;   // time of the extraction
  field::Range colormapRange;  // for "use colormap range"
};
struct IsolineRequests {
  bool exportFile = false;  // write settings.exportPath (.svg or .json)
};
IsolineRequests drawIsolinesPanel(IsolineSettings& s, const IsolineStatus& status);
void drawRaycasterPanel(RaycasterSettings& s);
void drawTransferFunctionPanel(RaycasterSettings& s);
void drawTf2dPanel(RaycasterSettings& s);

// Requests of the ShaderToy panel.
struct ShadertoyRequests {
  bool loadFile = false;  // (re)load settings.file
  bool resetTime = false; // set time to 0
};
ShadertoyRequests drawShadertoyPanel(ShadertoySettings& s, const std::string& currentError);

// Returns true when the user asked to rebuild every program.
bool drawShaderLogPanel(const std::vector<gl::ShaderLogEntry>& log, const std::vector<std::string>& failing);

// A "(?)" marker with a tooltip, for parameters whose meaning is not obvious.
void helpMarker(const char* text);
// A collapsed "How it works" section with the method's formula and source.
void howItWorks(const char* text);

}  // namespace vislab::app
