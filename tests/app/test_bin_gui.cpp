// The GUI under a display: starts, renders frames, writes a screenshot with the panel column and a view.
#include <doctest/doctest.h>

#include <signal.h>

#include <algorithm>
#include <array>

#include <filesystem>

#include <cmath>
#include <fstream>
#include <map>

#include <glm/glm.hpp>

#include "binary.h"
#include "video/sound_file.h"
#include "video/video_writer.h"
#include "vislab/audio/music_texture.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"

using namespace vislab::test;

namespace {
vislab::io::Image shot(const std::string& args, const std::string& name) {
  const std::string out = tmp(name);
  std::filesystem::remove(out);
  const auto r = runVislab(args + " --size 1280x720 --screenshot " + out);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  return vislab::io::decodePng(vislab::io::readFileBytes(out), out);
}

// Standard deviation of the grey level inside a rectangle (x0, y0, x1, y1), row 0 at the top.
double spread(const vislab::io::Image& img, int x0, int y0, int x1, int y1) {
  double s = 0, s2 = 0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const uint8_t* p = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
      const double g = (p[0] + p[1] + p[2]) / 3.0;
      s += g;
      s2 += g * g;
      ++n;
    }
  return std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n)));
}
}  // namespace

TEST_CASE("gui: the default lab renders the panel column and a stirred smoke field") {
  const auto img = shot("--frames 90", "gui_default.png");
  REQUIRE(img.width == 1280);
  REQUIRE(img.height == 720);
  CHECK(spread(img, 0, 30, 370, 700) > 10.0);    // panel column: text and widgets
  CHECK(spread(img, 480, 30, 1180, 710) > 3.0);  // the 2D view: the demo stirring made smoke
}

TEST_CASE("gui: each view renders, and a session file is applied") {
  const auto toy = shot("--view shadertoy --frames 3 --time-step 0.5", "gui_toy.png");
  CHECK(spread(toy, 400, 40, 1270, 710) > 5.0);
  const std::string session = tmp("gray.json");
  {
    std::ofstream f(session);
    f << R"({"colormap": {"name": "grayscale"}, "simulation": {"dim": 32}})";
  }
  const auto gray = shot("--session " + session + " --frames 60", "gui_gray.png");
  // Grey map: r == g == b inside the field.
  const uint8_t* p = &gray.rgba[(static_cast<size_t>(360) * gray.width + 830) * 4];
  CHECK(p[0] == p[1]);
  CHECK(p[1] == p[2]);
}

TEST_CASE("gui: bad options fail with error: and exit 1") {
  auto r = runVislab("--session /nonexistent.json --frames 1");
  CHECK(r.code == 1);
  CHECK(r.output.find("error: /nonexistent.json") != std::string::npos);
  r = runVislab("--view sideways --frames 1");
  CHECK(r.code == 1);
  r = runVislab("--size 12 --frames 1");
  CHECK(r.code == 1);
}

TEST_CASE("gui: the four height plot sessions of the assignment's Figure 1 render and differ") {
  const std::string ex = std::string(VISLAB_SOURCE_DIR) + "/examples/heightplot_";
  std::vector<vislab::io::Image> imgs;
  for (const char* m : {"plain", "gradient", "bivariate", "shaded"})
    imgs.push_back(shot("--session " + ex + m + ".json --frames 120", std::string("hp_") + m + ".png"));
  for (const auto& img : imgs) CHECK(spread(img, 480, 100, 1180, 650) > 5.0);
  // Mean absolute difference of the view area between shaded and unshaded (plain) pictures.
  auto diff = [](const vislab::io::Image& a, const vislab::io::Image& b) {
    double d = 0;
    size_t n = 0;
    for (int y = 100; y < 650; ++y)
      for (int x = 480; x < 1180; ++x, ++n)
        for (int k = 0; k < 3; ++k) {
          const size_t i = (static_cast<size_t>(y) * a.width + x) * 4 + k;
          d += std::abs(static_cast<int>(a.rgba[i]) - static_cast<int>(b.rgba[i]));
        }
    return d / n;
  };
  CHECK(diff(imgs[0], imgs[3]) > 3.0);  // shading changes the picture
  CHECK(diff(imgs[0], imgs[1]) > 3.0);  // gradient colouring too
  CHECK(diff(imgs[0], imgs[2]) > 3.0);  // and the bivariate map
}

TEST_CASE("gui: every ray-casting mode renders the volume view") {
  for (const char* mode : {"slicer", "mip", "average", "iso", "composite", "tf2d", "mida"}) {
    const std::string session = tmp(std::string("mode_") + mode + ".json");
    {
      std::ofstream f(session);
      f << R"({"view": "volume", "raycaster": {"volume": "builtin:shepp-logan:32", "mode": ")" << mode
        << R"(", "isoValue": 0.15, "shading": "phong", "resolutionScale": 0.5,
             "tf2d": [{"intensity": 0.2, "radius": 0.2, "color": [1, 1, 1, 1]}],
             "tf": [[0, 0, 0, 0, 0], [0.1, 1, 1, 1, 0.2], [1, 1, 1, 1, 0.5]]}})";
    }
    INFO(mode);
    const auto img = shot("--session " + session + " --frames 2", std::string("mode_") + mode + ".png");
    CHECK(spread(img, 480, 100, 1180, 650) > 5.0);
  }
}

TEST_CASE("gui: each course ShaderToy shader renders; annotated uniforms and toggles change the picture") {
  const std::string ex = std::string(VISLAB_SOURCE_DIR) + "/examples/shadertoy_";
  std::map<std::string, vislab::io::Image> img;
  for (const char* e :
       {"compositing_0", "compositing_1", "compositing_2", "lighting_central", "lighting_unlit", "combined"}) {
    img[e] = shot("--session " + ex + e + ".json --frames 2 --time-step 0.1", std::string("st_") + e + ".png");
    INFO(e);
    CHECK(spread(img[e], 480, 100, 1180, 650) > 5.0);
  }
  auto diff = [](const vislab::io::Image& a, const vislab::io::Image& b) {
    double d = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) d += std::abs(static_cast<int>(a.rgba[i]) - static_cast<int>(b.rgba[i]));
    return d / static_cast<double>(a.rgba.size());
  };
  CHECK(diff(img["compositing_0"], img["compositing_1"]) > 1.0);      // @choice technique: accumulation vs MIP
  CHECK(diff(img["compositing_1"], img["compositing_2"]) > 1.0);      // MIP vs average
  CHECK(diff(img["lighting_central"], img["lighting_unlit"]) > 0.2);  // @toggle LIGHTING rebuilds the program
  // The Lighting panel's model and material move the course's scene as they move the ray casters.
  const std::string gooch = tmp("st_lighting_gooch.json"), dim = tmp("st_lighting_dim.json");
  const std::string scene = R"({"view": "shadertoy", "shadertoy": {"file": "shaders/shadertoy/lighting.glsl",
      "time": 1.0, "paused": true}, "raycaster": {"gradient": "central", "lightAtEye": false, "lightDirection": [1, -1, -1],)";
  std::ofstream(gooch) << scene << R"("shading": "gooch", "material": [0.5, 0.5, 0.7, 50]}})";
  std::ofstream(dim) << scene << R"("shading": "blinn-phong", "material": [0.1, 0.3, 0.0, 50]}})";
  const auto byGooch = shot("--session " + gooch + " --frames 2 --time-step 0.1", "st_gooch.png");
  const auto byDim = shot("--session " + dim + " --frames 2 --time-step 0.1", "st_dim.png");
  CHECK(diff(img["lighting_central"], byGooch) > 1.0);
  CHECK(diff(img["lighting_central"], byDim) > 1.0);
}

namespace {
// Pixels of the view area (right of the panel column, below the menu bar) that differ by more than 8 in a channel.
size_t viewPixelsDiffering(const vislab::io::Image& a, const vislab::io::Image& b) {
  size_t n = 0;
  for (int y = 30; y < a.height; ++y)
    for (int x = 390; x < a.width; ++x) {
      const size_t i = (static_cast<size_t>(y) * a.width + x) * 4;
      for (int k = 0; k < 3; ++k)
        if (std::abs(int(a.rgba[i + k]) - int(b.rgba[i + k])) > 8) {
          ++n;
          break;
        }
    }
  return n;
}
}  // namespace

