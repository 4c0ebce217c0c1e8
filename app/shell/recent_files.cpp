// The last session and the recent-files list: $XDG_CONFIG_HOME/vislab (or ~/.config/vislab).
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>

#include "shell/lab_shell.h"
#include "vislab/io/npy.h"

namespace vislab::app {

// Offline runs (--frames), an explicit --session and VISLAB_NO_AUTOSAVE=1 neither restore nor save it.
std::string autosavePath(const LabOptions& opt) {
  if (opt.frames > 0 || !opt.session.empty() || std::getenv("VISLAB_NO_AUTOSAVE")) return {};
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  if (!xdg && !home) return {};
  const std::filesystem::path dir =
      xdg ? std::filesystem::path(xdg) / "vislab" : std::filesystem::path(home) / ".config" / "vislab";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  return ec ? std::string() : (dir / "last-session.json").string();
}

// The list lives next to the last session (recent.json), for interactive runs only.
void loadRecent(Lab& lab) {
  const std::string last = autosavePath(lab.opt);
  if (last.empty()) return;
  lab.recentPath = (std::filesystem::path(last).parent_path() / "recent.json").string();
  try {
    const auto bytes = io::readFileBytes(lab.recentPath);
    const auto j = nlohmann::json::parse(std::string(bytes.begin(), bytes.end()));
    if (j.contains("recent") && j["recent"].is_array())
      for (const auto& p : j["recent"])
        if (p.is_string() && lab.recent.size() < 8) lab.recent.push_back(p.get<std::string>());
  } catch (const std::exception&) {
    // no list yet, or an unreadable one: start empty (it is rewritten on the next open)
  }
}

void rememberFile(Lab& lab, const std::string& path) {
  if (path.empty() || path.rfind("builtin:", 0) == 0) return;
  std::error_code ec;
  const auto abs = std::filesystem::absolute(path, ec);
  lab.recent = addRecent(lab.recent, ec ? path : abs.lexically_normal().string());
  if (lab.recentPath.empty()) return;
  try {
    const std::string text = nlohmann::json{{"recent", lab.recent}}.dump(2) + "\n";
    io::writeFileAtomic(lab.recentPath, text.data(), text.size());
  } catch (const std::exception& e) {
    lab.model.message = std::string("error: ") + e.what();
  }
}

}  // namespace vislab::app
