// Vector field panel: glyphs of the smoke's velocity.
#include <imgui.h>

#include "model/field_frame.h"
#include "panels/panels.h"
#include "settings/view_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

void drawVectorPanel(VectorSettings& s, const FieldFrame& frame) {
  auto row = [&](const char* name) { return fieldWidget(vectorFields(), name, s); };
  row("glyphs");
  if (s.glyphs) {
    row("glyphsX");
    row("glyphsY");
    row("glyphKind");
    row("glyphPlacement");
    row("glyphLength");
    row("glyphScale");
  }
  if (s.glyphs) ImGui::TextDisabled("largest speed %.4g cells per time unit", frame.maxSpeed);
}

}  // namespace vislab::app
