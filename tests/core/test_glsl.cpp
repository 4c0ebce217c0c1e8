#include <doctest/doctest.h>

#include <map>

#include "vislab/glsl/preprocess.h"

namespace g = vislab::glsl;

namespace {
g::FileReader memoryFiles(std::map<std::string, std::string> files) {
  return [files](const std::string& p) -> std::optional<std::string> {
    auto it = files.find(p);
    if (it == files.end()) return std::nullopt;
    return it->second;
  };
}
}  // namespace

TEST_CASE("glsl: includes resolved once, line map points into each file") {
  auto reader = memoryFiles(
      {{"shaders/a.frag", "#version 330 core\n#include \"lib/x.glsl\"\n#include \"lib/x.glsl\"\nvoid main() {}\n"},
       {"shaders/lib/x.glsl", "float f() { return 1.0; }\nfloat g() { return 2.0; }\n"}});
  const auto s = g::assemble("shaders/a.frag", "shaders", "#define PROLOG 1", reader);
  REQUIRE(s.error.empty());
  REQUIRE(s.files.size() == 2);
  CHECK(s.files[1] == "shaders/lib/x.glsl");
  // Lines: 1 #version, 2 prolog, 3 include marker, 4-5 x.glsl, 6 second include marker, 7 main.
  REQUIRE(s.lines.size() == 7);
  CHECK(s.lines[1].file == -1);
  CHECK(s.lines[4].file == 1);
  CHECK(s.lines[4].line == 2);
  CHECK(s.lines[6].line == 4);
  CHECK(s.text.find("#version 330 core\n#define PROLOG 1\n") == 0);
  // A Mesa log line for assembled line 5 reads as x.glsl:2; NVIDIA style too.
  const std::string t = g::translateLog("0:5(12): error: `foo' undeclared\n0(7) : error C0000: syntax\n", s);
  CHECK(t.find("shaders/lib/x.glsl:2: error: `foo' undeclared") != std::string::npos);
  CHECK(t.find("shaders/a.frag:4: error C0000: syntax") != std::string::npos);
  const auto loc = g::firstLocation("0:5(12): error: x", s);
  REQUIRE(loc.has_value());
  CHECK(loc->line == 2);
}

TEST_CASE("glsl: self-include is harmless, missing include names the line, empty file is an error") {
  auto reader = memoryFiles({{"shaders/self.glsl", "#include \"self.glsl\"\nvoid main() {}\n"},
                             {"shaders/miss.frag", "\n\n#include \"lib/none.glsl\"\n"},
                             {"shaders/empty.frag", "  \n"}});
  const auto s = g::assemble("shaders/self.glsl", "shaders", "", reader);
  CHECK(s.error.empty());
  CHECK(s.files.size() == 1);
  const auto m = g::assemble("shaders/miss.frag", "shaders", "", reader);
  CHECK(m.error == "shaders/miss.frag:3: cannot open include \"lib/none.glsl\"");
  CHECK_FALSE(g::assemble("shaders/empty.frag", "shaders", "", reader).error.empty());
  CHECK_FALSE(g::assemble("shaders/absent.frag", "shaders", "", reader).error.empty());
}

TEST_CASE("glsl: prolog goes first when there is no #version (ShaderToy shaders)") {
  auto reader =
      memoryFiles({{"shaders/t.glsl", "// comment\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(1); }\n"}});
  const auto s = g::assemble("shaders/t.glsl", "shaders", "#version 330 core\nuniform float iTime;", reader);
  CHECK(s.text.find("#version 330 core\nuniform float iTime;\n// comment") == 0);
  CHECK(s.lines[2].file == 0);
  CHECK(s.lines[2].line == 1);
}

TEST_CASE("glsl: a translated log's messages for one file, by line, for the editor") {
  const std::string log =
      "shaders/a.glsl:4: error: `x' undeclared\n"
      "shaders/lib/b.glsl:2: warning: unused\n"
      "shaders/a.glsl:12: error: syntax error\n"
      "shaders/a.glsl: no line here\n"
      "shaders/a.glsl:7 missing colon\n";
  const auto m = vislab::glsl::messagesForFile(log, "shaders/a.glsl");
  REQUIRE(m.size() == 2);
  CHECK(m[0].line == 4);
  CHECK(m[0].message == "error: `x' undeclared");
  CHECK(m[1].line == 12);
  CHECK(vislab::glsl::messagesForFile(log, "shaders/lib/b.glsl").size() == 1);
  CHECK(vislab::glsl::messagesForFile("", "x").empty());
}
