// shadertoy.com's JSON export: parsed, and imported as the lab's passes (files, channels, notes).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "vislab/glsl/keyboard.h"
#include "vislab/glsl/shadertoy_json.h"
#include "vislab/util/error.h"

#ifdef VISLAB_HAVE_APP_STATE
#include "model/shadertoy_import.h"
#endif

namespace g = vislab::glsl;

namespace {
const char* kExport = R"({"Shader": {"info": {"id": "x1", "name": "Two buffers", "username": "me"}, "renderpass": [
  {"inputs": [], "outputs": [], "code": "#define K 2.0", "name": "Common", "type": "common"},
  {"inputs": [{"id": "XsXGR8", "ctype": "buffer", "channel": 1, "sampler": {"filter": "linear", "wrap": "repeat",
    "vflip": "false"}}], "outputs": [{"id": "4dXGR8", "channel": 0}], "code": "void mainImage(out vec4 c, in vec2 p) {}",
   "name": "Buffer A", "type": "buffer"},
  {"inputs": [], "outputs": [{"id": "XsXGR8", "channel": 0}], "code": "void mainImage(out vec4 c, in vec2 p) {}",
   "name": "Buffer B", "type": "buffer"},
  {"inputs": [{"id": "4dXGR8", "ctype": "buffer", "channel": 0},
              {"id": "t1", "src": "/media/a/present.png", "ctype": "texture", "channel": 1},
              {"id": "t2", "src": "/media/a/absent.jpg", "ctype": "texture", "channel": 2},
              {"id": "k", "src": "/presets/tex00.jpg", "ctype": "keyboard", "channel": 3}],
   "outputs": [{"id": "4dfGRr", "channel": 0}], "code": "void mainImage(out vec4 c, in vec2 p) { c = vec4(K); }",
   "name": "Image", "type": "image"},
  {"inputs": [], "outputs": [], "code": "vec2 mainSound(int s, float t) { return vec2(0); }", "name": "Sound",
   "type": "sound"}]}})";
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

#ifdef VISLAB_HAVE_APP_STATE
TEST_CASE("shadertoy import: passes written with Common first, channels bound, what is missing noted") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "vislab_shadertoy_import";
  fs::remove_all(dir);
  fs::create_directories(dir / "media");
  std::ofstream(dir / "two.json") << kExport;
  std::ofstream(dir / "media" / "present.png") << "not read here";
  const auto r = vislab::app::importShadertoy((dir / "two.json").string());
  CHECK(r.folder == (dir / "two.passes").string());
  std::ifstream image(r.settings.file);
  const std::string text((std::istreambuf_iterator<char>(image)), {});
  CHECK(text.find("#define K 2.0\nvoid mainImage") == 0);  // Common, then the pass
  using vislab::app::ChannelSource;
  CHECK(r.settings.buffers[0].enabled);
  CHECK(r.settings.buffers[1].enabled);
  CHECK(!r.settings.buffers[2].enabled);
  CHECK(r.settings.buffers[0].channels[1].source == ChannelSource::BufferB);
  CHECK(r.settings.buffers[0].channels[1].filter == vislab::app::ChannelFilter::Linear);
  CHECK(r.settings.buffers[0].channels[1].repeat);
  CHECK(!r.settings.buffers[0].channels[1].vflip);
  const auto& ch = r.settings.channels;
  CHECK(ch[0].source == ChannelSource::BufferA);
  CHECK(ch[1].source == ChannelSource::Image);
  CHECK(ch[1].file == (dir / "media" / "present.png").string());
  CHECK(ch[2].source == ChannelSource::Image);  // the checkerboard
  CHECK(fs::exists(ch[2].file));
  CHECK(ch[3].source == ChannelSource::Keyboard);
  REQUIRE(r.notes.size() == 2);
  CHECK(r.notes[0].find("pass Image: iChannel2: /media/a/absent.jpg is not in the media folder") == 0);
  CHECK(r.notes[1].find("pass Sound: a sound pass (mainSound) is compiled, not played") == 0);
  CHECK(r.settings.soundFile == (dir / "two.passes" / "sound.glsl").string());
  CHECK_THROWS_AS(vislab::app::importShadertoy((dir / "two.json").string(), "", 1), vislab::Error);
}

