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

TEST_CASE("glsl: includes in conditional groups the compiler drops are not opened") {
  auto reader = memoryFiles({{"shaders/c.glsl",
                              "#if 0\n#include \"missing.glsl\"\n#endif\n"
                              "#define USE_X 1\n#if USE_X && !defined(NOPE)\n#include \"x.glsl\"\n"
                              "#else\n#include \"also_missing.glsl\"\n#endif\n"
                              "#ifdef NOPE\n#include \"no.glsl\"\n#elif USE_X > 2\n"
                              "#include \"no2.glsl\"\n#else\n#include \"y.glsl\"\n#endif\n"
                              "#ifndef USE_X\n#include \"no3.glsl\"\n#endif\n"
                              "#undef USE_X\n#ifdef USE_X\n#include \"no4.glsl\"\n#endif\n"},
                             {"shaders/x.glsl", "float x;\n"},
                             {"shaders/y.glsl", "float y;\n"}});
  const auto s = g::assemble("shaders/c.glsl", "shaders", "#define FROM_PROLOG", reader);
  CHECK_MESSAGE(s.error.empty(), s.error);
  CHECK(s.text.find("float x;") != std::string::npos);  // USE_X is 1 and NOPE is not defined
  CHECK(s.text.find("float y;") != std::string::npos);  // the #else after #ifdef NOPE and #elif 1 > 2
  CHECK(s.files.size() == 3);
  // What the text cannot decide (a name the driver defines): a missing include is left to the compiler, which
  // reports it only where the group is compiled; one that exists is expanded as before.
  auto driver = memoryFiles({{"shaders/d.glsl",
                              "#ifdef GL_ES\n#include \"es_only.glsl\"\n#endif\n"
                              "#if FROM_PROLOG_VALUE > 1\n#include \"x.glsl\"\n#endif\n"},
                             {"shaders/x.glsl", "float x;\n"}});
  const auto d = g::assemble("shaders/d.glsl", "shaders", "", driver);
  CHECK(d.error.empty());
  CHECK(d.text.find("#include \"es_only.glsl\"") != std::string::npos);
  CHECK(d.text.find("float x;") != std::string::npos);
  // A live group still reports a missing include at its line.
  auto live = memoryFiles({{"shaders/l.glsl", "#define A\n#ifdef A\n#include \"gone.glsl\"\n#endif\n"}});
  CHECK(g::assemble("shaders/l.glsl", "shaders", "", live).error ==
        "shaders/l.glsl:3: cannot open include \"gone.glsl\"");
}

TEST_CASE("glsl: a prolog's epilog goes after the shader (ShaderToy's main() after a mainImage macro)") {
  // Golfed shaders have no function: the macro's statements are what the call in main() expands to.
  auto reader = memoryFiles({{"shaders/golf.glsl", "#define mainImage(O, U) \\\n  O += mod(U.x, 8.)\n"}});
  const auto s = g::assemble("shaders/golf.glsl", "shaders",
                             "#version 330 core\nuniform float iTime;\n#pragma vislab_epilog\n"
                             "void main() { vec4 c; mainImage(c, gl_FragCoord.xy); }\n",
                             reader);
  REQUIRE(s.error.empty());
  CHECK(s.text ==
        "#version 330 core\nuniform float iTime;\n#define mainImage(O, U) \\\n  O += mod(U.x, 8.)\n"
        "void main() { vec4 c; mainImage(c, gl_FragCoord.xy); }\n");
  REQUIRE(s.lines.size() == 5);
  CHECK(s.lines[3].file == 0);
  CHECK(s.lines[4].file == -1);
}
