#pragma once
// ShaderToy uniforms and defines bound to render settings (`// @setting ROW [VALUE ...]`, glsl/annotations.h):
// the Compositing and Lighting panels move the course's ShaderToy shaders as they move the ray casters.
#include <map>
#include <string>
#include <vector>

#include "vislab/glsl/annotations.h"
#include "vislab/render/settings.h"

namespace vislab::app {

// The uniform's value for a @setting annotation: with a list of values, the index of the row's value in it
// (0 when it is not listed); without, the row's value itself (bools and enums as 0/1 and their index). A
// session key whose elements are rows ("material", "gooch") gives its first four elements in order. Empty when
// neither exists.
std::vector<float> settingUniform(const glsl::Annotation& a, const render::RenderSettings& r);
// Whether a @setting define is defined: the row's value is one of the listed ones (a bool row: it is on).
bool settingDefined(const glsl::Annotation& a, const render::RenderSettings& r);
// The toggles to build a shader with: the session's @toggle choices and every @setting define's state.
std::map<std::string, bool> shaderToggles(const std::vector<glsl::Annotation>& annotations,
                                          const std::map<std::string, bool>& chosen, const render::RenderSettings& r);

}  // namespace vislab::app