TEST_CASE("gui: A/B compare, side by side, wipe and difference differ from the single view and from each other") {
  // Nearest (A) against trilinear (B) on the Marschner-Lobb volume.
  auto session = [](const std::string& name, const std::string& compare) {
    const std::string path = tmp(name);
    std::ofstream f(path);
    f << R"({"view": "volume", "raycaster": {"volume": "builtin:marschner-lobb:24", "mode": "iso", "isoValue": 0.5,
             "interp": "nearest", "jitter": false, "azimuth": 20, "elevation": 30, "zoom": 1.2}, "compare": )"
      << compare << "}";
    return path;
  };
  const auto single =
      shot("--frames 2 --session " + session("ab_single.json", R"({"enabled": false})"), "ab_single.png");
  const std::string b = R"("b": {"raycaster": {"interp": "linear"}})";
  const auto side = shot(
      "--frames 2 --session " + session("ab_side.json", R"({"enabled": true, "layout": "side-by-side", )" + b + "}"),
      "ab_side.png");
  const auto wipe = shot("--frames 2 --session " +
                             session("ab_wipe.json", R"({"enabled": true, "layout": "wipe", "wipe": 0.5, )" + b + "}"),
                         "ab_wipe.png");
  const auto diff =
      shot("--frames 2 --session " + session("ab_diff.json", R"({"enabled": true, "layout": "difference", )" + b + "}"),
           "ab_diff.png");
  const size_t viewArea = static_cast<size_t>(1280 - 390) * (720 - 30);
  CHECK(viewPixelsDiffering(single, side) > viewArea / 20);
  CHECK(viewPixelsDiffering(single, wipe) > viewArea / 200);  // B's half, where nearest and trilinear differ
  CHECK(viewPixelsDiffering(side, wipe) > viewArea / 20);
  CHECK(viewPixelsDiffering(wipe, diff) > viewArea / 20);
  // The wipe shows A (the single view) left of the line: the left part of the view equals the single view.
  size_t leftDiff = 0;
  for (int y = 60; y < 700; ++y)
    for (int x = 400; x < 780; ++x) {
      const size_t i = (static_cast<size_t>(y) * 1280 + x) * 4;
      leftDiff += std::abs(int(single.rgba[i]) - int(wipe.rgba[i])) > 8;
    }
  CHECK(leftDiff < 200u);  // labels only
  // A comparison of identical sides has a black difference image.
  const auto same =
      shot("--frames 2 --session " + session("ab_same.json", R"({"enabled": true, "layout": "difference", "b": {}})"),
           "ab_same.png");
  double sum = 0;
  for (int y = 60; y < 710; ++y)
    for (int x = 420; x < 1270; ++x) sum += same.rgba[(static_cast<size_t>(y) * 1280 + x) * 4 + 1];
  CHECK(sum / (650.0 * 850.0) < 0.5);  // black, not the grey of an empty view
  size_t bright = 0;                   // while nearest against trilinear lights up where they differ
  for (int y = 60; y < 710; ++y)
    for (int x = 420; x < 1270; ++x) bright += diff.rgba[(static_cast<size_t>(y) * 1280 + x) * 4 + 1] > 40;
  CHECK(bright > 2000u);
  // Flicker at 1 Hz: A's picture in the first half of each second, B's in the second (the corner label aside).
  const std::string flicker =
      session("ab_flicker.json", R"({"enabled": true, "layout": "flicker", "flickerRate": 1, )" + b + "}");
  const auto showsA = shot("--frames 2 --time-step 0.1 --session " + flicker, "ab_flicker_a.png");  // t = 0.2 s
  const auto showsB = shot("--frames 2 --time-step 0.3 --session " + flicker, "ab_flicker_b.png");  // t = 0.6 s
  CHECK(viewPixelsDiffering(single, showsA) < 200u);
  CHECK(viewPixelsDiffering(single, showsB) > viewArea / 200);
  CHECK(viewPixelsDiffering(showsA, showsB) > viewArea / 200);
}

TEST_CASE("gui: view-only screenshots, at 1x and 2x, show the view without the panels") {
  const std::string one = tmp("view1.png"), two = tmp("view2.png");
  auto r =
      runVislab("--view shadertoy --frames 2 --time-step 0.5 --size 1280x720 --screenshot-view --screenshot " + one);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  r = runVislab("--view shadertoy --frames 2 --time-step 0.5 --size 1280x720 --screenshot-scale 2 --screenshot " + two);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  const auto a = vislab::io::decodePng(vislab::io::readFileBytes(one), one);
  const auto b = vislab::io::decodePng(vislab::io::readFileBytes(two), two);
  CHECK(a.width < 1280 - 300);  // the panel column is not in it
  CHECK(a.height < 720);
  CHECK(b.width == 2 * a.width);
  CHECK(b.height == 2 * a.height);
  CHECK(spread(b, 0, 0, b.width, b.height) > 5.0);  // a picture, not an empty target
  r = runVislab("--frames 1 --screenshot-scale 3 --screenshot " + tmp("bad.png"));
  CHECK(r.code == 1);
  CHECK(r.output.find("error: --screenshot-scale") != std::string::npos);
}

namespace {
void writeText(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
}
const uint8_t* pixel(const vislab::io::Image& img, int x, int y) {
  return &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
}
}  // namespace

TEST_CASE("gui: ShaderToy channels: a feedback buffer counts frames; colormap, volume and PNG channels are read") {
  // Buffer A adds 1/64 to its own previous frame; the image shows Buffer A: after 16 frames 16/64 = 0.25.
  const std::string bufA = tmp("bufA.glsl"), image = tmp("image.glsl"), session = tmp("channels.json");
  writeText(bufA,
            "void mainImage(out vec4 c, in vec2 p) {\n"
            "  c = texture(iChannel0, p / iResolution.xy) + vec4(1.0 / 64.0);\n}\n");
  writeText(image,
            "void mainImage(out vec4 c, in vec2 p) {\n  vec2 uv = p / iResolution.xy;\n"
            "  if (uv.y > 0.75) c = texture(iChannel0, uv);\n"                          // top: Buffer A
            "  else if (uv.y > 0.5) c = texture(iChannel1, vec2(uv.x, 0.5));\n"         // the colormap
            "  else if (uv.y > 0.25) c = vec4(texture(iChannel2, vec3(uv, 0.5)).r);\n"  // the volume's middle slice
            "  else c = texture(iChannel3, vec2(uv.x, 4.0 * uv.y));\n}\n");             // the PNG, stretched
  // A 2 x 2 PNG: top row red, green; bottom row blue, white (rows stored top first).
  const std::string png = tmp("quad.png");
  const uint8_t px[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  vislab::io::writePng(png, 2, 2, 4, px);
  writeText(session, R"({"view": "shadertoy", "colormap": {"name": "grayscale"},
    "raycaster": {"volume": "builtin:shepp-logan:32"},
    "shadertoy": {"file": ")" +
                         image + R"(", "time": 0, "paused": true,
    "channels": [{"source": "bufferA", "filter": "nearest"}, {"source": "colormap"}, {"source": "volume"},
                 {"source": "image", "file": ")" +
                         png + R"(", "filter": "nearest", "vflip": true}],
    "buffers": [{"enabled": true, "file": ")" +
                         bufA + R"(", "channels": [{"source": "bufferA", "filter": "nearest"}]}]}})");
  const std::string out = tmp("channels.png");
  const auto r =
      runVislab("--session " + session + " --frames 16 --size 1280x720 --screenshot-view --screenshot " + out);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  const auto img = vislab::io::decodePng(vislab::io::readFileBytes(out), out);
  const int w = img.width, h = img.height;
  // Buffer A after 16 frames: 16/64 -> 64 of 255. The first frame renders before the menu bar takes its
  // height: the buffer keeps its pixels through the new size (as shadertoy.com's do), so all 16 count. No feedback
  // would leave 1/64 -> 4.
  const int counted = pixel(img, w / 2, h / 8)[0];
  CHECK(std::abs(counted - 64) <= 1);
  // The grey colormap: dark on the left, light on the right.
  CHECK(pixel(img, 4, 3 * h / 8)[0] < 30);
  CHECK(pixel(img, w - 5, 3 * h / 8)[0] > 225);
  // The volume's middle slice: the Shepp-Logan skull is bright somewhere along the row, the corner is empty.
  int brightest = 0;
  for (int y = h / 2 + 2; y < 3 * h / 4 - 2; ++y)
    for (int x = 0; x < w; ++x) brightest = std::max(brightest, int(pixel(img, x, y)[0]));
  CHECK(brightest > 200);
  CHECK(pixel(img, 2, h / 2 + 4)[0] < 10);
  // The PNG with vflip: upright, so the bottom left of the picture (y near the bottom) is blue.
  const uint8_t* bottomLeft = pixel(img, w / 8, h - 4);
  CHECK(bottomLeft[2] > 200);
  CHECK(bottomLeft[0] < 50);
  const uint8_t* upperLeft = pixel(img, w / 8, 3 * h / 4 + 8);  // the PNG's top row, seen in the lower quarter's top
  CHECK(upperLeft[0] > 200);
}

