#include "vislab/glsl/webgl_differences.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace vislab::glsl {

namespace {
// The text with comments replaced by spaces (newlines kept, so offsets keep their lines).
std::string withoutComments(const std::string& t) {
  std::string s = t;
  for (size_t i = 0; i + 1 < s.size(); ++i) {
    if (s[i] == '/' && s[i + 1] == '/') {
      while (i < s.size() && s[i] != '\n') s[i++] = ' ';
    } else if (s[i] == '/' && s[i + 1] == '*') {
      for (; i < s.size() && !(s[i] == '*' && i + 1 < s.size() && s[i + 1] == '/'); ++i)
        if (s[i] != '\n') s[i] = ' ';
      if (i + 1 < s.size()) s[i] = s[i + 1] = ' ';
    }
  }
  return s;
}

bool identChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

size_t skipSpace(const std::string& s, size_t i) {
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return i;
}

std::string wordAt(const std::string& s, size_t i) {
  size_t e = i;
  while (e < s.size() && identChar(s[e])) ++e;
  return s.substr(i, e - i);
}

// Index just past the ')' matching the '(' at i (or s.size()).
size_t matchParen(const std::string& s, size_t i) {
  int depth = 0;
  for (; i < s.size(); ++i) {
    depth += s[i] == '(';
    if (s[i] == ')' && --depth == 0) return i + 1;
  }
  return s.size();
}

// Where a leading loop header (for (...), while (...)) of the statement at [b, e) ends, or b when there is none.
size_t afterLoopHeader(const std::string& s, size_t b, size_t e) {
  const size_t w = skipSpace(s, b);
  const std::string kw = wordAt(s, w);
  if (kw != "for" && kw != "while") return b;
  const size_t open = skipSpace(s, w + kw.size());
  return open < e && s[open] == '(' ? std::min(matchParen(s, open), e) : b;
}

enum class Block { Function, Struct, Loop, Other };

class Scanner {
 public:
  explicit Scanner(std::string s) : s_(std::move(s)) {}
  std::vector<WebglDifference> run();

 private:
  int lineOf(size_t at) const { return 1 + static_cast<int>(std::count(s_.begin(), s_.begin() + at, '\n')); }
  bool inLoop() const { return std::find(stack_.begin(), stack_.end(), Block::Loop) != stack_.end(); }
  bool inFunction() const { return std::find(stack_.begin(), stack_.end(), Block::Function) != stack_.end(); }
  Block classify(size_t b, size_t e) const;
  void statement(size_t b, size_t e);
  void declaration(size_t b, size_t e);
  void textureBias(size_t b, size_t e);
  void zeroDivision(size_t b, size_t e);
  void note(size_t at, std::string m) { out_.push_back({lineOf(at), std::move(m)}); }
  std::string s_;
  std::vector<Block> stack_;
  std::vector<WebglDifference> out_;
};

Block Scanner::classify(size_t b, size_t e) const {
  const size_t w = skipSpace(s_, b);
  const std::string kw = wordAt(s_, w);
  if (kw == "struct") return Block::Struct;
  if (kw == "for" || kw == "while" || kw == "do") return Block::Loop;
  if (afterLoopHeader(s_, b, e) != b) return Block::Loop;
  return stack_.empty() && s_.find('(', b) < e ? Block::Function : Block::Other;
}

void Scanner::statement(size_t b, size_t e) {
  const bool loopHeader = afterLoopHeader(s_, b, e) != b;
  if (inLoop() || loopHeader) textureBias(loopHeader ? afterLoopHeader(s_, b, e) : b, e);
  zeroDivision(b, e);
  if (inFunction() && stack_.back() != Block::Struct) declaration(afterLoopHeader(s_, b, e), e);
}

// `TYPE a, b[3], c = 1.0;`: every name without '=' is an uninitialised local.
void Scanner::declaration(size_t b, size_t e) {
  static const std::set<std::string> kTypes = {"float",  "int",    "uint",   "bool",   "vec2",   "vec3",   "vec4",
                                               "ivec2",  "ivec3",  "ivec4",  "uvec2",  "uvec3",  "uvec4",  "bvec2",
                                               "bvec3",  "bvec4",  "mat2",   "mat3",   "mat4",   "mat2x2", "mat2x3",
                                               "mat2x4", "mat3x2", "mat3x3", "mat3x4", "mat4x2", "mat4x3", "mat4x4"};
  size_t i = skipSpace(s_, b);
  std::string w = wordAt(s_, i);
  while (w == "highp" || w == "mediump" || w == "lowp") i = skipSpace(s_, i + w.size()), w = wordAt(s_, i);
  if (!kTypes.count(w)) return;
  i = skipSpace(s_, i + w.size());
  if (i >= e || !identChar(s_[i]) || s_[i] == '(') return;
  int depth = 0;
  size_t part = i;
  for (size_t k = i; k <= e; ++k) {
    const char c = k < e ? s_[k] : ',';
    depth += (c == '(' || c == '[') - (c == ')' || c == ']');
    if (depth != 0 || c != ',') continue;
    const std::string text = s_.substr(part, k - part);
    const size_t n = skipSpace(s_, part);
    const std::string name = wordAt(s_, n);
    if (text.find('=') == std::string::npos && !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])))
      note(n, "'" + w + " " + name +
                  "' is declared without a value: shadertoy.com's WebGL sets it to zero, desktop "
                  "OpenGL leaves it undefined; write " +
                  w + " " + name + " = " + w + "(0)");
    part = k + 1;
  }
}

