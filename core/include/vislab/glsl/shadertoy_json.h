#pragma once
// The JSON that shadertoy.com exports ({"Shader": {"info": ..., "renderpass": [...]}}, one shader or a list).
#include <string>
#include <vector>

namespace vislab::glsl {

// One input of a pass: what its iChannel reads.
struct ShadertoyInput {
  int channel = 0;                // 0..3
  std::string ctype;              // texture, buffer, keyboard, cubemap, music, musicstream, mic, volume, video, webcam
  std::string src;                // "/media/a/<hash>.png", "/media/previz/buffer00.png", ...
  std::string id;                 // the producing pass's output id (buffers)
  std::string filter = "mipmap";  // nearest | linear | mipmap
  std::string wrap = "repeat";    // clamp | repeat
  bool vflip = true;
  bool srgb = false;
};

// One render pass: image, buffer (A..D), common, cubemap or sound.
struct ShadertoyPass {
  std::string type;  // image | buffer | common | cubemap | sound
  std::string name;  // "Image", "Buffer A", "Common", "Cube A", "Sound"
  std::string code;
  std::vector<ShadertoyInput> inputs;
  std::string outputId;  // the id other passes' inputs name
  int buffer = -1;       // buffer passes: 0..3 for Buffer A..D (from the name, else the output id)
};

struct ShadertoyShader {
  std::string id, name, author, description;
  std::vector<ShadertoyPass> passes;
  const ShadertoyPass* pass(const std::string& type) const;  // the first pass of a type, or null
};

// Every shader of the text: {"Shader": ...}, a list of those, or the API's {"Results": [...]}. vislab::Error
// (name, why) for text that is not such an export (no renderpass, a pass without code, no image pass).
std::vector<ShadertoyShader> parseShadertoyJson(const std::string& text, const std::string& name);
// Which buffer (0..3) an input or output names: ShaderToy's fixed ids of Buffer A..D ("4dXGR8", "XsXGR8",
// "4sXGR8", "XdfGR8"), or the preview image buffer00..03.png; -1 for none.
int shadertoyBufferIndex(const std::string& id, const std::string& src);

}  // namespace vislab::glsl