TEST_CASE("gui: ShaderToy buffers keep the alpha their shader writes (state in alpha), as the site's RGBA targets") {
  // Buffer A keeps a counter in alpha: a = previous a + 1/32, rgb 0. After 8 frames a = 8/32 = 0.25; the image
  // shows it as grey (a forced to 1 would read 1.0 -> 255, never 64).
  const std::string bufA = tmp("alphaA.glsl"), image = tmp("alphaImage.glsl"), session = tmp("alpha.json");
  writeText(bufA,
            "void mainImage(out vec4 c, in vec2 p) {\n"
            "  c = vec4(0.0, 0.0, 0.0, texture(iChannel0, p / iResolution.xy).a + 1.0 / 32.0);\n}\n");
  writeText(image,
            "void mainImage(out vec4 c, in vec2 p) {\n  c = vec4(texture(iChannel0, p / iResolution.xy).a);\n}\n");
  writeText(session, R"({"view": "shadertoy", "shadertoy": {"file": ")" + image + R"(", "time": 0, "paused": true,
    "channels": [{"source": "bufferA", "filter": "nearest"}],
    "buffers": [{"enabled": true, "file": ")" +
                         bufA + R"(", "channels": [{"source": "bufferA", "filter": "nearest"}]}]}})");
  const std::string out = tmp("alpha.png");
  const auto r = runVislab("--session " + session + " --frames 8 --size 640x480 --screenshot-view --screenshot " + out);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  const auto img = vislab::io::decodePng(vislab::io::readFileBytes(out), out);
  const int a = pixel(img, img.width / 2, img.height / 2)[0];
  CHECK(std::abs(a - 64) <= 1);  // 8/32: the first frame's counts survive the view's first new size
}

TEST_CASE("gui: a buffer that initialises itself at iFrame 0 keeps what it wrote (the commonest simulation pattern)") {
  // Buffer A writes 0.5 at iFrame 0 only and copies itself after; the image shows it. Frame 0 must run at the size
  // the buffer keeps: the window's first layout changes the view's size, which restarts iFrame with the buffers.
  const std::string bufA = tmp("initA.glsl"), image = tmp("initImage.glsl"), session = tmp("init.json");
  writeText(bufA,
            "void mainImage(out vec4 c, in vec2 p) {\n"
            "  c = iFrame == 0 ? vec4(0.5) : texture(iChannel0, p / iResolution.xy);\n}\n");
  writeText(image, "void mainImage(out vec4 c, in vec2 p) {\n  c = texture(iChannel0, p / iResolution.xy);\n}\n");
  writeText(session, R"({"view": "shadertoy", "shadertoy": {"file": ")" + image + R"(",
    "channels": [{"source": "bufferA", "filter": "nearest"}],
    "buffers": [{"enabled": true, "file": ")" +
                         bufA + R"(", "channels": [{"source": "bufferA", "filter": "nearest"}]}]}})");
  const std::string out = tmp("init.png");
  const auto r = runVislab("--session " + session + " --frames 5 --size 640x480 --screenshot-view --screenshot " + out);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  const auto img = vislab::io::decodePng(vislab::io::readFileBytes(out), out);
  CHECK(std::abs(int(pixel(img, img.width / 2, img.height / 2)[0]) - 128) <= 1);  // 0.5, not the 0 of a lost frame
}

TEST_CASE("shadertoy-check: relative paths, a golfed mainImage macro, an #include in a false #if group") {
  const std::string dir = tmp("check_forms");
  std::filesystem::create_directories(dir);
  // shadertoy.com's oldest golfed form: no function, the statements of a macro that the call in main() expands.
  writeText(dir + "/golf.glsl", "#define mainImage(O, U) \\\n  O += mod(U.x, 8.) / 8.\n");
  writeText(dir + "/guarded.glsl",
            "#if 0\n#include \"missing.glsl\"\n#endif\n"
            "void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }\n");
  const auto here = std::filesystem::current_path();
  std::filesystem::current_path(dir);  // from the files' folder, by their relative names
  const auto r = runVislab("shadertoy-check golf.glsl guarded.glsl --frames 2 --size 64x48");
  std::filesystem::current_path(here);
  CHECK_MESSAGE(r.code == 0, r.output);
  CHECK(r.output.find("ok   golf.glsl: 1 pass, compiled") != std::string::npos);
  CHECK(r.output.find("ok   guarded.glsl: 1 pass, compiled") != std::string::npos);
}

TEST_CASE("gui: a shadertoy.com export (Common + Buffer A feeding itself + Image) runs as the same passes as files") {
  const std::string common = "float stepOf() { return 1.0 / 32.0; }\n";
  const std::string buffer =
      "void mainImage(out vec4 c, in vec2 p) { c = texture(iChannel0, p / iResolution.xy) + vec4(stepOf()); }\n";
  const std::string image =
      "void mainImage(out vec4 c, in vec2 p) { vec2 uv = p / iResolution.xy; c = uv.x < 0.5 ? texture(iChannel0, uv) "
      ": texture(iChannel1, uv); }\n";
  auto quote = [](const std::string& code) {  // as JSON text
    std::string q;
    for (char ch : code) q += ch == '\n' ? std::string("\\n") : ch == '"' ? std::string("\\\"") : std::string(1, ch);
    return q;
  };
  const std::string dir = tmp("export"), json = dir + "/counter.json";
  std::filesystem::create_directories(dir + "/media");
  const uint8_t px[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  vislab::io::writePng(dir + "/media/quad.png", 2, 2, 4, px);
  writeText(json, R"({"Shader": {"info": {"id": "abcd12", "name": "Counter"}, "renderpass": [
    {"inputs": [], "outputs": [], "code": ")" +
                      quote(common) + R"(", "name": "Common", "type": "common"},
    {"inputs": [{"id": "4dXGR8", "ctype": "buffer", "channel": 0, "sampler": {"filter": "nearest", "wrap": "clamp",
      "vflip": "true"}}], "outputs": [{"id": "4dXGR8", "channel": 0}], "code": ")" +
                      quote(buffer) + R"(", "name": "Buffer A", "type": "buffer"},
    {"inputs": [{"id": "4dXGR8", "ctype": "buffer", "channel": 0, "sampler": {"filter": "nearest", "wrap": "clamp"}},
      {"id": "XdX3zn", "src": "/media/a/quad.png", "ctype": "texture", "channel": 1,
       "sampler": {"filter": "nearest", "wrap": "repeat", "vflip": "true"}},
      {"id": "4dXGRr", "src": "/presets/tex00.jpg", "ctype": "keyboard", "channel": 2}],
     "outputs": [{"id": "4dfGRr", "channel": 0}], "code": ")" +
                      quote(image) + R"(", "name": "Image", "type": "image"}]}})");
  // The same passes by hand: files with Common in front, channels as the export's samplers say.
  const std::string bufFile = tmp("hand_buffer.glsl"), imageFile = tmp("hand_image.glsl"), session = tmp("hand.json");
  writeText(bufFile, common + buffer);
  writeText(imageFile, common + image);
  writeText(session, R"({"view": "shadertoy", "shadertoy": {"file": ")" + imageFile + R"(", "time": 0,
    "channels": [{"source": "bufferA", "filter": "nearest"}, {"source": "image", "file": ")" +
                         dir +
                         R"(/media/quad.png", "filter": "nearest", "repeat": true, "vflip": true}],
    "buffers": [{"enabled": true, "file": ")" +
                         bufFile + R"(", "channels": [{"source": "bufferA", "filter": "nearest"}]}]}})");
  const std::string a = tmp("export.png"), b = tmp("hand.png");
  const auto ra = runVislab("--shadertoy " + json +
                            " --view shadertoy --frames 8 --size 640x480 --screenshot-view "
                            "--screenshot " +
                            a);
  REQUIRE_MESSAGE(ra.code == 0, ra.output);
  CHECK(ra.output.find("note: ") == std::string::npos);  // every input bound (the keyboard too)
  const auto rb = runVislab("--session " + session + " --frames 8 --size 640x480 --screenshot-view --screenshot " + b);
  REQUIRE_MESSAGE(rb.code == 0, rb.output);
  const auto ia = vislab::io::decodePng(vislab::io::readFileBytes(a), a);
  const auto ib = vislab::io::decodePng(vislab::io::readFileBytes(b), b);
  REQUIRE(ia.rgba.size() == ib.rgba.size());
  int worst = 0;
  for (size_t i = 0; i < ia.rgba.size(); ++i) worst = std::max(worst, std::abs(int(ia.rgba[i]) - int(ib.rgba[i])));
  CHECK(worst <= 1);
  const int counted = pixel(ia, ia.width / 4, ia.height / 2)[0];  // the buffer's count: 8/32 (or 7/32)
  CHECK((std::abs(counted - 64) <= 1 || std::abs(counted - 56) <= 1));
  CHECK(pixel(ia, 3 * ia.width / 4, ia.height / 4)[1] > 200);  // the texture's top right: green
}