// texture(s, uv, bias) in a loop: a third argument at the call's top level.
void Scanner::textureBias(size_t b, size_t e) {
  for (size_t i = b; i < e; ++i) {
    if (!(i == 0 || !identChar(s_[i - 1]))) continue;
    const std::string w = wordAt(s_, i);
    if (w != "texture" && w != "texture2D") continue;
    const size_t open = skipSpace(s_, i + w.size());
    if (open >= e || s_[open] != '(') continue;
    const size_t close = matchParen(s_, open);
    int depth = 0, commas = 0;
    for (size_t k = open; k < close; ++k) {
      depth += (s_[k] == '(' || s_[k] == '[') - (s_[k] == ')' || s_[k] == ']');
      commas += depth == 1 && s_[k] == ',';
    }
    if (commas >= 2)
      note(i, w + "() with a bias inside a loop: implicit derivatives in non-uniform flow are undefined, WebGL and "
                  "desktop OpenGL pick different mip levels; use textureLod() or move it out of the loop");
    i = open;
  }
}

// `/ 0` or `% 0` with the integer literal 0 (not 0.0, 0x.., 0u..).
void Scanner::zeroDivision(size_t b, size_t e) {
  for (size_t i = b; i < e; ++i) {
    if (s_[i] != '/' && s_[i] != '%') continue;
    if (i + 1 < e && s_[i + 1] == '=') continue;
    const size_t z = skipSpace(s_, i + 1);
    if (z < e && s_[z] == '0' && (z + 1 >= e || (!identChar(s_[z + 1]) && s_[z + 1] != '.')))
      note(i, "a division by the integer 0: undefined in GLSL, WebGL and desktop OpenGL give different values");
  }
}

std::vector<WebglDifference> Scanner::run() {
  size_t start = 0;
  int parens = 0;
  for (size_t i = 0; i < s_.size(); ++i) {
    const char c = s_[i];
    if (c == '#') {  // preprocessor lines are not statements
      while (i < s_.size() && s_[i] != '\n') ++i;
      start = i + 1;
      continue;
    }
    parens += (c == '(') - (c == ')');
    if (c == '{') {
      stack_.push_back(classify(start, i));
      start = i + 1;
    } else if (c == '}') {
      if (!stack_.empty()) stack_.pop_back();
      start = i + 1;
    } else if (c == ';' && parens <= 0) {
      statement(start, i);
      start = i + 1;
    }
  }
  return std::move(out_);
}
}  // namespace

std::vector<WebglDifference> webglDifferences(const std::string& text) {
  return Scanner(withoutComments(text)).run();
}

std::string imageNanNote(const std::array<size_t, 4>& nanIn) {
  if (nanIn == std::array<size_t, 4>{}) return "";
  std::string counts;
  for (int c = 0; c < 4; ++c)
    counts += std::string(c ? ", " : "") + "rgba"[c] + " " + std::to_string(nanIn[static_cast<size_t>(c)]);
  return "NaN in the image pass (" + counts +
         " pixels): drawn as 0 in that channel, here as on shadertoy.com's 8-bit canvas; not a WebGL difference: "
         "pow(x, y) for x < 0, sqrt(x) and log(x) for x < 0 and 0 / 0 are undefined in both and give NaN on GPUs "
         "(a colour below 0 raised to a power, e.g. pow(color, vec3(0.65)) for gamma, is the usual one)";
}

}  // namespace vislab::glsl
