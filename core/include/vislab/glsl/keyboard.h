#pragma once
// ShaderToy's keyboard input: a 256 x 3 texture indexed by JavaScript key codes (row 0 the key is down, row 1 it
// was pressed this frame, row 2 it toggles with each press), and scripted key tracks for repeatable --frames runs.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vislab::glsl {

struct KeyboardState {
  std::array<uint8_t, 256 * 3> texels{};  // row r of key k at r * 256 + k: 0 or 255
  // A new frame: row 1 (pressed this frame) is cleared.
  void beginFrame();
  // The key is down or up now; a press (up to down) marks row 1 and flips row 2. Codes outside 0..255 are ignored.
  void set(int key, bool down);
  bool down(int key) const { return key >= 0 && key < 256 && texels[key] != 0; }
};

// One scripted event: at `time` (the ShaderToy clock, seconds) the key flips between up and down.
struct KeyEvent {
  double time = 0.0;
  int key = 0;
};
// "0.5:32,1.0:32": time:keycode pairs (key codes 0..255, times >= 0, in any order; sorted by time).
// vislab::Error("--keys ...", why) otherwise.
std::vector<KeyEvent> parseKeyTrack(const std::string& text);
// Flips the keys of the events with t0 < time <= t1 (a frame at time t1 sees the events up to it).
void applyKeyTrack(const std::vector<KeyEvent>& track, double t0, double t1, KeyboardState& k);

}  // namespace vislab::glsl