TEST_CASE("gui: ShaderToy's keyboard texture follows a scripted --keys track (down, pressed this frame, toggled)") {
  // Key 32 (space): rows 0, 1, 2 of the 256 x 3 texture as red, green, blue.
  const std::string image = tmp("keys.glsl"), session = tmp("keys.json");
  writeText(image,
            "void mainImage(out vec4 c, in vec2 p) {\n"
            "  c = vec4(texelFetch(iChannel0, ivec2(32, 0), 0).x, texelFetch(iChannel0, ivec2(32, 1), 0).x,\n"
            "           texelFetch(iChannel0, ivec2(32, 2), 0).x, 1.0);\n}\n");
  writeText(session, R"({"view": "shadertoy", "shadertoy": {"file": ")" + image + R"(", "time": 0,
    "channels": [{"source": "keyboard", "filter": "nearest"}]}})");
  auto rgbAfter = [&](int frames, const std::string& keys) {
    const std::string out = tmp("keys_" + std::to_string(frames) + ".png");
    const auto r =
        runVislab("--session " + session + " --frames " + std::to_string(frames) + " --time-step 0.02 --keys " + keys +
                  " --size 640x480 --screenshot-view --screenshot " + out);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto img = vislab::io::decodePng(vislab::io::readFileBytes(out), out);
    const uint8_t* p = pixel(img, img.width / 2, img.height / 2);
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  // Frames at t = 0.02, 0.04, 0.06, ...: the press at 0.05 is seen by the frame at 0.06.
  CHECK(rgbAfter(2, "0.05:32") == std::array<int, 3>{0, 0, 0});
  CHECK(rgbAfter(3, "0.05:32") == std::array<int, 3>{255, 255, 255});      // down, pressed now, toggled
  CHECK(rgbAfter(5, "0.05:32") == std::array<int, 3>{255, 0, 255});        // still down, toggled
  CHECK(rgbAfter(5, "0.05:32,0.07:32") == std::array<int, 3>{0, 0, 255});  // released at 0.07: up, still toggled
  CHECK(runVislab("--keys 1:999 --frames 1 --screenshot " + tmp("k.png")).output.find("error: --keys 1:999") !=
        std::string::npos);
}

TEST_CASE("shadertoy-check: a broken shader with its line, a NaN shader, a good one; JSON; non-zero exit") {
  const std::string dir = tmp("check");
  std::filesystem::create_directories(dir);
  writeText(dir + "/broken.glsl", "void mainImage(out vec4 c, in vec2 p) {\n  c = vec4(p, nothing, 1.0);\n}\n");
  writeText(dir + "/nan.glsl",
            "void mainImage(out vec4 c, in vec2 p) {\n  float s;\n  c = vec4(sqrt(-1.0 - p.x), 0.0, 0.0, 1.0);\n}\n");
  writeText(dir + "/good.glsl", "void mainImage(out vec4 c, in vec2 p) { c = vec4(p / iResolution.xy, 0.0, 1.0); }\n");
  const auto r = runVislab("shadertoy-check " + dir + " --frames 3 --size 64x48 --json");
  CHECK(r.code == 1);
  CHECK(r.output.find("\"" + dir + "/broken.glsl:2: error:") != std::string::npos);  // the error at its line
  const size_t nan = r.output.find("\"file\": \"" + dir + "/nan.glsl\"");
  REQUIRE(nan != std::string::npos);
  CHECK(r.output.find("\"nan_frames\": 3", nan) != std::string::npos);  // every frame of it
  // sqrt of a negative in red alone: every one of the 64 x 48 pixels, named with what it means.
  CHECK(r.output.find("NaN in the image pass (r 3072, g 0, b 0, a 0 pixels): drawn as 0", nan) != std::string::npos);
  // The WebGL difference (an uninitialised local) is named at its line, a note that does not fail the shader.
  CHECK(r.output.find(dir + "/nan.glsl:2: note: 'float s' is declared without a value", nan) != std::string::npos);
  CHECK(r.output.find("error: shadertoy-check: 2 of 3 failed") != std::string::npos);
  const auto good = runVislab("shadertoy-check " + dir + "/good.glsl --frames 2");
  CHECK(good.code == 0);
  CHECK(good.output.find("ok   " + dir + "/good.glsl: 1 pass, compiled, 0 frames with NaN/Inf") != std::string::npos);
  // A sound pass is compiled (shadertoy.com's two forms of mainSound) and its errors named at their lines.
  const std::string sounds = tmp("check_sound");
  std::filesystem::create_directories(sounds);
  const std::string image =
      R"({"type": "image", "name": "Image", "code": "void mainImage(out vec4 c, in vec2 p) { c = vec4(1); }"})";
  writeText(sounds + "/sound_ok.json",
            R"({"Shader": {"renderpass": [)" + image + R"(, {"type": "sound", "name": "Sound",
    "code": "vec2 mainSound(in int samp, float time) { return vec2(sin(6.2831 * 440.0 * time) * exp(-3.0 * time)); }"}]}})");
  writeText(sounds + "/sound_old.json",
            R"({"Shader": {"renderpass": [)" + image + R"(, {"type": "sound", "name": "Sound",
    "code": "vec2 mainSound(float time) { return vec2(sin(6.2831 * 440.0 * time)); }"}]}})");
  writeText(sounds + "/sound_bad.json",
            R"({"Shader": {"renderpass": [)" + image + R"(, {"type": "sound", "name": "Sound",
    "code": "vec2 mainSound(in int samp, float time) {\n  return vec2(nothing);\n}"}]}})");
  for (const char* name : {"sound_ok", "sound_old"}) {
    const auto ok = runVislab("shadertoy-check " + sounds + "/" + name + ".json --frames 1 --json");
    CHECK_MESSAGE(ok.code == 0, ok.output);
    CHECK(ok.output.find("\"passes\": 2") != std::string::npos);
  }
  const auto bad = runVislab("shadertoy-check " + sounds + "/sound_bad.json --frames 1 --json");
  CHECK(bad.code == 1);
  CHECK_MESSAGE(bad.output.find("sound_bad.passes/sound.glsl:2: error:") != std::string::npos, bad.output);
}

