#pragma once
// A shadertoy.com export as the site writes it (Common, two buffers, an image pass reading a buffer, two media
// textures and the keyboard, a sound pass): the parser's tests (tests/core) and the import's (tests/model).

namespace vislab::test {

inline constexpr const char* kExport =
    R"({"Shader": {"info": {"id": "x1", "name": "Two buffers", "username": "me"}, "renderpass": [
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

}  // namespace vislab::test
