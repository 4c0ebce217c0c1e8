#pragma once
#include <map>
#include <string>
#include <vector>

namespace vislab::glsl {

// What widget an annotated uniform or define becomes.
enum class AnnotationKind { Range, Choice, Direction, Color, Toggle, Setting };

// One annotation found in a shader:
//   uniform float stepSize; // @range 0.001 0.1 = 0.01      -> a slider (min, max, default)
//   uniform int technique;  // @choice Accumulation MIP Average -> a combo box
//   uniform vec3 lightDir;  // @direction                     -> a direction widget
//   uniform vec4 material;  // @color  (or @range)            -> a colour picker
//   #define CENTRAL // @toggle                                -> a checkbox (the program is rebuilt)
//   uniform int technique; // @setting mode composite mip average -> the index of the render setting's value
//                                                                   in the list (the Compositing panel)
//   uniform float k; // @setting ambient                      -> the render setting's value
//   #define LIGHTING // @setting shading phong gooch          -> defined while the setting is one of those
//                                                                (a bool setting: while it is on)
struct Annotation {
  AnnotationKind kind = AnnotationKind::Range;
  std::string type;                  // float, int, vec2, vec3, vec4, or "define"
  std::string name;                  // uniform or macro name
  float min = 0.0f, max = 1.0f;      // @range bounds
  std::vector<float> defaults;       // @range "= d" (or one per component), @direction/@color defaults
  std::vector<std::string> choices;  // @choice labels, index = value; @setting values
  std::string setting;               // @setting: the render setting's row (render::renderFields())
  int line = 0;                      // 1-based line in the text given
};

// All annotations of a shader's text, in order; lines with a malformed annotation are skipped and
// reported in `problems` ("line N: why").
std::vector<Annotation> parseAnnotations(const std::string& text, std::vector<std::string>* problems = nullptr);

// Rewrites the text so that `#define NAME ... // @toggle` (or `@setting`) lines whose toggle is false are
// commented out (line count unchanged, so the line map stays valid).
std::string applyToggles(const std::string& text, const std::map<std::string, bool>& toggles);

// What a shader says its iChannels should read, from lines "// @iChannelN SOURCE" (N in 0..3; SOURCE one of
// image, colormap, field, volume, bufferA..bufferD, keyboard, cubeA): channel -> source name. The lab binds a channel
// so when a session leaves it unbound; "volume" makes the channel a sampler3D, "cubeA" a samplerCube.
std::map<int, std::string> parseChannelHints(const std::string& text);

}  // namespace vislab::glsl
