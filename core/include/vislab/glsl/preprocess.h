#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace vislab::glsl {

// Where one line of the assembled source came from.
struct SourceLine {
  int file = -1;  // index into AssembledSource::files; -1 for lines the host injected (the prolog)
  int line = 0;   // 1-based line in that file
};

// A shader with its #include "..." directives resolved (each file once, like an include guard).
struct AssembledSource {
  std::string text;                // what goes to the compiler
  std::vector<std::string> files;  // every file read, the root first (display names, e.g. shaders/lib/x.glsl)
  std::vector<SourceLine> lines;   // lines[k] is the origin of line k + 1 of text
  std::string error;               // empty when assembly succeeded, else "<file>:<line>: <why>"
};

// Reads a file's text, or nullopt when it cannot be read.
using FileReader = std::function<std::optional<std::string>(const std::string& path)>;

// Assembles rootPath: `#include "rel"` is resolved relative to includeRoot (the shaders/ folder) and
// then relative to the including file; a file already included is skipped (so a self-include is
// harmless); a missing file is an error naming the including line. prolog is inserted after the
// #version line (or first, when there is none) and its lines map to file -1. A prolog line "#pragma vislab_epilog"
// ends it: the lines after that one go after the root file (an epilog: ShaderToy's main(), which shadertoy.com also
// appends after the user's code, so that a mainImage defined as a macro is expanded in its call). Includes inside a
// conditional group that is known to be false (#if 0, #ifdef of a name never defined, ...) are not opened.
AssembledSource assemble(const std::string& rootPath, const std::string& includeRoot, const std::string& prolog,
                         const FileReader& reader);

// Rewrites a driver's info log so every "0:LINE(COL)" (Mesa), "0(LINE)" (NVIDIA) or "ERROR: 0:LINE"
// reference reads "<file>:<line>: ..." through the line map. Lines it cannot map are kept as they are.
std::string translateLog(const std::string& log, const AssembledSource& src);

// The first (file, line) a translated log names, for jumping to an error; nullopt when none.
struct LogLocation {
  std::string file;  // display name
  int line = 0;      // 1-based
};
std::optional<LogLocation> firstLocation(const std::string& log, const AssembledSource& src);

// The messages of a translated log that name `file`, by line ("<file>:<line>: <message>" lines), in the
// log's order, for showing each error at its line in an editor.
struct LineMessage {
  int line = 0;         // 1-based
  std::string message;  // the rest of the log line
};
std::vector<LineMessage> messagesForFile(const std::string& translatedLog, const std::string& file);

}  // namespace vislab::glsl
