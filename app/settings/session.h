#pragma once
// Sessions: the lab's settings (AppState) as JSON through the settings tables, and what differs between A and B.
#include <string>
#include <vector>

#include "settings/state.h"

namespace vislab::app {

// What differs between A and B for a view, one line per setting: "raycaster.interp: nearest | trilinear"
// (the shared camera and time are left out).
std::vector<std::string> settingsDifferences(const ViewSettings& a, const ViewSettings& b, ViewKind view);
// Session JSON text of a state.
std::string sessionToJson(const AppState& s);
// Reads session JSON into s: missing keys keep their current values; unknown keys are reported in
// warnings. A "compare": {"b": {...}} object starts B as a copy of A and then applies its keys, so a
// session states only what B changes. Throws vislab::Error(name, why) on malformed JSON.
void sessionFromJson(const std::string& text, const std::string& name, AppState& s, std::vector<std::string>& warnings);
// File versions of the above (writing goes through a temporary file and rename).
void saveSession(const std::string& path, const AppState& s);
void loadSession(const std::string& path, AppState& s, std::vector<std::string>& warnings);

}  // namespace vislab::app
