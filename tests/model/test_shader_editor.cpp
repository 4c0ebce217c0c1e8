// The built-in shader editor beside the file on disk: outside edits followed, conflicts named, nothing overwritten
// silently.
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "vislab/io/npy.h"

#include "model/shader_editor.h"

namespace {
void writeAt(const std::string& path, const std::string& text, int secondsLater) {
  std::ofstream(path, std::ios::binary) << text;
  // A distinct time stamp (file systems keep coarse ones), as an editor's save a while later has.
  std::filesystem::last_write_time(path,
                                   std::filesystem::file_time_type::clock::now() + std::chrono::seconds(secondsLater));
}
std::string readBack(const std::string& path) {
  const auto b = vislab::io::readFileBytes(path);
  return std::string(b.begin(), b.end());
}
}  // namespace

TEST_CASE("shader editor: follows outside edits, names a conflict, never overwrites an outside edit silently") {
  namespace fs = std::filesystem;
  using namespace vislab::app;
  const fs::path dir = fs::temp_directory_path() / "vislab_editor";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "s.glsl").string();
  writeAt(path, "one", 0);
  ShaderEditorState ed;
  followFile(ed, "s.glsl", path);
  CHECK(ed.text == "one");
  // Edited outside, unchanged here: the editor takes the new text.
  writeAt(path, "two", 10);
  followFile(ed, "s.glsl", path);
  CHECK(ed.text == "two");
  CHECK(!ed.conflict);
  // Edited here and outside: a conflict; Save refuses and leaves the outside edit in the file.
  ed.text = "mine";
  ed.dirty = true;
  writeAt(path, "theirs", 20);
  followFile(ed, "s.glsl", path);
  CHECK(ed.conflict);
  CHECK(ed.text == "mine");
  CHECK(!saveEditor(ed, path));
  CHECK(readBack(path) == "theirs");
  // The user keeps theirs...
  takeDiskText(ed);
  CHECK(ed.text == "theirs");
  CHECK(!ed.dirty);
  // ...or, in a second conflict, keeps their own text: written, and followed as the disk's from then on.
  ed.text = "mine again";
  ed.dirty = true;
  writeAt(path, "outside again", 30);
  followFile(ed, "s.glsl", path);
  REQUIRE(ed.conflict);
  CHECK(saveEditor(ed, path, true));
  CHECK(readBack(path) == "mine again");
  followFile(ed, "s.glsl", path);
  CHECK(!ed.conflict);
  CHECK(ed.text == "mine again");
  fs::remove_all(dir);
}
