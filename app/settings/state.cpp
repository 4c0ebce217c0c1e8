#include "settings/state.h"

#include <algorithm>

#include "vislab/render/settings_fields.h"
#include "vislab/util/error.h"

namespace vislab::app {

namespace {
// Every view, in ViewKind's order: its name (sessions, menus, the view combo, --view) and the settings sections
// it draws with (its A/B difference list). How a view is made and rendered is the shell's registry
// (shell/view_registry.cpp), one line per view in the same order.
struct ViewInfo {
  ViewKind kind;
  const char* name;
  std::vector<std::string> sections;
};
const ViewInfo kViewInfo[] = {
    {ViewKind::Field2D, "field2d", {"preprocessing", "colormap", "isolines", "vectors"}},
    {ViewKind::HeightPlot, "heightplot", {"preprocessing", "colormap", "isolines", "heightplot"}},
    {ViewKind::Volume, "volume", {"raycaster"}},
    {ViewKind::ShaderToy, "shadertoy", {"shadertoy", "raycaster"}},  // @setting uniforms read the render settings
};
}  // namespace

const fields::EnumNames& viewNames() {
  static const std::vector<const char*> names = [] {
    std::vector<const char*> out;
    for (const auto& v : kViewInfo) out.push_back(v.name);
    return out;
  }();
  static const fields::EnumNames enumNames{names, {}};
  return enumNames;
}

const char* viewName(ViewKind v) {
  return viewNames().name(static_cast<int>(v));
}

std::vector<std::string> viewSections(ViewKind v) {
  for (const auto& info : kViewInfo)
    if (info.kind == v) return info.sections;
  return {};
}

const fields::EnumNames& channelSourceNames() {
  static constexpr const char* kNames[] = {"none",    "image",   "colormap", "field", "volume",  "bufferA", "bufferB",
                                           "bufferC", "bufferD", "keyboard", "audio", "cubemap", "cubeA",   "video"};
  static_assert(std::size(kNames) == static_cast<size_t>(ChannelSource::Video) + 1, "a name per value, in order");
  static constexpr const char* kLabels[] = {"none",
                                            "image (PNG, JPEG)",
                                            "colormap",
                                            "live 2D field",
                                            "volume (3D)",
                                            "Buffer A",
                                            "Buffer B",
                                            "Buffer C",
                                            "Buffer D",
                                            "keyboard (256 x 3)",
                                            "audio (WAV, FLAC, OGG, MP3: 512 x 2)",
                                            "cubemap (cross or six pictures)",
                                            "Cube A",
                                            "video (MP4, WebM, OGV: FFmpeg)"};
  static const fields::EnumNames names{kNames, kLabels};
  return names;
}

const fields::EnumNames& channelFilterNames() {
  static constexpr const char* kNames[] = {"nearest", "linear", "mipmap"};
  static_assert(std::size(kNames) == static_cast<size_t>(ChannelFilter::Mipmap) + 1, "a name per value, in order");
  static const fields::EnumNames names{kNames, {}};
  return names;
}

bool channelSourceFromName(const std::string& name, ChannelSource& out) {
  const int i = channelSourceNames().find(name);
  if (i >= 0) out = static_cast<ChannelSource>(i);
  return i >= 0;
}

void shareCameraAndTime(const ViewSettings& a, ViewSettings& b) {
  b.heightplot.camera = a.heightplot.camera;
  b.raycaster.azimuth = a.raycaster.azimuth;
  b.raycaster.elevation = a.raycaster.elevation;
  b.raycaster.zoom = a.raycaster.zoom;
  b.raycaster.ortho = a.raycaster.ortho;
  b.raycaster.frame = a.raycaster.frame;
  b.shadertoy.time = a.shadertoy.time;
  b.shadertoy.paused = a.shadertoy.paused;
}

bool viewFromName(const std::string& s, ViewKind& out) {
  const int i = viewNames().find(s);
  if (i >= 0) out = static_cast<ViewKind>(i);
  return i >= 0;
}

std::vector<std::string> addRecent(std::vector<std::string> list, const std::string& path, size_t cap) {
  if (path.empty()) return list;
  list.erase(std::remove(list.begin(), list.end(), path), list.end());
  list.insert(list.begin(), path);
  if (list.size() > cap) list.resize(cap);
  return list;
}

std::vector<color::Rgb> colormapTableOf(const ColormapSettings& c) {
  if (c.kind == color::ColormapKind::Preset && !c.presetColors.empty())
    return color::resampleTable(c.presetColors, c.numColors);
  return color::colormapTable(c.kind, c.numColors, c.custom);
}

}  // namespace vislab::app
