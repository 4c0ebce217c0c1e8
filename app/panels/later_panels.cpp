#include <imgui.h>

#include "panels/panels.h"

namespace vislab::app {

// Frames for the panels whose tasks have their own issues; each grows in place when its issue lands.

}  // namespace vislab::app