TEST_CASE(
    "gui: --ichannel0 audio:FILE (WAV, FLAC, Ogg Vorbis, MP3): the spectrum peaks at the tone's bin, row 1 is "
    "the wave") {
  // A 0.01-amplitude tone at bin 100 (2153.3 Hz at 44.1 kHz): the shader shows texel (100, 0) in red, (300, 0) in
  // green (no energy there) and the waveform's texel (0, 1) in blue (128 + 128 x, near 128 for a quiet tone). The
  // WAV is written by hand (the core's encoder, stereo); FLAC is lossless and Vorbis / MP3 keep a pure tone within a
  // few tenths of a dB (their coding noise stays under the -100 dB floor at bin 300, or just above it).
  vislab::audio::Sound tone;
  tone.rate = 44100;
  for (int i = 0; i < 44100; ++i)
    tone.samples.push_back(
        static_cast<float>(0.01 * std::sin(2.0 * 3.14159265358979 * 100.0 * 44100.0 / 2048.0 * i / 44100.0)));
  const std::string image = tmp("music.glsl"), out = tmp("music.png");
  writeText(image,
            "void mainImage(out vec4 c, in vec2 p) {\n"
            "  c = vec4(texelFetch(iChannel0, ivec2(100, 0), 0).x, texelFetch(iChannel0, ivec2(300, 0), 0).x,\n"
            "           texelFetch(iChannel0, ivec2(0, 1), 0).x, 1.0);\n}\n");
  for (const std::string ext : {".wav", ".flac", ".ogg", ".mp3"}) {
    CAPTURE(ext);
    const std::string file = tmp("tone" + ext);
    if (ext == ".wav") {
      const auto bytes = vislab::audio::encodeWav16(tone, 2);
      std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    } else {
      vislab::video::writeSound(tone, file);
    }
    const auto r = runVislab("--shadertoy " + image + " --ichannel0 audio:" + file +
                             " --frames 3 --time-step 0.1 --size 640x480 --screenshot-view --screenshot " + out);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto img = vislab::io::decodePng(vislab::io::readFileBytes(out), out);
    const uint8_t* p = pixel(img, img.width / 2, img.height / 2);
    const bool lossy = ext == ".ogg" || ext == ".mp3";
    CHECK(std::abs(int(p[0]) - 169) <= (lossy ? 4 : 2));  // -53.6 dB (by hand in tests/core/test_music_texture.cpp)
    CHECK(int(p[1]) <= (lossy ? 12 : 0));
    CHECK(std::abs(int(p[2]) - 128) <= 2);
  }
  const auto bad =
      runVislab("--shadertoy " + image + " --ichannel0 audio:" + image + " --frames 1 --screenshot " + out);
  CHECK(bad.code == 0);  // the lab keeps running; the channel is unbound and the panel says why
}

namespace {
// The image's mean RGB in the middle of strip i of 6 (left to right), row 0 at the top.
std::array<int, 3> stripColour(const vislab::io::Image& img, int i) {
  const uint8_t* p = pixel(img, (2 * i + 1) * img.width / 12, img.height / 2);
  return {p[0], p[1], p[2]};
}
// An image pass whose strip i (of 6, left to right) shows iChannel0 looked up along dirs[i].
std::string stripShader(const std::string& dirs) {
  return "void mainImage(out vec4 c, in vec2 p) {\n  vec3 d[6] = vec3[6](" + dirs +
         ");\n  int i = clamp(int(6.0 * p.x / iResolution.x), 0, 5);\n  c = texture(iChannel0, normalize(d[i]));\n}\n";
}
}  // namespace

TEST_CASE("gui: a Cube A pass draws each face with shadertoy.com's ray directions; lookups find them") {
  // Cube A writes its ray direction as a colour; the image looks it up along six directions (one nearest each of
  // +x, -x, +y, -y, +z, -z, none on an axis): each strip shows its own direction, so face and texel placement and the
  // lookup agree (the face directions themselves are held against shadertoy.com's corners in tests/core).
  const std::string cube = tmp("cubeA.glsl"), image = tmp("cubeImage.glsl"), session = tmp("cube.json");
  writeText(cube, "void mainCubemap(out vec4 c, in vec2 p, in vec3 ro, in vec3 rd) { c = vec4(0.5 + 0.5 * rd, 1); }\n");
  const std::string dirs =
      "vec3(1, 0.3, -0.2), vec3(-1, -0.4, 0.5), vec3(0.2, 1, 0.6), vec3(-0.5, -1, -0.3), vec3(0.4, -0.5, 1), "
      "vec3(-0.3, 0.2, -1)";
  writeText(image, stripShader(dirs));
  writeText(session, R"({"view": "shadertoy", "shadertoy": {"file": ")" + image + R"(", "time": 0, "cubeSize": 64,
    "channels": [{"source": "cubeA", "filter": "linear"}],
    "cubeA": {"enabled": true, "file": ")" +
                         cube + R"("}}})");
  const std::string out = tmp("cube.png");
  const auto r = runVislab("--session " + session + " --frames 2 --size 640x480 --screenshot-view --screenshot " + out);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  const auto img = vislab::io::decodePng(vislab::io::readFileBytes(out), out);
  const float d[6][3] = {{1, 0.3f, -0.2f},   {-1, -0.4f, 0.5f}, {0.2f, 1, 0.6f},
                         {-0.5f, -1, -0.3f}, {0.4f, -0.5f, 1},  {-0.3f, 0.2f, -1}};
  for (int i = 0; i < 6; ++i) {
    CAPTURE(i);
    const float len = std::sqrt(d[i][0] * d[i][0] + d[i][1] * d[i][1] + d[i][2] * d[i][2]);
    const auto rgb = stripColour(img, i);
    for (int c = 0; c < 3; ++c) CHECK(std::abs(rgb[c] - (0.5f + 0.5f * d[i][c] / len) * 255.0f) <= 3.0f);
  }
}

TEST_CASE("gui: cubemap inputs: a cross picture and shadertoy.com's six files put each face on its axis") {
  // Face f is a solid colour; the image looks up along +x, -x, +y, -y, +z, -z: strip f shows face f's colour.
  const uint8_t colours[6][3] = {{255, 0, 0}, {0, 255, 255}, {0, 255, 0}, {255, 0, 255}, {0, 0, 255}, {255, 255, 0}};
  const int n = 8, at[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};  // the horizontal cross's squares
  std::vector<uint8_t> cross(static_cast<size_t>(4 * n) * 3 * n * 4, 0);
  const std::string dir = tmp("cubemaps");
  std::filesystem::create_directories(dir);
  for (int f = 0; f < 6; ++f) {
    std::vector<uint8_t> face(static_cast<size_t>(n) * n * 4, 255);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        std::copy_n(colours[f], 3, &face[(static_cast<size_t>(y) * n + x) * 4]);
        uint8_t* q = &cross[(static_cast<size_t>(at[f][1] * n + y) * 4 * n + at[f][0] * n + x) * 4];
        std::copy_n(colours[f], 3, q);
        q[3] = 255;
      }
    vislab::io::writePng(dir + "/sky" + (f ? "_" + std::to_string(f) : std::string()) + ".png", n, n, 4, face.data());
  }
  vislab::io::writePng(dir + "/cross.png", 4 * n, 3 * n, 4, cross.data());
  const std::string image = tmp("cubeAxes.glsl");
  writeText(image, stripShader("vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0), vec3(0, 0, 1), "
                               "vec3(0, 0, -1)"));
  for (const std::string& file : {dir + "/cross.png", dir + "/sky.png"}) {
    CAPTURE(file);
    const std::string out = tmp("cubemap_input.png");
    const auto r = runVislab("--shadertoy " + image + " --ichannel0 cubemap:" + file +
                             " --frames 1 --size 640x480 --screenshot-view --screenshot " + out);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto img = vislab::io::decodePng(vislab::io::readFileBytes(out), out);
    for (int f = 0; f < 6; ++f) {
      CAPTURE(f);
      CHECK(stripColour(img, f) == std::array<int, 3>{colours[f][0], colours[f][1], colours[f][2]});
    }
  }
}

