#pragma once
// The "How it works" texts of the panels (no GL here: the core-side tests read them).
#include <string>
#include <vector>

namespace vislab::app {

// The panels of the lab, in the order of the panel column.
const std::vector<std::string>& panelNames();
// The "How it works" text of a panel ("" for an unknown name).
const char* helpText(const std::string& panel);

}  // namespace vislab::app
