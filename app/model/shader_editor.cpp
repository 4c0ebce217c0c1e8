#include "model/shader_editor.h"

#include "vislab/io/npy.h"

namespace vislab::app {

namespace {
std::filesystem::file_time_type stampOf(const std::string& path) {
  std::error_code ec;
  const auto t = std::filesystem::last_write_time(path, ec);
  return ec ? std::filesystem::file_time_type{} : t;
}
}  // namespace

void followFile(ShaderEditorState& ed, const std::string& file, const std::string& path) {
  if (ed.file != file) {  // another file: read it
    ed.file = file;
    ed.dirty = ed.conflict = false;
    ed.message.clear();
    ed.stamp = stampOf(path);
    try {
      const auto bytes = io::readFileBytes(path);
      ed.text.assign(bytes.begin(), bytes.end());
    } catch (const std::exception& e) {
      ed.text.clear();
      ed.message = std::string("error: ") + e.what();
    }
    ed.diskText = ed.text;
    return;
  }
  const auto stamp = stampOf(path);
  if (stamp == ed.stamp) return;
  ed.stamp = stamp;
  std::string disk;
  try {
    const auto bytes = io::readFileBytes(path);
    disk.assign(bytes.begin(), bytes.end());
  } catch (const std::exception&) {
    return;  // mid-write or gone: the next change of its time stamp reads it again
  }
  if (disk == ed.diskText) return;
  ed.diskText = disk;
  if (!ed.dirty) {
    ed.text = disk;
    ed.message = "reloaded: the file changed on disk";
  } else if (disk != ed.text) {
    ed.conflict = true;
    ed.message = "the file changed on disk and here: keep your text (Save overwrites the file) or take the file's";
  }
}

bool saveEditor(ShaderEditorState& ed, const std::string& path, bool overwrite) {
  if (ed.conflict && !overwrite) {
    ed.message = "not saved: the file changed on disk since you started editing; choose which text to keep";
    return false;
  }
  try {
    io::writeFileAtomic(path, ed.text.data(), ed.text.size());
  } catch (const std::exception& e) {
    ed.message = std::string("error: ") + e.what();  // the text stays in the editor
    return false;
  }
  ed.dirty = ed.conflict = false;
  ed.diskText = ed.text;
  ed.stamp = stampOf(path);
  ed.message = "saved " + path + ": the hot reload rebuilds it";
  return true;
}

void takeDiskText(ShaderEditorState& ed) {
  ed.text = ed.diskText;
  ed.dirty = ed.conflict = false;
  ed.message = "took the file's text";
}

}  // namespace vislab::app
