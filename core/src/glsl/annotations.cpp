#include "vislab/glsl/annotations.h"

#include <set>

#include <regex>
#include <sstream>

namespace vislab::glsl {

namespace {
std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}
bool toFloat(const std::string& s, float& out) {
  try {
    size_t used = 0;
    out = std::stof(s, &used);
    return used == s.size();
  } catch (const std::exception&) {
    return false;
  }
}
int components(const std::string& type) {
  if (type == "vec2" || type == "ivec2") return 2;
  if (type == "vec3" || type == "ivec3") return 3;
  if (type == "vec4" || type == "ivec4") return 4;
  return 1;
}
}  // namespace

namespace {
// @range MIN MAX [= D [D ...]]: "" or what is wrong.
std::string rangeTag(Annotation& a, const std::vector<std::string>& args) {
  if (args.size() < 2 || !toFloat(args[0], a.min) || !toFloat(args[1], a.max) || !(a.min < a.max))
    return "@range needs MIN MAX with MIN < MAX";
  if (args.size() > 2) {
    if (args[2] != "=") return "@range defaults follow '='";
    for (size_t i = 3; i < args.size(); ++i) {
      float d;
      if (toFloat(args[i], d)) a.defaults.push_back(d);
    }
  }
  while (static_cast<int>(a.defaults.size()) < components(a.type))
    a.defaults.push_back(a.defaults.empty() ? a.min : a.defaults.back());
  return "";
}

// A uniform's @tag and its words into a: "" or what is wrong.
std::string uniformTag(Annotation& a, const std::string& tag, const std::vector<std::string>& args) {
  if (tag == "range") return rangeTag(a, args);
  if (tag == "choice") {
    a.kind = AnnotationKind::Choice;
    a.choices = args;
    if (a.choices.empty() || a.type != "int") return "@choice needs an int uniform and at least one label";
    a.defaults = {0.0f};
  } else if (tag == "direction") {
    a.kind = AnnotationKind::Direction;
    if (a.type != "vec3") return "@direction needs a vec3 uniform";
    a.defaults = {1.0f, -1.0f, -1.0f};
    for (size_t i = 0; i < args.size() && i < 3; ++i) toFloat(args[i], a.defaults[i]);
  } else if (tag == "color") {
    a.kind = AnnotationKind::Color;
    if (a.type != "vec3" && a.type != "vec4") return "@color needs a vec3 or vec4 uniform";
    a.defaults.assign(static_cast<size_t>(components(a.type)), 1.0f);
    for (size_t i = 0; i < args.size() && i < a.defaults.size(); ++i) toFloat(args[i], a.defaults[i]);
  } else if (tag == "setting") {
    // @setting ROW [VALUE ...]: the uniform follows a render setting of the Compositing / Lighting panels.
    a.kind = AnnotationKind::Setting;
    if (args.empty()) return "@setting needs the name of a render setting";
    a.setting = args[0];
    a.choices.assign(args.begin() + 1, args.end());
  } else {
    return "unknown annotation @" + tag;
  }
  return "";
}
}  // namespace

std::vector<Annotation> parseAnnotations(const std::string& text, std::vector<std::string>* problems) {
  static const std::regex uniformRe(R"(^\s*uniform\s+(\w+)\s+(\w+)\s*;\s*//\s*@(\w+)(.*)$)");
  static const std::regex defineRe(R"(^\s*#\s*define\s+(\w+)\b.*//\s*@toggle\s*$)");
  static const std::regex settingDefineRe(R"(^\s*#\s*define\s+(\w+)\b.*//\s*@setting\s+(\w+)(.*)$)");
  std::vector<Annotation> out;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::smatch m;
    Annotation a;
    a.line = n;
    if (std::regex_match(line, m, defineRe) || std::regex_match(line, m, settingDefineRe)) {
      a.kind = m.size() > 2 ? AnnotationKind::Setting : AnnotationKind::Toggle;
      a.type = "define";
      a.name = m[1];
      if (m.size() > 2) a.setting = m[2], a.choices = words(m[3]);
      out.push_back(a);
      continue;
    }
    if (!std::regex_match(line, m, uniformRe)) continue;
    a.kind = AnnotationKind::Range;
    a.type = m[1];
    a.name = m[2];
    if (const std::string why = uniformTag(a, m[3], words(m[4])); !why.empty()) {
      if (problems) problems->push_back("line " + std::to_string(n) + ": " + why);
      continue;
    }
    out.push_back(a);
  }
  return out;
}

std::string applyToggles(const std::string& text, const std::map<std::string, bool>& toggles) {
  static const std::regex defineRe(R"(^\s*#\s*define\s+(\w+)\b.*//\s*@(toggle\s*|setting\b.*)$)");
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, defineRe)) {
      auto it = toggles.find(m[1]);
      if (it != toggles.end() && !it->second) line = "// (off) " + line;
    }
    out += line + "\n";
  }
  return out;
}

std::map<int, std::string> parseChannelHints(const std::string& text) {
  static const std::set<std::string> known = {"image",   "colormap", "field",   "volume",   "bufferA",
                                              "bufferB", "bufferC",  "bufferD", "keyboard", "cubeA"};
  std::map<int, std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const size_t at = line.find("// @iChannel");
    if (at == std::string::npos || at + 13 > line.size()) continue;
    const char digit = line[at + 12];
    if (digit < '0' || digit > '3') continue;
    std::istringstream rest(line.substr(at + 13));
    std::string source;
    rest >> source;
    if (known.count(source)) out[digit - '0'] = source;
  }
  return out;
}

}  // namespace vislab::glsl