TEST_CASE("shadertoy import: a cubemap pass becomes Cube A; cubemap inputs read it or a cube of the media folder") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "vislab_shadertoy_cube";
  fs::remove_all(dir);
  fs::create_directories(dir / "media");
  std::ofstream(dir / "media" / "sky.jpg") << "not read here";
  std::ofstream(dir / "cube.json") << R"({"Shader": {"info": {"id": "c"}, "renderpass": [
    {"type": "cubemap", "name": "Cube A", "code": "void mainCubemap(out vec4 c, in vec2 f, in vec3 o, in vec3 d) {}",
     "inputs": [{"channel": 0, "type": "cubemap", "id": "4dX3Rr", "src": "/media/previz/cubemap00.png"}],
     "outputs": [{"id": "4dX3Rr", "channel": 0}]},
    {"type": "image", "name": "Image", "code": "void mainImage(out vec4 c, in vec2 f) {}", "inputs": [
      {"channel": 0, "type": "cubemap", "id": "4dX3Rr", "src": "/media/previz/cubemap00.png",
       "sampler": {"filter": "linear"}},
      {"channel": 1, "type": "cubemap", "id": "XdX3zn", "src": "/media/a/sky.jpg"},
      {"channel": 2, "type": "cubemap", "id": "XsX3zn", "src": "/media/a/gone.png"}]}]}})";
  const auto r = vislab::app::importShadertoy((dir / "cube.json").string());
  using vislab::app::ChannelSource;
  CHECK(r.settings.cubeA.enabled);
  CHECK(r.settings.cubeA.file == (dir / "cube.passes" / "cube_a.glsl").string());
  CHECK(r.settings.cubeA.channels[0].source == ChannelSource::CubeA);  // its own previous faces
  CHECK(r.settings.channels[0].source == ChannelSource::CubeA);
  CHECK(r.settings.channels[0].filter == vislab::app::ChannelFilter::Linear);
  CHECK(r.settings.channels[1].source == ChannelSource::Cubemap);
  CHECK(r.settings.channels[1].file == (dir / "media" / "sky.jpg").string());
  CHECK(r.settings.channels[2].source == ChannelSource::Cubemap);  // a checkerboard on every face
  CHECK(fs::exists(r.settings.channels[2].file));
  REQUIRE(r.notes.size() == 1);
  CHECK(r.notes[0].find("pass Image: iChannel2: cubemap /media/a/gone.png is not in the media folder") == 0);
}

TEST_CASE("--ichannelN: the image pass's channels without a session") {
  using vislab::app::ChannelSource;
  vislab::app::ShadertoySettings s;
  vislab::app::RaycasterSettings r;
  vislab::app::applyChannelOption(0, "texture:a.png", s, r);
  CHECK(s.channels[0].source == ChannelSource::Image);
  CHECK(s.channels[0].file == "a.png");
  vislab::app::applyChannelOption(1, "volume:/data/head.nii.gz", s, r);
  CHECK(s.channels[1].source == ChannelSource::Volume);
  CHECK(r.volume == "/data/head.nii.gz");
  vislab::app::applyChannelOption(2, "buffer-c:feedback.glsl", s, r);
  CHECK(s.channels[2].source == ChannelSource::BufferC);
  CHECK(s.buffers[2].enabled);
  CHECK(s.buffers[2].file == "feedback.glsl");
  CHECK(s.buffers[2].channels[0].source == ChannelSource::BufferC);  // its own previous frame
  vislab::app::applyChannelOption(3, "keyboard", s, r);
  CHECK(s.channels[3].source == ChannelSource::Keyboard);
  auto why = [&](const std::string& spec) {
    try {
      vislab::app::applyChannelOption(0, spec, s, r);
    } catch (const vislab::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(why("texture").find("--ichannel0 texture: texture needs a file") == 0);
  CHECK(why("cubemap:sky.png") == "no error");
  CHECK(s.channels[0].source == ChannelSource::Cubemap);
  CHECK(s.channels[0].file == "sky.png");
  CHECK(why("cube-a:cube.glsl") == "no error");
  CHECK(s.channels[0].source == ChannelSource::CubeA);
  CHECK(s.cubeA.enabled);
  CHECK(s.cubeA.file == "cube.glsl");
  CHECK(why("audio:song.wav") == "no error");
  CHECK(s.channels[0].source == ChannelSource::Audio);
  CHECK(why("webcam").find("unknown kind 'webcam'") != std::string::npos);
  CHECK(why("buffer-e:x.glsl").find("unknown kind") != std::string::npos);
}
#endif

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
