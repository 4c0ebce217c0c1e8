#pragma once
// The ShaderToy view's settings declared once: the pass inspector, Cube A's face size, each pass's switch and
// each iChannel's sampler (what sessions store and the ShaderToy panel draws). Paths, the uniforms' values and
// the @toggle defines are written out in session.cpp (they are text or keyed by the shader's own names).
#include <span>

#include "settings/state.h"
#include "vislab/util/fields.h"

namespace vislab::app {

const fields::EnumNames& shownPassNames();  // "image", "bufferA" .. "bufferD"

std::span<const fields::Field<ShadertoySettings>> shadertoyFields();  // "shadertoy"
std::span<const fields::Field<BufferPass>> passFields();              // "shadertoy.buffers[i]", "shadertoy.cubeA"
std::span<const fields::Field<ChannelSettings>> channelFields();      // "...channels[k]"

}  // namespace vislab::app
