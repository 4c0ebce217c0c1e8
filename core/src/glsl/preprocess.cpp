#include "vislab/glsl/preprocess.h"

#include "conditional_groups.h"

#include <cctype>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

namespace vislab::glsl {

namespace fs = std::filesystem;

namespace {
struct Assembler {
  const std::string& includeRoot;
  const FileReader& reader;
  AssembledSource out;
  std::set<std::string> seen;
  int depth = 0;
  detail::ConditionalGroups groups;  // across the files, as the compiler reads them: one translation unit

  void emit(const std::string& line, int file, int lineNo) {
    out.text += line;
    out.text += '\n';
    out.lines.push_back({file, lineNo});
  }

  std::string displayName(const std::string& path) const { return fs::path(path).lexically_normal().generic_string(); }

  // Finds an include: first under includeRoot, then next to the including file.
  std::optional<std::pair<std::string, std::string>> find(const std::string& rel, const std::string& from) {
    for (const fs::path& base : {fs::path(includeRoot), fs::path(from).parent_path()}) {
      const std::string p = displayName((base / rel).string());
      if (auto text = reader(p)) return std::make_pair(p, *text);
    }
    return std::nullopt;
  }

  // Returns false on error (out.error set).
  bool addFile(const std::string& path, const std::string& text, const std::string& prolog, bool root) {
    if (++depth > 32) {
      out.error = path + ":1: includes nested deeper than 32 levels";
      return false;
    }
    const int index = static_cast<int>(out.files.size());
    out.files.push_back(path);
    static const std::regex includeRe(R"(^\s*#\s*include\s*[\"<]([^\">]+)[\">].*$)");
    static const std::regex versionRe(R"(^\s*#\s*version\b.*$)");
    // The prolog goes right after #version (which must stay first), or first when there is none.
    const bool hasVersion = root && std::regex_search(text, std::regex(R"((^|\n)\s*#\s*version\b)"));
    bool prologDone = !root;
    auto emitProlog = [&] {
      std::istringstream p(prolog);
      std::string pl;
      while (std::getline(p, pl)) {
        groups.read(pl);
        emit(pl, -1, 0);
      }
      prologDone = true;
    };
    if (!prologDone && !hasVersion) emitProlog();
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
      ++lineNo;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      std::smatch m;
      if (!prologDone && std::regex_match(line, versionRe)) {
        emit(line, index, lineNo);
        emitProlog();
        continue;
      }
      groups.read(line);
      if (std::regex_match(line, m, includeRe)) {
        const std::string rel = m[1];
        const detail::Truth live = groups.live();
        if (live == detail::Truth::False) {  // a group the compiler drops: nothing to open
          emit("// #include \"" + rel + "\" (in a false conditional group)", index, lineNo);
          continue;
        }
        auto found = find(rel, path);
        if (!found && live == detail::Truth::Unknown) {  // maybe dropped: the compiler says so if it is not
          emit(line, index, lineNo);
          continue;
        }
        if (!found) {
          out.error = path + ":" + std::to_string(lineNo) + ": cannot open include \"" + rel + "\"";
          return false;
        }
        emit("// #include \"" + rel + "\"", index, lineNo);
        if (seen.insert(found->first).second && !addFile(found->first, found->second, "", false)) return false;
        continue;
      }
      emit(line, index, lineNo);
    }
    if (!prologDone) emitProlog();
    --depth;
    return true;
  }
};

std::string locationOf(const AssembledSource& src, int assembledLine) {
  if (assembledLine < 1 || assembledLine > static_cast<int>(src.lines.size())) return {};
  const SourceLine& s = src.lines[assembledLine - 1];
  if (s.file < 0) return "<prolog>:" + std::to_string(assembledLine);
  return src.files[s.file] + ":" + std::to_string(s.line);
}

int parseLineNumber(const std::string& s) {
  return s.size() > 9 ? -1 : std::stoi(s);
}

// Mesa "0:12(5): error", NVIDIA "0(12) : error", AMD/ANGLE "ERROR: 0:12: ".
const std::regex& logLineRe() {
  static const std::regex re(R"(^\s*(?:ERROR:\s*|WARNING:\s*)?\d+[:(](\d+)(?:\(\d+\))?\)?\s*:?\s*(.*)$)");
  return re;
}
}  // namespace

AssembledSource assemble(const std::string& rootPath, const std::string& includeRoot, const std::string& prolog,
                         const FileReader& reader) {
  Assembler a{includeRoot, reader, {}, {}, 0};
  const std::string root = a.displayName(rootPath);
  auto text = reader(root);
  if (!text) {
    a.out.error = root + ":0: cannot read the shader file";
    return a.out;
  }
  if (text->find_first_not_of(" \t\r\n") == std::string::npos) {
    a.out.error = root + ":1: the shader file is empty";
    return a.out;
  }
  a.seen.insert(root);
  // A prolog line "#pragma vislab_epilog" ends the prolog: what follows goes after the root file.
  static const std::regex marker(R"((^|\n)[ \t]*#[ \t]*pragma[ \t]+vislab_epilog[^\n]*(\n|$))");
  std::smatch m;
  std::string before = prolog, after;
  if (std::regex_search(prolog, m, marker)) {
    before = prolog.substr(0, static_cast<size_t>(m.position(0))) + m[1].str();
    after = m.suffix().str();
  }
  if (!a.addFile(root, *text, before, true)) return a.out;
  std::istringstream epilog(after);
  for (std::string line; std::getline(epilog, line);) a.emit(line, -1, 0);
  return a.out;
}

std::string translateLog(const std::string& log, const AssembledSource& src) {
  std::istringstream in(log);
  std::string line, out;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, logLineRe())) {
      const std::string loc = locationOf(src, parseLineNumber(m[1]));
      if (!loc.empty()) {
        out += loc + ": " + m[2].str() + "\n";
        continue;
      }
    }
    out += line + "\n";
  }
  return out;
}

std::optional<LogLocation> firstLocation(const std::string& log, const AssembledSource& src) {
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, logLineRe())) continue;
    const int n = parseLineNumber(m[1]);
    if (n < 1 || n > static_cast<int>(src.lines.size()) || src.lines[n - 1].file < 0) continue;
    return LogLocation{src.files[src.lines[n - 1].file], src.lines[n - 1].line};
  }
  return std::nullopt;
}

std::vector<LineMessage> messagesForFile(const std::string& log, const std::string& file) {
  std::vector<LineMessage> out;
  const std::string prefix = file + ":";
  size_t start = 0;
  while (start < log.size()) {
    size_t end = log.find('\n', start);
    if (end == std::string::npos) end = log.size();
    const std::string line = log.substr(start, end - start);
    start = end + 1;
    if (line.compare(0, prefix.size(), prefix) != 0) continue;
    size_t pos = prefix.size(), digits = 0;
    while (pos + digits < line.size() && std::isdigit(static_cast<unsigned char>(line[pos + digits]))) ++digits;
    if (digits == 0 || digits > 9 || pos + digits >= line.size() || line[pos + digits] != ':') continue;
    LineMessage m;
    m.line = std::stoi(line.substr(pos, digits));
    m.message = line.substr(pos + digits + 1);
    while (!m.message.empty() && m.message.front() == ' ') m.message.erase(0, 1);
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace vislab::glsl
