#pragma once
// A line of the Shader log, in a header with no OpenGL so that panels can show the log.
#include <string>

namespace vislab::gl {

// One line of the Shader log panel.
struct ShaderLogEntry {
  double time = 0.0;    // lab time of the event, seconds
  std::string program;  // program name
  bool ok = true;       // rebuilt fine, or failed
  std::string message;  // the mapped compiler log ("shaders/x.frag:12: ...") or "rebuilt"
};

}  // namespace vislab::gl
