// Panels draw settings only through their rows (widgets/field_widget.h), so a label, a range or a help text is
// written once, in its table. This reads the panels' sources: an ImGui value widget with a label written in the
// panel is an error unless it is one of the few below, which edit something that is not a setting.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {
namespace fs = std::filesystem;

// file (under app/) and label -> why it is not a row.
const std::map<std::pair<std::string, std::string>, const char*>& notSettings() {
  static const char* const kRaw = "the raw-file dialog: a layout for one import, not kept in sessions";
  static const char* const kTf = "an item of the TF (a control point, a 2D widget): the TF's content, not a setting";
  static const char* const kDialog = "a File menu dialog's request (screenshot, ParaView, recording)";
  static const char* const kPreset = "a Keyframes preset's choice: what the next sweep adds, kept in its keys";
  static const char* const kPicker = "picks a file to load (a built-in volume or shader, a preset)";
  static const std::map<std::pair<std::string, std::string>, const char*> m = {
      {{"panels/raycaster.cpp", "dims x y z"}, kRaw},
      {{"panels/raycaster.cpp", "voxel type"}, kRaw},
      {{"panels/raycaster.cpp", "big-endian"}, kRaw},
      {{"panels/raycaster.cpp", "header bytes"}, kRaw},
      {{"panels/raycaster.cpp", "##builtin"}, kPicker},
      {{"panels/shadertoy.cpp", "##builtin"}, kPicker},
      {{"widgets/preset_picker.cpp", "preset"}, kPicker},
      {{"panels/transfer_function.cpp", "point colour"}, kTf},
      {{"panels/transfer_function.cpp", "point value"}, kTf},
      {{"panels/transfer_function.cpp", "widget colour"}, kTf},
      {{"panels/transfer_function.cpp", "intensity"}, kTf},
      {{"panels/transfer_function.cpp", "radius"}, kTf},
      {{"panels/transfer_function.cpp", "shape"}, kTf},
      {{"panels/transfer_function.cpp", "gradient band"}, kTf},
      {{"panels/transfer_function.cpp", "f'' band"}, kTf},
      {{"panels/keyframes.cpp", "sweep"}, kPreset},
      {{"panels/keyframes.cpp", "from, to"}, kPreset},
      {{"shell/menus.cpp", "view only (not the whole window)"}, kDialog},
      {{"shell/menus.cpp", "2x resolution"}, kDialog},
      {{"shell/menus.cpp", "pieces"}, kDialog},
      {{"shell/menus.cpp", "frames per second"}, kDialog},
  };
  return m;
}

// Every (file, label) of a value widget with a literal label in app/panels, app/shell and app/widgets. Text fields
// (InputText) are not counted: paths and names are text, and the tables hold numbers, switches and choices.
std::set<std::pair<std::string, std::string>> literalLabels(const fs::path& app) {
  static const std::regex widget(
      R"(ImGui::(Checkbox|Slider\w*|Drag\w*|Combo|BeginCombo|ColorEdit[34]|ColorPicker[34]|RadioButton|InputInt\d?|InputFloat\d?|InputDouble|InputScalar\w*)\(\s*"([^"]*)\")");
  std::set<std::pair<std::string, std::string>> out;
  for (const char* dir : {"panels", "shell", "widgets"})
    for (const auto& e : fs::directory_iterator(app / dir)) {
      const std::string rel = std::string(dir) + "/" + e.path().filename().string();
      if (rel == "widgets/field_widget.h") continue;  // draws every row: its labels are the rows'
      std::ifstream in(e.path());
      std::stringstream text;
      text << in.rdbuf();
      const std::string s = text.str();
      for (auto it = std::sregex_iterator(s.begin(), s.end(), widget); it != std::sregex_iterator(); ++it)
        out.insert({rel, (*it)[2].str()});
    }
  return out;
}
}  // namespace

TEST_CASE("panels: every settings widget's label comes from a row") {
  const auto found = literalLabels(fs::path(VISLAB_SOURCE_DIR) / "app");
  REQUIRE(found.size() > 10);  // the scan reads the sources
  for (const auto& [where, label] : found) {
    CAPTURE(where);
    CAPTURE(label);
    CHECK_MESSAGE(notSettings().count({where, label}) == 1,
                  "a setting drawn with its own label: give it a row in its table and draw it with fieldWidget");
  }
  // The list holds only widgets that are still there (a row that replaced one takes it off).
  for (const auto& [key, why] : notSettings()) {
    CAPTURE(key.first);
    CAPTURE(key.second);
    CHECK(found.count(key) == 1);
  }
}

TEST_CASE("panels: the scan finds a setting drawn with its own label") {
  // The scan's own check: a file in the shape of the panels before their rows.
  const fs::path dir = fs::temp_directory_path() / "vislab_label_scan";
  fs::create_directories(dir / "panels");
  fs::create_directories(dir / "shell");
  fs::create_directories(dir / "widgets");
  std::ofstream(dir / "panels" / "heightplot.cpp")
      << "ImGui::DragFloat3(\"light position\", h.light, 5.0f);\nImGui::Checkbox( \"wireframe\", &h.wireframe);\n"
         "ImGui::InputText(\"file\", &path);\nfieldWidget(heightplotFields(), \"shading\", h);\n";
  const auto found = literalLabels(dir);
  CHECK(found == std::set<std::pair<std::string, std::string>>{{"panels/heightplot.cpp", "light position"},
                                                               {"panels/heightplot.cpp", "wireframe"}});
  fs::remove_all(dir);
}
