// LIC panel: the velocity's line integral convolution shading the 2D view.
#include <imgui.h>

#include "model/field_frame.h"
#include "panels/panels.h"
#include "settings/view_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

void drawLicPanel(VectorSettings& s, const FieldFrame& frame) {
  auto row = [&](const char* name) { return fieldWidget(vectorFields(), name, s); };
  row("lic");
  if (s.lic) {
    row("licLength");
    row("licStrength");
    row("licContrast");
    row("licSeed");
    row("licAnimate");
    if (s.licAnimate) {
      row("licRipple");
      row("licSpeed");
    }
    if (!frame.lic.empty())
      ImGui::TextDisabled("%d x %d in %.1f ms; mean %.3f, deviation %.3f", frame.lic.width, frame.lic.height,
                          frame.licMs, frame.licMean, frame.licDeviation);
  }
}

}  // namespace vislab::app
