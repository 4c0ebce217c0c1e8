#include <imgui.h>

#include <cmath>

#include "panels/panels.h"
#include "settings/view_fields.h"
#include "widgets/field_widget.h"

namespace vislab::app {

namespace {
// The pictures' numbers as `vislab compare` prints them (0..1 units).
void drawNumbers(const CompareNumbers& n) {
  if (!n.valid) {
    if (!n.note.empty()) ImGui::TextDisabled("%s", n.note.c_str());
    return;
  }
  const auto& d = n.d;
  ImGui::Text("pictures %d x %d:", n.width, n.height);
  if (ImGui::BeginTable("numbers", 4, ImGuiTableFlags_SizingFixedFit)) {
    auto rgbRow = [](const char* name, const std::array<double, 3>& v) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name);
      for (double x : v) {
        ImGui::TableNextColumn();
        ImGui::Text("%.4f", x);
      }
    };
    rgbRow("max |A - B|", d.max);
    rgbRow("mean |A - B|", d.mean);
    ImGui::EndTable();
  }
  if (std::isfinite(d.psnr))
    ImGui::Text("PSNR %.2f dB   SSIM %.5f", d.psnr, d.ssim);
  else
    ImGui::Text("PSNR infinite (identical)   SSIM %.5f", d.ssim);
  helpMarker(
      "Max and mean per channel (r, g, b) in 0..1; PSNR over r, g, b; SSIM (Wang et al. 2004) of the "
      "luminance with 7 x 7 windows, as scikit-image and `vislab compare` compute them.");
  ImGui::Text("%.3f%% of pixels differ by more than 1/255", 100.0 * d.over1of255);
}
}  // namespace

CompareRequests drawComparePanel(CompareSettings& c, const std::vector<std::string>& differences,
                                 const CompareNumbers& numbers) {
  CompareRequests r;
  auto row = [&](const char* name) { return fieldWidget(compareFields(), name, c); };
  if (row("enabled")) r.start = c.enabled;
  if (!c.enabled) {
    return r;
  }
  row("layout");
  if (c.layout == CompareLayout::Wipe) row("wipe");
  if (c.layout == CompareLayout::Difference) row("gain");
  if (c.layout == CompareLayout::Flicker) row("flickerRate");
  row("editB");
  ImGui::SameLine();
  if (ImGui::SmallButton("A -> B")) r.copyAToB = true;
  ImGui::SameLine();
  if (ImGui::SmallButton("swap")) r.swap = true;
  drawNumbers(numbers);
  if (differences.empty()) {
    ImGui::TextDisabled("A and B are the same: edit B to compare");
  } else {
    ImGui::TextDisabled("A | B differ in:");
    for (const auto& d : differences) ImGui::BulletText("%s", d.c_str());
  }
  return r;
}

}  // namespace vislab::app