TEST_CASE("gui: --record out.mp4 and out.webm: H.264 / VP9 with one frame per frame at the fixed time step") {
  const std::string mp4 = tmp("rec.mp4"), webm = tmp("rec.webm");
  std::filesystem::remove(mp4);
  auto r = runVislab("--frames 30 --time-step 0.02 --size 640x480 --record " + mp4);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  CHECK(r.output.find("recorded 30 frames to " + mp4) != std::string::npos);
  CHECK(!std::filesystem::exists(mp4 + ".part"));
  const auto v = vislab::video::probeVideo(mp4);  // read back with libavformat
  CHECK(v.codec == "h264");
  CHECK(v.frames == 30);
  CHECK(v.width == 640);
  CHECK(v.height == 480);
  CHECK(v.seconds == doctest::Approx(0.6).epsilon(0.05));                       // 30 frames at 50 per second
  r = runVislab("--frames 6 --time-step 0.1 --size 320x241 --record " + webm);  // an odd height: made even
  REQUIRE_MESSAGE(r.code == 0, r.output);
  const auto w = vislab::video::probeVideo(webm);
  CHECK(w.codec == "vp9");
  CHECK(w.frames == 6);
  CHECK(w.height == 240);
  CHECK(w.seconds == doctest::Approx(0.6).epsilon(0.05));
  CHECK(v.audioCodec.empty());  // no music plays: no sound track
}

TEST_CASE("gui: --ichannel0 video:FILE shows the video's frame at the ShaderToy time, looping") {
  // Ten solid frames at 10 per second, frame i of red 30 + 20 i (written with the lab's own H.264 writer): at t =
  // 0.45 s the frame 4 (red 110) shows; at 1.25 s the video has looped to frame 2 (red 70).
  const std::string clip = tmp("clip.mp4"), image = tmp("video.glsl");
  {
    vislab::video::VideoWriter w(clip, 64, 48, 10);
    for (int i = 0; i < 10; ++i) {
      std::vector<uint8_t> px(64 * 48 * 4, 0);
      for (size_t k = 0; k < px.size(); k += 4) px[k] = static_cast<uint8_t>(30 + 20 * i), px[k + 3] = 255;
      w.addFrame(px.data(), false);
    }
    w.finish();
  }
  writeText(image, "void mainImage(out vec4 c, in vec2 p) { c = texture(iChannel0, vec2(0.5)); }\n");
  auto redAfter = [&](int frames) {
    const std::string out = tmp("video_" + std::to_string(frames) + ".png");
    const auto r =
        runVislab("--shadertoy " + image + " --ichannel0 video:" + clip + " --frames " + std::to_string(frames) +
                  " --time-step 0.05 --size 320x240 --screenshot-view --screenshot " + out);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto img = vislab::io::decodePng(vislab::io::readFileBytes(out), out);
    return int(pixel(img, img.width / 2, img.height / 2)[0]);
  };
  CHECK(std::abs(redAfter(9) - 110) <= 4);
  CHECK(std::abs(redAfter(25) - 70) <= 4);
  CHECK(std::abs(redAfter(2) - 50) <= 4);  // t = 0.1: frame 1
}

TEST_CASE("gui: the music plays on the sound device, on the ShaderToy clock, and not while paused") {
  // ALSA's null device takes the samples as a sound card would. 60 frames at 50 a second play the sound from the first
  // frame's clock (0.02 s) to the last (1.2 s), plus the player's 0.1 s lead: 1.28 s of samples.
  vislab::audio::Sound tone;
  tone.rate = 44100;
  tone.samples.assign(44100, 0.25f);
  const std::string wav = tmp("play_tone.wav"), image = tmp("play.glsl"), paused = tmp("play_paused.json");
  vislab::video::writeSound(tone, wav);
  writeText(image,
            "void mainImage(out vec4 c, in vec2 p) { c = vec4(texelFetch(iChannel0, ivec2(10, 0), 0).xxx, 1); }\n");
  writeText(paused, R"({"view": "shadertoy", "shadertoy": {"file": ")" + image + R"(", "paused": true, "time": 0.5,
    "channels": [{"source": "audio", "file": ")" +
                        wav + R"("}]}})");
  setenv("VISLAB_AUDIO_DEVICE", "null", 1);
  const auto r = runVislab("--shadertoy " + image + " --ichannel0 audio:" + wav + " --frames 60 --time-step 0.02");
  const auto p = runVislab("--session " + paused + " --frames 30 --time-step 0.02");
  setenv("VISLAB_AUDIO_DEVICE", "no-such-device", 1);
  const auto none = runVislab("--shadertoy " + image + " --ichannel0 audio:" + wav + " --frames 5");
  unsetenv("VISLAB_AUDIO_DEVICE");
  REQUIRE_MESSAGE(r.code == 0, r.output);
  const size_t at = r.output.find("sound: played ");
  REQUIRE_MESSAGE(at != std::string::npos, r.output);
  const long long played = std::stoll(r.output.substr(at + 14));
  CHECK(played >= std::llround(1.18 * 44100));
  CHECK(played <= std::llround(1.33 * 44100));
  CHECK(p.output.find("sound: played 0 samples on null") != std::string::npos);  // paused: silence
  CHECK(none.code == 0);  // no such device: the lab goes on silent and says so
  CHECK(none.output.find("cannot open the sound device 'no-such-device'") != std::string::npos);
  CHECK(runVislab("--shadertoy " + image + " --ichannel0 audio:" + wav + " --frames 5").output.find("sound:") ==
        std::string::npos);  // offline runs without a named device stay silent
}

TEST_CASE("gui: --record with ShaderToy music: the video has the sound track (AAC in MP4, Vorbis in WebM), in time") {
  // A 0.3-amplitude 441 Hz tone; 30 frames at 50 per second: 0.6 s of picture and of sound, whose RMS is 0.3 / sqrt 2.
  vislab::audio::Sound tone;
  tone.rate = 44100;
  for (int i = 0; i < 44100; ++i)
    tone.samples.push_back(static_cast<float>(0.3 * std::sin(2.0 * M_PI * 441.0 * i / 44100.0)));
  const std::string wav = tmp("rec_tone.wav"), image = tmp("rec_music.glsl");
  vislab::video::writeSound(tone, wav);
  writeText(image,
            "void mainImage(out vec4 c, in vec2 p) { c = vec4(texelFetch(iChannel0, ivec2(10, 0), 0).xxx, 1); }\n");
  for (const std::string ext : {".mp4", ".webm"}) {
    CAPTURE(ext);
    const std::string out = tmp("rec_music" + ext);
    const auto r = runVislab("--shadertoy " + image + " --ichannel0 audio:" + wav +
                             " --frames 30 --time-step 0.02 --size 320x240 --record " + out);
    REQUIRE_MESSAGE(r.code == 0, r.output);
    const auto v = vislab::video::probeVideo(out);
    CHECK(v.frames == 30);
    CHECK(v.audioCodec == (ext == ".mp4" ? "aac" : "vorbis"));
    CHECK(v.audioRate == 44100);
    CHECK(std::abs(v.audioSeconds - 0.6) < 0.06);      // the codec's last block and priming at most
    const auto heard = vislab::video::readSound(out);  // the track decoded again with FFmpeg
    double sum = 0;
    for (size_t i = 4096; i + 4096 < heard.samples.size(); ++i) sum += heard.samples[i] * heard.samples[i];
    CHECK(std::sqrt(sum / (heard.samples.size() - 8192)) == doctest::Approx(0.3 / std::sqrt(2.0)).epsilon(0.1));
  }
}

TEST_CASE("gui: a ShaderToy shader that does not compile at start: the window still draws, the error at its line") {
  const std::string broken = tmp("broken.glsl");
  writeText(broken,
            "void mainImage(out vec4 c, in vec2 p) {\n  vec2 uv = p / iResolution.xy;\n  c = vec4(uv, undefinedThing, "
            "1.0);\n}\n");
  const std::string out = tmp("broken.png");
  const auto r = runVislab("--shadertoy " + broken + " --frames 3 --size 1280x720 --screenshot " + out);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  CHECK(r.output.find("broken.glsl:3:") != std::string::npos);  // the log names the shader's own line 3
  const auto img = vislab::io::decodePng(vislab::io::readFileBytes(out), out);
  CHECK(spread(img, 0, 30, 370, 700) > 10.0);  // the panel column is drawn (not a black window)
  // The editor opened at the error shows the message in red somewhere in the panel column.
  size_t red = 0;
  for (int y = 30; y < 720; ++y)
    for (int x = 0; x < 370; ++x) {
      const uint8_t* p = pixel(img, x, y);
      red += p[0] > 200 && p[1] < 140 && p[2] < 140;
    }
  CHECK(red > 50u);
}

