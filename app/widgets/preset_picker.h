#pragma once
// The ParaView preset file the Colormap and Transfer function panels share, and its picker.
#include <string>
#include <vector>

#include "vislab/color/paraview_preset.h"

namespace vislab::app {

// A preset file (ParaView's Choose Preset > Export) loaded in the lab, and where exports go; not saved.
struct PresetBrowser {
  std::string path = "presets.json";
  std::vector<color::Preset> presets;
  int selected = 0;
  std::string exportPath = "vislab_preset.json";
};

// The file field with Load, a combo of the loaded presets with a swatch of the picked one, and a button named
// `apply`; true when it is pressed (then b.presets[b.selected] is the preset). Errors go to `message`.
bool presetPicker(PresetBrowser& b, const char* apply, std::string& message);
// Writes presets to b.exportPath (its field and an Export button); errors and success go to `message`.
void presetExport(PresetBrowser& b, const char* button, const std::vector<color::Preset>& presets,
                  std::string& message);

}  // namespace vislab::app
