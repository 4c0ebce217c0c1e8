#include "settings/shadertoy_fields.h"

#include <vector>

namespace vislab::app {

using fields::field;

const fields::EnumNames& shownPassNames() {
  static constexpr const char* kNames[] = {"image", "bufferA", "bufferB", "bufferC", "bufferD"};
  static constexpr const char* kLabels[] = {"Image", "Buffer A", "Buffer B", "Buffer C", "Buffer D"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}

std::span<const fields::Field<ShadertoySettings>> shadertoyFields() {
  using S = ShadertoySettings;
  static const std::vector<fields::Field<S>> t = {
      field<&S::paused>({"paused", nullptr, -1, nullptr, "paused", "iTime stands still."}, 0, 1, 0),
      field<&S::time>({"time", nullptr, -1, nullptr, "iTime", "Seconds since the start (or the last reset)."}, 0, 1e6,
                      0),
      field<&S::cubeSize>({"cubeSize", nullptr, -1, nullptr, "face size",
                           "Cube A's faces, n x n texels (shadertoy.com's 1024). Under software OpenGL the six "
                           "1024 x 1024 faces cost as much as a large picture: a smaller face draws faster."},
                          16, 2048, 0),
      field<&S::shownPass>({"shownPass", nullptr, -1, nullptr, "show",
                            "The view shows this pass's float target (a Buffer's latest output) instead of the "
                            "image."},
                           0, 0, 0, &shownPassNames()),
      field<&S::markInvalid>({"markInvalid", nullptr, -1, nullptr, "mark NaN / Inf / out of range",
                              "Magenta: NaN, yellow: Inf, cyan: below 0, orange: above 1 (in r, g or b) in the "
                              "shown pass."},
                             0, 1, 0),
  };
  return t;
}

std::span<const fields::Field<BufferPass>> passFields() {
  using S = BufferPass;
  static const std::vector<fields::Field<S>> t = {
      field<&S::enabled>({"enabled", nullptr, -1, nullptr, "on", "Draw this pass every frame, before the image."}, 0, 1,
                         0),
  };
  return t;
}

namespace {
const fields::EnumNames& wrapNames() {
  static constexpr const char* kNames[] = {"clamp", "repeat"};
  static const fields::EnumNames names{kNames, {}};
  return names;
}
}  // namespace

std::span<const fields::Field<ChannelSettings>> channelFields() {
  using S = ChannelSettings;
  static const std::vector<fields::Field<S>> t = {
      field<&S::source>({"source", nullptr, -1, nullptr, "source", "What this iChannel reads."}, 0, 0, 0,
                        &channelSourceNames()),
      field<&S::filter>({"filter", nullptr, -1, nullptr, "filter", "Nearest, linear, or mipmapped (shadertoy.com's)."},
                        0, 0, 0, &channelFilterNames()),
      field<&S::repeat>({"repeat", "wrap", -1, nullptr, "wrap", "Outside 0..1: clamp to the edge or repeat."}, 0, 0, 0,
                        &wrapNames()),
      field<&S::vflip>({"vflip", nullptr, -1, nullptr, "vflip", "Row 0 at the bottom (shadertoy.com's default)."}, 0, 1,
                       0),
  };
  return t;
}

}  // namespace vislab::app
