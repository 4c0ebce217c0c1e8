#include "vislab/glsl/keyboard.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "vislab/util/error.h"

namespace vislab::glsl {

void KeyboardState::beginFrame() {
  std::fill(texels.begin() + 256, texels.begin() + 512, uint8_t{0});
}

void KeyboardState::set(int key, bool isDown) {
  if (key < 0 || key > 255) return;
  if (isDown && !down(key)) {
    texels[256 + key] = 255;
    texels[512 + key] = texels[512 + key] ? 0 : 255;
  }
  texels[key] = isDown ? 255 : 0;
}

std::vector<KeyEvent> parseKeyTrack(const std::string& text) {
  std::vector<KeyEvent> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto colon = item.find(':');
    char* end = nullptr;
    KeyEvent e;
    const std::string t = colon == std::string::npos ? "" : item.substr(0, colon);
    e.time = std::strtod(t.c_str(), &end);
    const bool timeOk = !t.empty() && *end == '\0' && std::isfinite(e.time) && e.time >= 0.0;
    const std::string k = colon == std::string::npos ? "" : item.substr(colon + 1);
    const long key = std::strtol(k.c_str(), &end, 10);
    if (!timeOk || k.empty() || *end != '\0' || key < 0 || key > 255)
      throw Error("--keys " + text,
                  "'" + item + "' is not time:keycode (seconds >= 0, a key code 0..255; e.g. 0.5:32)");
    e.key = static_cast<int>(key);
    out.push_back(e);
  }
  std::stable_sort(out.begin(), out.end(), [](const KeyEvent& a, const KeyEvent& b) { return a.time < b.time; });
  return out;
}

void applyKeyTrack(const std::vector<KeyEvent>& track, double t0, double t1, KeyboardState& k) {
  for (const auto& e : track)
    if (e.time > t0 && e.time <= t1) k.set(e.key, !k.down(e.key));
}

}  // namespace vislab::glsl
