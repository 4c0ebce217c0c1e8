// The lab's import of a shadertoy.com export: its passes and channels, and --ichannelN.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../shadertoy_export.h"
#include "model/shadertoy_import.h"
#include "vislab/glsl/shadertoy_json.h"
#include "vislab/util/error.h"

using vislab::test::kExport;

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
