#pragma once
// The built-in shader editor's text beside the file on disk: it follows outside edits while it has no unsaved
// changes, says so when both changed (the user chooses), and never overwrites an outside edit silently. GL-free.
#include <filesystem>
#include <string>

namespace vislab::app {

// The editor's state (owned by the lab; not part of a session).
struct ShaderEditorState {
  std::string file;                         // what the text was read from (relative to the shader root, or absolute)
  std::string text;                         // the text being edited
  bool dirty = false;                       // edited since the last save or load
  std::string message;                      // the last load's, reload's or save's result
  std::string lastError;                    // the compiler's error last shown (a new one opens the editor at it)
  bool scrollToError = false;               // a new error: the panel column scrolls to the editor's messages once
  std::string diskText;                     // the file's text as last read or written
  std::filesystem::file_time_type stamp{};  // its modification time then
  bool conflict = false;     // the file changed on disk while the text had unsaved changes: the user chooses
  std::string fileDraft;     // the file field being typed (applied on Enter or Load, not on every keystroke)
  bool fileTyping = false;   // the field had the keyboard last frame
  std::string browseFolder;  // where the file browser was last
};

// Once a frame: reads `path` when the editor's file is not `file` any more, else follows the file on disk (its
// time stamp): a changed file replaces an unedited text, and marks a conflict where the text was edited.
void followFile(ShaderEditorState& ed, const std::string& file, const std::string& path);
// Writes the text to path; refused (false, with a message) while a conflict is not resolved, unless `overwrite`
// (the user chose to keep the editor's text).
bool saveEditor(ShaderEditorState& ed, const std::string& path, bool overwrite = false);
// Resolves a conflict for the file's side: the editor takes the disk's text.
void takeDiskText(ShaderEditorState& ed);

}  // namespace vislab::app
