// shadertoy.com's JSON export: parsed, and imported as the lab's passes (files, channels, notes).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../shadertoy_export.h"
#include "vislab/glsl/keyboard.h"
#include "vislab/glsl/shadertoy_json.h"
#include "vislab/util/error.h"

namespace g = vislab::glsl;
using vislab::test::kExport;

namespace {
std::string why(const std::string& text) {
  try {
    g::parseShadertoyJson(text, "x.json");
  } catch (const vislab::Error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("shadertoy json: passes, inputs, samplers and buffers as the site exports them") {
  const auto all = g::parseShadertoyJson(kExport, "x.json");
  REQUIRE(all.size() == 1);
  const auto& s = all[0];
  CHECK(s.name == "Two buffers");
  CHECK(s.author == "me");
  REQUIRE(s.passes.size() == 5);
  CHECK(s.passes[1].buffer == 0);
  CHECK(s.passes[2].buffer == 1);
  const auto& in = s.passes[1].inputs[0];
  CHECK(in.channel == 1);
  CHECK(in.filter == "linear");
  CHECK(in.wrap == "repeat");
  CHECK(!in.vflip);  // "false" as a string, as the site writes it
  CHECK(s.pass("image")->inputs.size() == 4);
  CHECK(s.pass("cubemap") == nullptr);
  // A list of shaders and the API's {"Results": [...]}.
  std::string list = "[", results = R"({"Shaders": 1, "Results": [)";
  list.append(kExport).append(",").append(kExport).append("]");
  results.append(kExport).append("]}");
  CHECK(g::parseShadertoyJson(list, "l").size() == 2);
  CHECK(g::parseShadertoyJson(results, "r").size() == 1);
  CHECK(g::shadertoyBufferIndex("XdfGR8", "") == 3);
  CHECK(g::shadertoyBufferIndex("", "/media/previz/buffer02.png") == 2);
  CHECK(g::shadertoyBufferIndex("zzz", "") == -1);
  CHECK(why("{").find("x.json: not JSON") == 0);
  CHECK(why(R"({"Shader": {}})").find("no \"Shader\": {\"renderpass\"") != std::string::npos);
  CHECK(why(R"({"Shader": {"renderpass": [{"type": "buffer", "name": "Buffer A", "code": ""}]}})")
            .find("has no image pass") != std::string::npos);
  CHECK(why(R"({"Shader": {"renderpass": [{"type": "image", "name": "Image"}]}})").find("pass 'Image' has no code") !=
        std::string::npos);
  CHECK(why(R"({"Shader": {"renderpass": [{"type": "buffer", "name": "Buffer E", "code": ""}]}})")
            .find("is not Buffer A..D") != std::string::npos);
}

TEST_CASE("keyboard: rows down, pressed this frame, toggled; a scripted track flips keys at their times") {
  g::KeyboardState k;
  k.set(32, true);  // a press: down, pressed, toggled
  CHECK(k.texels[32] == 255);
  CHECK(k.texels[256 + 32] == 255);
  CHECK(k.texels[512 + 32] == 255);
  k.beginFrame();  // next frame, still held: pressed clears, the rest stays
  k.set(32, true);
  CHECK(k.texels[32] == 255);
  CHECK(k.texels[256 + 32] == 0);
  CHECK(k.texels[512 + 32] == 255);
  k.set(32, false);  // released: up, toggle kept until the next press
  CHECK(k.texels[32] == 0);
  CHECK(k.texels[512 + 32] == 255);
  k.set(32, true);  // the second press toggles back
  CHECK(k.texels[512 + 32] == 0);
  k.set(300, true);                                             // outside the texture: ignored
  const auto track = g::parseKeyTrack("1.0:65,0.5:65,0.5:32");  // sorted by time, ties in order
  REQUIRE(track.size() == 3);
  CHECK(track[0].time == 0.5);
  CHECK(track[0].key == 65);
  CHECK(track[2].time == 1.0);
  g::KeyboardState s;
  g::applyKeyTrack(track, -1.0, 0.4, s);  // nothing yet
  CHECK(!s.down(65));
  g::applyKeyTrack(track, 0.4, 0.5, s);  // the frame at 0.5 sees the presses at 0.5
  CHECK(s.down(65));
  CHECK(s.down(32));
  CHECK(s.texels[256 + 65] == 255);
  s.beginFrame();
  g::applyKeyTrack(track, 0.5, 1.0, s);  // 65 flips up at 1.0
  CHECK(!s.down(65));
  CHECK(s.down(32));
  CHECK(s.texels[512 + 65] == 255);  // toggled once
  CHECK_THROWS_WITH_AS(g::parseKeyTrack("0.5:32,x"), doctest::Contains("'x' is not time:keycode"), vislab::Error);
  CHECK_THROWS_AS(g::parseKeyTrack("0.5:256"), vislab::Error);
  CHECK_THROWS_AS(g::parseKeyTrack("-1:32"), vislab::Error);
}
