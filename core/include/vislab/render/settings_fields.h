#pragma once
// The one declaration of every RenderSettings field: session key, command-line flag, label, help, range, and
// who reads it. Sessions, `vislab render`'s options, the panels, the render key, the "same picture as" command
// and the packets' eligibility are derived from this table (README's Extending tells how to add a setting).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vislab/render/settings.h"
#include "vislab/util/fields.h"

namespace vislab::render {

using RenderField = fields::Field<RenderSettings>;

// Every RenderSettings field, in the order panels and commands list them.
std::span<const RenderField> renderFields();
// The row named `name` (a RenderSettings member's name); throws vislab::Error when there is none.
const RenderField& renderField(std::string_view name);

// True when every field that the ray packets do not implement (no fields::kPacketSafe) keeps its default:
// the allow-list half of the packets' eligibility (the mode, interpolation and scene conditions are the other).
bool packetsAllowSettings(const RenderSettings& s);

// The command-line arguments ("--mode mip --step 0.5 ...") for every field with a flag whose value differs
// from `base` (the command's defaults: RenderSettings{}), in table order.
std::vector<std::string> renderArguments(const RenderSettings& s, const RenderSettings& base = RenderSettings{});

}  // namespace vislab::render
