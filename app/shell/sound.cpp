// The ShaderToy music made audible (audio/sound_player.h): the shown ShaderToy view's first music channel, on the
// ShaderToy clock.
#include <cstdio>
#include <cstdlib>

#include "shell/lab_shell.h"

namespace vislab::app {

void updateSound(Lab& lab) {
  const char* device = std::getenv("VISLAB_AUDIO_DEVICE");
  if (lab.opt.frames > 0 && !device) return;  // offline runs are silent unless a device is named
  ShadertoyView& view = lab.views(Side::A).shadertoy();
  const ShadertoySettings& s = lab.state().a().shadertoy;
  const audio::Sound* sound = lab.state().view == ViewKind::ShaderToy ? view.playingSound(s) : nullptr;
  if (!sound && !lab.player) return;
  if (!lab.player) {
    lab.player = std::make_unique<audio::SoundPlayer>(device ? device : "default");
    if (!lab.player->ok()) lab.watcher.note("sound", lab.player->why(), lab.model.clock);
  }
  lab.player->update(sound, view.frameTime(), !s.paused);
}

void stopSound(Lab& lab) {
  if (!lab.player) return;
  if (lab.opt.frames > 0 && lab.player->ok())
    std::fprintf(stderr, "sound: played %lld samples on %s\n", lab.player->written(), lab.player->device().c_str());
  lab.player.reset();
}

}  // namespace vislab::app