TEST_CASE("gui: --trace-pixel opens the Ray panel with the recorded ray; a bad pixel is refused") {
  const std::string session = tmp("ray_gui.json");
  std::ofstream(session) << R"({"view": "volume", "raycaster": {"volume": "builtin:ct-phantom:48", "jitter": false}})";
  const auto traced = shot("--session " + session + " --frames 3 --trace-pixel 400,300", "ray_traced.png");
  const auto plain = shot("--session " + session + " --frames 3", "ray_plain.png");
  // The panel column shows the plot (a dark box with curves) where the plain run shows closed headers.
  CHECK(spread(traced, 10, 380, 360, 560) > 10.0);
  size_t differing = 0;
  for (int y = 330; y < 700; ++y)
    for (int x = 0; x < 370; ++x)
      differing +=
          traced.rgba[(static_cast<size_t>(y) * 1280 + x) * 4] != plain.rgba[(static_cast<size_t>(y) * 1280 + x) * 4];
  CHECK(differing > 20000u);
  const auto bad = runVislab("--session " + session + " --frames 1 --trace-pixel 3");
  CHECK(bad.code == 1);
  CHECK(bad.output.find("error: --trace-pixel 3: expected X,Y") != std::string::npos);
}

TEST_CASE("gui: --probe-pixel probes that view pixel as the cursor would, marked in the view; a bad pixel is refused") {
  const std::string session = tmp("probe_gui.json");
  std::ofstream(session) << R"({"view": "volume", "raycaster": {"volume": "builtin:ct-phantom:48", "mode": "slicer",
    "surface": true, "surfaceValue": 1000, "jitter": false}})";
  const auto probed = shot("--session " + session + " --frames 3 --probe-pixel 450,330", "probed.png");
  const auto plain = shot("--session " + session + " --frames 3", "unprobed.png");
  // The cyan crosshair (arms from 3 to 9 pixels out of its centre) in the view, which the plain run lacks.
  auto cyanBox = [](const vislab::io::Image& img, glm::ivec2& lo, glm::ivec2& hi) {
    size_t n = 0;
    lo = glm::ivec2(1 << 20), hi = glm::ivec2(-1);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const uint8_t* p = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
        if (p[0] < 80 && p[1] > 140 && p[2] > 140 && std::abs(p[1] - p[2]) < 30)
          ++n, lo = glm::min(lo, glm::ivec2(x, y)), hi = glm::max(hi, glm::ivec2(x, y));
      }
    return n;
  };
  glm::ivec2 lo, hi;
  CHECK(cyanBox(plain, lo, hi) == 0u);
  CHECK(cyanBox(probed, lo, hi) >= 20u);
  CHECK(hi.x - lo.x <= 20);
  CHECK(hi.y - lo.y <= 20);
  CHECK(lo.x > 450);  // right of the panel column, 450 pixels into the view
  const auto bad = runVislab("--session " + session + " --frames 1 --probe-pixel 3,x");
  CHECK(bad.code == 1);
  CHECK(bad.output.find("error: --probe-pixel 3,x: expected X,Y") != std::string::npos);
}

TEST_CASE("gui: the pass inspector marks exactly the pixels a shader makes NaN, Inf, negative or above 1") {
  const std::string shader = tmp("invalid.glsl"), session = tmp("invalid.json"), out = tmp("invalid.png");
  writeText(shader, R"(void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  float x = fragCoord.x;
  fragColor = vec4(0.25, 0.5, 0.75, 1.0);
  if (x < 10.0) fragColor.r = uintBitsToFloat(0x7fc00000u);       // NaN
  else if (x < 20.0) fragColor.g = uintBitsToFloat(0x7f800000u);  // +Inf
  else if (x < 30.0) fragColor.b = -0.5;
  else if (x < 40.0) fragColor.r = 2.0;
}
)");
  writeText(session, R"({"view": "shadertoy", "shadertoy": {"file": ")" + shader + R"(", "markInvalid": true}})");
  const auto r = runVislab("--session " + session + " --frames 2 --size 640x400 --screenshot-view --screenshot " + out);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  const auto img = vislab::io::decodePng(vislab::io::readFileBytes(out), out);
  REQUIRE(img.width > 60);
  size_t wrong = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = pixel(img, x, y);
      const int expected[5][3] = {{255, 0, 255}, {255, 255, 0}, {0, 255, 255}, {255, 128, 0}, {64, 128, 191}};
      const int* e = expected[std::min(x / 10, 4)];
      wrong += std::abs(p[0] - e[0]) > 1 || std::abs(p[1] - e[1]) > 1 || std::abs(p[2] - e[2]) > 1;
    }
  CHECK(wrong == 0u);
}

TEST_CASE("gui: the Vector field and Streamlines panels draw glyphs and streamlines over the 2D view") {
  const std::string with = tmp("vectors_on.json"), without = tmp("vectors_off.json");
  writeText(with, R"({"view": "field2d", "vectors": {"glyphs": true, "streamlines": true, "seedsX": 6, "seedsY": 6}})");
  writeText(without, R"({"view": "field2d"})");
  const auto on = shot("--session " + with + " --frames 60", "vectors_on.png");
  const auto off = shot("--session " + without + " --frames 60", "vectors_off.png");
  const size_t viewArea = static_cast<size_t>(1280 - 390) * (720 - 30);
  CHECK(viewPixelsDiffering(on, off) > viewArea / 50);  // lines and arrows over the same simulation
}

TEST_CASE("gui: streamlines lie on the height plot too, lifted onto its surface") {
  const std::string with = tmp("hp_lines_on.json"), without = tmp("hp_lines_off.json");
  writeText(with, R"({"view": "heightplot", "vectors": {"streamlines": true, "seeding": "even", "separation": 3}})");
  writeText(without, R"({"view": "heightplot"})");
  const auto on = shot("--session " + with + " --frames 60", "hp_lines_on.png");
  const auto off = shot("--session " + without + " --frames 60", "hp_lines_off.png");
  const size_t viewArea = static_cast<size_t>(1280 - 390) * (720 - 30);
  CHECK(viewPixelsDiffering(on, off) > viewArea / 100);  // white lines over the same surface
}

TEST_CASE("gui: glyphs and streaklines lie on the height plot too, each on its own") {
  const std::string glyphs = tmp("hp_glyphs.json"), streaks = tmp("hp_streaks.json"), without = tmp("hp_plain.json");
  writeText(glyphs, R"({"view": "heightplot",
                          "vectors": {"glyphs": true, "glyphsX": 16, "glyphsY": 16, "glyphLength": "fixed"}})");
  writeText(streaks, R"({"view": "heightplot", "vectors": {"particles": "streaklines", "seedsX": 6, "seedsY": 6}})");
  writeText(without, R"({"view": "heightplot"})");
  const auto g = shot("--session " + glyphs + " --frames 60", "hp_glyphs.png");
  const auto s = shot("--session " + streaks + " --frames 60", "hp_streaks.png");
  const auto off = shot("--session " + without + " --frames 60", "hp_plain.png");
  const size_t viewArea = static_cast<size_t>(1280 - 390) * (720 - 30);
  CHECK(viewPixelsDiffering(g, off) > viewArea / 400);   // 256 arrows of one length
  CHECK(viewPixelsDiffering(s, off) > viewArea / 1000);  // 36 streaks
  CHECK(viewPixelsDiffering(g, s) > viewArea / 400);
}

