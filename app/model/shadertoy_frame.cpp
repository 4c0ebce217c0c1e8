#include "model/shadertoy_frame.h"

#include <cmath>

namespace vislab::app {

std::string passProlog(const std::string& base, const std::array<ChannelSettings, 4>& channels, PassKind kind,
                       const std::string& soundText) {
  std::string p = base;
  const size_t afterVersion = p.find('\n') + 1;
  if (kind == PassKind::Buffer) p.insert(afterVersion, "#define VISLAB_KEEP_ALPHA\n");
  if (kind == PassKind::Cube) p.insert(afterVersion, "#define VISLAB_CUBEMAP\n");
  if (kind == PassKind::Sound) {
    const size_t at = soundText.find("mainSound(");
    const bool sample =
        at != std::string::npos && soundText.substr(at, soundText.find(')', at) - at).find("int") != std::string::npos;
    p.insert(afterVersion, sample ? "#define VISLAB_SOUND\n#define VISLAB_SOUND_SAMPLE\n" : "#define VISLAB_SOUND\n");
  }
  for (int k = 0; k < 4; ++k) {
    const ChannelSource src = channels[k].source;
    const char* type = src == ChannelSource::Volume                                   ? "sampler3D"
                       : src == ChannelSource::Cubemap || src == ChannelSource::CubeA ? "samplerCube"
                                                                                      : nullptr;
    if (!type) continue;
    const std::string from = "uniform sampler2D iChannel" + std::to_string(k) + ";";
    const size_t at = p.find(from);
    if (at != std::string::npos)
      p.replace(at, from.size(), std::string("uniform ") + type + " iChannel" + std::to_string(k) + ";");
  }
  return p;
}

std::vector<int> bufferPasses(const ShadertoySettings& s) {
  std::vector<int> out;
  for (int i = 0; i < 4; ++i)
    if (s.buffers[i].enabled && !s.buffers[i].file.empty()) out.push_back(i);
  return out;
}

std::vector<std::string> passFiles(const ShadertoySettings& s) {
  std::vector<std::string> out;
  auto add = [&](const std::string& f) {
    if (!f.empty()) out.push_back(f);
  };
  add(s.file);
  for (int i = 0; i < 4; ++i)
    if (s.buffers[i].enabled) add(s.buffers[i].file);
  if (s.cubeA.enabled) add(s.cubeA.file);
  add(s.soundFile);
  return out;
}

ShadertoyClock::Frame ShadertoyClock::begin(float time) {
  const bool reset = time < lastTime_;
  if (reset) frame_ = 0;
  lastTime_ = time;
  return {frame_++, reset};
}

void ShadertoyClock::updateMouse(const ViewInput& in, int h) {
  const glm::vec2 p(in.mouse.x, static_cast<float>(h) - in.mouse.y);
  if (in.hovered && in.leftClicked)
    mouse_ = {p.x, p.y, p.x, p.y};
  else if (in.leftDown && mouse_.z > 0.0f)
    mouse_ = {p.x, p.y, mouse_.z, -std::abs(mouse_.w)};
  else if (!in.leftDown && mouse_.z > 0.0f)
    mouse_.z = -mouse_.z;
  if (!in.leftClicked && mouse_.w > 0.0f) mouse_.w = -mouse_.w;
}

}  // namespace vislab::app
