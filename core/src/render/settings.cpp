#include "vislab/render/settings.h"

#include "vislab/util/error.h"

namespace vislab::render {

namespace {
const char* kModes[] = {"slicer", "mip", "average", "iso", "composite", "tf2d", "mida"};
const char* kShadings[] = {"none", "phong", "gooch"};
}  // namespace

const char* modeName(Mode m) { return kModes[static_cast<int>(m)]; }

Mode modeFromName(const std::string& s) {
  for (int i = 0; i < 7; ++i)
    if (s == kModes[i]) return static_cast<Mode>(i);
  throw Error("--mode " + s, "choose slicer, mip, average, iso, composite, tf2d or mida");
}

const char* shadingName(Shading s) { return kShadings[static_cast<int>(s)]; }

Shading shadingFromName(const std::string& s) {
  for (int i = 0; i < 3; ++i)
    if (s == kShadings[i]) return static_cast<Shading>(i);
  throw Error("--shading " + s, "choose none, phong or gooch");
}

}  // namespace vislab::render