TEST_CASE("gui: the LIC panel shades the 2D view with the velocity's LIC, and strength 0 leaves it as it was") {
  const std::string with = tmp("lic_on.json"), zero = tmp("lic_zero.json"), without = tmp("lic_off.json");
  writeText(with, R"({"view": "field2d", "simulation": {"field": "velocity"}, "vectors": {"lic": true}})");
  writeText(zero, R"({"view": "field2d", "simulation": {"field": "velocity"},
                      "vectors": {"lic": true, "licStrength": 0}})");
  writeText(without, R"({"view": "field2d", "simulation": {"field": "velocity"}})");
  const auto on = shot("--session " + with + " --frames 60", "lic_on.png");
  const auto none = shot("--session " + zero + " --frames 60", "lic_zero.png");
  const auto off = shot("--session " + without + " --frames 60", "lic_off.png");
  const size_t viewArea = static_cast<size_t>(1280 - 390) * (720 - 30);
  CHECK(viewPixelsDiffering(on, off) > viewArea / 4);  // streaks over the whole field
  CHECK(viewPixelsDiffering(none, off) == 0u);
}

TEST_CASE("gui: pathlines and streaklines move over the 2D view with the simulation") {
  const std::string paths = tmp("paths.json"), streaks = tmp("streaks.json"), without = tmp("no_paths.json");
  writeText(paths, R"({"view": "field2d", "vectors": {"particles": "pathlines", "seedsX": 12, "seedsY": 12}})");
  writeText(streaks, R"({"view": "field2d", "vectors": {"particles": "streaklines", "seedsX": 6, "seedsY": 6}})");
  writeText(without, R"({"view": "field2d"})");
  const auto p = shot("--session " + paths + " --frames 90", "paths.png");
  const auto s = shot("--session " + streaks + " --frames 90", "streaks.png");
  const auto off = shot("--session " + without + " --frames 90", "no_paths.png");
  const size_t viewArea = static_cast<size_t>(1280 - 390) * (720 - 30);
  CHECK(viewPixelsDiffering(p, off) > viewArea / 400);  // 144 dots and their trails
  CHECK(viewPixelsDiffering(s, off) > viewArea / 400);
  CHECK(viewPixelsDiffering(p, s) > viewArea / 400);
}

TEST_CASE("gui: the session is saved while the lab runs: a kill -9 leaves the last session whole") {
  namespace fs = std::filesystem;
  const fs::path home = tmp("autosave_home");
  fs::remove_all(home);
  fs::create_directories(home);
  const fs::path saved = home / ".config" / "vislab" / "last-session.json";
  // The lab as a user starts it (no --frames, no --session: it keeps a last session), with its own HOME.
  const std::string cmd = "HOME=" + home.string() +
                          " ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 exec " VISLAB_BINARY
                          " --volume builtin:shepp-logan:16 --size 640x400 > /dev/null 2>&1";
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Written within seconds of the start (the period is 2 s of the lab's time); then the lab is killed outright.
  bool written = false;
  for (int i = 0; i < 1200 && !written; ++i) {
    std::error_code ec;
    written = fs::exists(saved, ec) && fs::file_size(saved, ec) > 0;
    if (!written) usleep(100000);
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(written);
  const auto bytes = vislab::io::readFileBytes(saved.string());
  const std::string text(bytes.begin(), bytes.end());
  CHECK(text.find("builtin:shepp-logan:16") != std::string::npos);  // what this sitting opened
  CHECK(text.find("\"view\": \"volume\"") != std::string::npos);
}

TEST_CASE("gui: shadertoy.com volume inputs are sampler3D channels: a .bin from the media folder, a stand-in without") {
  // A 2 x 1 x 1 RGBA volume by hand: red at x = 0, green at x = 1 (the site's header: sizes, 4 channels, 8-bit).
  const std::string media = tmp("volume_media");
  std::filesystem::create_directories(media);
  const std::vector<uint8_t> bin = {'B', 'I', 'N', 0, 2, 0, 0,   0, 1, 0,   0, 0,   1, 0,
                                    0,   0,   4,   0, 0, 0, 255, 0, 0, 255, 0, 255, 0, 255};
  std::ofstream(media + "/27012b4e.bin", std::ios::binary).write(reinterpret_cast<const char*>(bin.data()), 28);
  // The left half of the picture samples texel 0, the right half texel 1 (nearest).
  const std::string image =
      "void mainImage(out vec4 c, in vec2 p) {\n"
      "  c = texture(iChannel0, vec3(p.x < iResolution.x * 0.5 ? 0.25 : 0.75, 0.5, 0.5));\n}\n";
  const std::string json = tmp("volume_export.json");
  std::string code;
  for (char ch : image) code += ch == '\n' ? std::string("\\n") : std::string(1, ch);
  writeText(json, R"({"Shader": {"info": {"id": "vol123", "name": "Volume"}, "renderpass": [
    {"inputs": [{"id": "4sfGRr", "src": "/media/a/27012b4e.bin", "ctype": "volume", "channel": 0,
                 "sampler": {"filter": "nearest", "wrap": "clamp", "vflip": "true"}}],
     "outputs": [{"id": "4dfGRr", "channel": 0}], "code": ")" +
                      code + R"(", "name": "Image", "type": "image"}]}})");
  const std::string out = tmp("volume_channel.png");
  auto r = runVislab("--shadertoy " + json + " --media " + media +
                     " --frames 2 --size 320x240 --screenshot-view --screenshot " + out);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  auto img = vislab::io::decodePng(vislab::io::readFileBytes(out), out);
  const uint8_t* left = pixel(img, img.width / 4, img.height / 2);
  const uint8_t* right = pixel(img, 3 * img.width / 4, img.height / 2);
  CHECK(left[0] > 250);
  CHECK(left[1] < 5);
  CHECK(right[0] < 5);
  CHECK(right[1] > 250);
  // Without the file: a note, and a noise volume stands in (the shader compiles and runs).
  const auto check = runVislab("shadertoy-check " + json + " --media " + tmp("no_media") + " --frames 2 --json");
  CHECK_MESSAGE(check.code == 0, check.output);
  CHECK(check.output.find("a 32^3 RGBA noise volume stands in") != std::string::npos);
  // --ichannel0 volume:FILE.bin binds the same texture to a plain shader.
  const std::string plain = tmp("volume_plain.glsl");
  writeText(plain, image);
  r = runVislab("--shadertoy " + plain + " --ichannel0 volume:" + media + "/27012b4e.bin" +
                " --frames 2 --size 320x240 --screenshot-view --screenshot " + out);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  img = vislab::io::decodePng(vislab::io::readFileBytes(out), out);
  CHECK(pixel(img, 3 * img.width / 4, img.height / 2)[1] > 250);
}

TEST_CASE("gui: playing keyframes, the view shows what a still session of the settings at that time shows") {
  // A step track: the camera holds 30 degrees until 0.2 s, then 150; at the fixed 1/60 s a frame, frame 40 is past it.
  const std::string keyed = tmp("keyed.json"), still = tmp("keyed_still.json");
  std::ofstream(keyed) << R"({"view": "volume", "raycaster": {"volume": "builtin:ct-phantom:48", "jitter": false},
    "animation": {"playing": true, "loop": false, "tracks": [{"key": "raycaster.azimuth", "interp": "step",
    "keys": [{"t": 0, "value": 30}, {"t": 0.2, "value": 150}]}]}})";
  std::ofstream(still) << R"({"view": "volume", "raycaster": {"volume": "builtin:ct-phantom:48", "jitter": false,
    "azimuth": 150}})";
  const auto a = shot("--session " + keyed + " --frames 40", "gui_keyed.png");
  const auto b = shot("--session " + still + " --frames 40", "gui_keyed_still.png");
  const auto first = shot("--session " + keyed + " --frames 3", "gui_keyed_first.png");
  auto viewDifference = [](const vislab::io::Image& x, const vislab::io::Image& y) {
    int worst = 0;
    for (int row = 40; row < 710; ++row)
      for (int col = 400; col < 1270; ++col)
        for (int c = 0; c < 3; ++c) {
          const size_t i = (static_cast<size_t>(row) * x.width + col) * 4 + c;
          worst = std::max(worst, std::abs(x.rgba[i] - y.rgba[i]));
        }
    return worst;
  };
  CHECK(viewDifference(a, b) <= 1);
  CHECK(viewDifference(first, b) > 20);  // at frame 3 the camera was still at 30 degrees
}
