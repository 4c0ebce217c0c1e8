// The ShaderToy view's GL-free half (model/shadertoy_frame.h): prologs, the passes a frame draws, iFrame, iMouse.
#include <doctest/doctest.h>

#include <string>

#include "model/shadertoy_frame.h"

using namespace vislab::app;

namespace {
const std::string kBase =
    "#version 330 core\nuniform sampler2D iChannel0;\nuniform sampler2D iChannel1;\nuniform sampler2D iChannel2;\n"
    "uniform sampler2D iChannel3;\n";
}  // namespace

TEST_CASE("shadertoy frame: each pass's prolog names its channels' sampler types and its kind, after #version") {
  std::array<ChannelSettings, 4> ch{};
  ch[1].source = ChannelSource::Volume;
  ch[2].source = ChannelSource::Cubemap;
  ch[3].source = ChannelSource::CubeA;
  const std::string image = passProlog(kBase, ch, PassKind::Image);
  CHECK(image.rfind("#version 330 core\n", 0) == 0);
  CHECK(image.find("uniform sampler2D iChannel0;") != std::string::npos);
  CHECK(image.find("uniform sampler3D iChannel1;") != std::string::npos);
  CHECK(image.find("uniform samplerCube iChannel2;") != std::string::npos);
  CHECK(image.find("uniform samplerCube iChannel3;") != std::string::npos);
  CHECK(image.find("#define") == std::string::npos);
  CHECK(passProlog(kBase, {}, PassKind::Buffer).rfind("#version 330 core\n#define VISLAB_KEEP_ALPHA\n", 0) == 0);
  CHECK(passProlog(kBase, {}, PassKind::Cube).rfind("#version 330 core\n#define VISLAB_CUBEMAP\n", 0) == 0);
  // mainSound(int samp, float time) today, mainSound(float time) in older shaders.
  const std::string now = passProlog(kBase, {}, PassKind::Sound, "vec2 mainSound(int samp, float time) {}");
  const std::string old = passProlog(kBase, {}, PassKind::Sound, "vec2 mainSound(float time) {}");
  CHECK(now.find("#define VISLAB_SOUND\n") != std::string::npos);
  CHECK(now.find("#define VISLAB_SOUND_SAMPLE\n") != std::string::npos);
  CHECK(old.find("#define VISLAB_SOUND\n") != std::string::npos);
  CHECK(old.find("VISLAB_SOUND_SAMPLE") == std::string::npos);
}

TEST_CASE("shadertoy frame: the buffers drawn are the enabled ones with a file, A to D; the files of every pass") {
  ShadertoySettings s;
  s.file = "image.glsl";
  s.buffers[2].enabled = true;
  s.buffers[2].file = "c.glsl";
  s.buffers[0].enabled = true;
  s.buffers[0].file = "a.glsl";
  s.buffers[1].file = "b.glsl";  // not enabled
  s.buffers[3].enabled = true;   // no file
  CHECK(bufferPasses(s) == std::vector<int>{0, 2});
  s.cubeA.enabled = true;
  s.cubeA.file = "cube.glsl";
  s.soundFile = "sound.glsl";
  CHECK(passFiles(s) == std::vector<std::string>{"image.glsl", "a.glsl", "c.glsl", "cube.glsl", "sound.glsl"});
}

TEST_CASE("shadertoy frame: iFrame counts frames and starts again at 0 when the clock goes back") {
  ShadertoyClock c;
  CHECK(c.begin(0.0f).frame == 0);
  CHECK(c.begin(0.1f).frame == 1);
  const auto same = c.begin(0.1f);  // a paused clock: the frames go on
  CHECK(same.frame == 2);
  CHECK_FALSE(same.reset);
  CHECK(c.next() == 3);
  const auto back = c.begin(0.05f);  // Reset time, or a session
  CHECK(back.reset);
  CHECK(back.frame == 0);
  CHECK(c.begin(0.06f).frame == 1);
}

TEST_CASE("shadertoy frame: iMouse as shadertoy.com sets it: click, drag, release") {
  ShadertoyClock c;
  const int h = 100;
  ViewInput in;
  in.hovered = true;
  in.mouse = {10.0f, 30.0f};
  c.updateMouse(in, h);
  CHECK(c.mouse() == glm::vec4(0.0f));  // no button: nothing
  in.leftClicked = in.leftDown = true;  // the click's frame: xy = zw = the point, y from the bottom
  c.updateMouse(in, h);
  CHECK(c.mouse() == glm::vec4(10.0f, 70.0f, 10.0f, 70.0f));
  in.leftClicked = false;  // dragging: xy follows, z stays positive, w turns negative after the click's frame
  in.mouse = {20.0f, 40.0f};
  c.updateMouse(in, h);
  CHECK(c.mouse() == glm::vec4(20.0f, 60.0f, 10.0f, -70.0f));
  in.leftDown = false;  // released: z negative, xy where the drag ended
  in.mouse = {50.0f, 50.0f};
  c.updateMouse(in, h);
  CHECK(c.mouse() == glm::vec4(20.0f, 60.0f, -10.0f, -70.0f));
}
