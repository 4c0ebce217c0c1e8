#pragma once
// A shadertoy.com export (JSON) as the lab's passes: the ShaderToy view then runs it like its own files.
#include <string>
#include <vector>

#include "settings/state.h"

namespace vislab::app {

struct ShadertoyImport {
  ShadertoySettings settings;      // file = the image pass, buffers A..D, every pass's channels
  std::vector<std::string> notes;  // what could not be bound or run, one line each ("pass Image: iChannel1: ...")
  std::string folder;              // where the passes were written
};

// Imports shader `index` of the export at jsonPath: each pass's code, with the Common pass before it, is written to
// <json without extension>.passes/<pass>.glsl (hot reload then works on those files); buffer inputs bind Buffer
// A..D, texture inputs the file of that name in mediaDir (default: a media/ folder next to the JSON, then the JSON's
// own folder) or a checkerboard where it is missing; samplers give filter, wrap and vflip. A cubemap pass becomes Cube
// A, cubemap inputs read it (id 4dX3Rr) or a cube from the media folder; keyboard and music inputs bind the keyboard
// and a sound file. Video and webcam inputs stay unbound, with a note; a sound pass is not played (a note). `base`
// gives the rest of the settings (time, uniforms). vislab::Error for a file that is not an export.
ShadertoyImport importShadertoy(const std::string& jsonPath, const std::string& mediaDir = "", int index = 0,
                                const ShadertoySettings& base = {});

}  // namespace vislab::app

namespace vislab::app {

// --ichannelN KIND[:PATH] on the image pass's channel k: texture:IMG (PNG, JPEG), volume:FILE (also the volume the
// lab loads), keyboard, colormap, field, buffer-a..buffer-d:FILE.glsl (that buffer's mainImage, enabled; it reads its
// own previous frame on iChannel0 unless it binds something there), audio:FILE, cubemap:PATH (a cross picture, six
// files or a folder of them), cube-a:FILE.glsl (a mainCubemap pass). vislab::Error("--ichannelN SPEC", why) otherwise.
void applyChannelOption(int k, const std::string& spec, ShadertoySettings& s, RaycasterSettings& r);

}  // namespace vislab::app
