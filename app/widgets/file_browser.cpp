#include "widgets/file_browser.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>

#include "vislab/io/volume_io.h"

namespace vislab::app {

bool fileBrowser(std::string& folder, std::string& chosen, const std::vector<std::string>& extensions) {
  namespace fs = std::filesystem;
  bool picked = false;
  ImGui::InputText("folder", &folder);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "not a folder");
    return false;
  }
  ImGui::BeginChild("files", ImVec2(360, 200), true);
  if (ImGui::Selectable("..")) folder = fs::absolute(folder, ec).parent_path().string();
  std::vector<fs::directory_entry> entries;
  for (const auto& e : fs::directory_iterator(folder, fs::directory_options::skip_permission_denied, ec))
    entries.push_back(e);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    if (a.is_directory() != b.is_directory()) return a.is_directory();
    return a.path().filename() < b.path().filename();
  });
  for (const auto& e : entries) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;  // hidden entries (.config, .git), as file dialogs hide them
    if (e.is_directory(ec)) {
      if (ImGui::Selectable((name + "/").c_str())) folder = e.path().string();
      continue;
    }
    const std::string ext = io::detail::extensionOf(name);
    if (!extensions.empty() && std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) continue;
    if (ImGui::Selectable(name.c_str())) {
      chosen = e.path().string();
      picked = true;
    }
  }
  ImGui::EndChild();
  return picked;
}

bool browseButton(const char* id, std::string& path, std::string& folder, const std::vector<std::string>& extensions) {
  namespace fs = std::filesystem;
  ImGui::PushID(id);
  if (ImGui::Button("Browse...")) {
    std::error_code ec;
    const fs::path parent = fs::absolute(path, ec).parent_path();
    if (!path.empty() && fs::is_directory(parent, ec))
      folder = parent.string();
    else if (folder.empty() || !fs::is_directory(folder, ec))
      folder = fs::current_path(ec).string();
    ImGui::OpenPopup("browse");
  }
  bool picked = false;
  if (ImGui::BeginPopup("browse")) {
    std::string chosen;
    if (fileBrowser(folder, chosen, extensions)) {
      path = chosen;
      picked = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  ImGui::PopID();
  return picked;
}

}  // namespace vislab::app
