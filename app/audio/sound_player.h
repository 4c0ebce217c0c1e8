#pragma once
// The ShaderToy music made audible: a sound played through ALSA on its own thread, looping, following the ShaderToy
// clock (paused with it, restarted where the clock jumps).
#include <memory>
#include <string>

#include "vislab/audio/music_texture.h"

namespace vislab::audio {

class SoundPlayer {
 public:
  // Opens the ALSA device ("default", or e.g. "null" or "hw:0"); on a machine without sound the player is not ok()
  // and says why, and the lab goes on silent.
  explicit SoundPlayer(const std::string& device);
  ~SoundPlayer();  // the sound stops at once
  SoundPlayer(const SoundPlayer&) = delete;
  SoundPlayer& operator=(const SoundPlayer&) = delete;
  bool ok() const;
  const std::string& why() const;
  const std::string& device() const;
  // Every frame: what plays (null: nothing; copied when it changes) and the ShaderToy clock; while `running` the
  // player's clock runs on from it in real time until the next call, else it stands (silence). A clock that jumps
  // more than 0.1 s from the player's (Reset time, a drag of iTime, another sound) restarts the sound there. The
  // player writes at most kLead seconds ahead of its clock, so a real device and the lab stay together.
  void update(const Sound* s, double clock, bool running);
  static constexpr double kLead = 0.1;
  // Samples written to the device so far.
  long long written() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vislab::audio
