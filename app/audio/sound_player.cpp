#include "audio/sound_player.h"

#include <alsa/asoundlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace vislab::audio {

using Clock = std::chrono::steady_clock;

namespace {
void quiet(const char*, int, const char*, int, const char*, ...) {}
}  // namespace

struct SoundPlayer::Impl {
  std::string device, why;
  snd_pcm_t* pcm = nullptr;
  int rate = 0;  // the rate the device is set to (the sound's)
  mutable std::mutex lock;
  std::condition_variable wake;
  std::shared_ptr<const Sound> sound;
  const Sound* given = nullptr;  // what update() was last given (to see a change without comparing samples)
  double clock = 0.0;            // the ShaderToy clock at `at`
  Clock::time_point at = Clock::now();
  bool running = false, stop = false, drop = false;  // drop: what the device holds is not to be heard
  long long next = 0, written = 0;                   // the sound's sample to write next (not wrapped); samples written
  std::thread worker;

  double clockNow() const { return running ? clock + std::chrono::duration<double>(Clock::now() - at).count() : clock; }
  long long target() const { return std::llround((clockNow() + kLead) * (sound ? sound->rate : 0)); }
  void work();
  bool writeChunk(std::unique_lock<std::mutex>& l);
};

// One chunk of at most 1024 samples up to the target, as 16-bit PCM, written with the lock released (a real device
// blocks while its buffer is full). False when there is nothing to write now.
bool SoundPlayer::Impl::writeChunk(std::unique_lock<std::mutex>& l) {
  if (!sound || sound->samples.empty() || !running || stop) return false;
  const long long n = std::min<long long>(1024, target() - next);
  if (n <= 0) return false;
  if (rate != sound->rate) {  // a sound of another rate: the device set to it
    snd_pcm_drop(pcm);
    if (snd_pcm_set_params(pcm, SND_PCM_FORMAT_S16_LE, SND_PCM_ACCESS_RW_INTERLEAVED, 1,
                           static_cast<unsigned>(sound->rate), 1, 200000) < 0)
      return false;
    rate = sound->rate;
  }
  std::vector<int16_t> pcmData(static_cast<size_t>(n));
  const long long size = static_cast<long long>(sound->samples.size());
  for (long long i = 0; i < n; ++i)
    pcmData[static_cast<size_t>(i)] = static_cast<int16_t>(std::lround(
        32767.0f * std::clamp(sound->samples[static_cast<size_t>(((next + i) % size + size) % size)], -1.0f, 1.0f)));
  const auto keep = sound;  // alive while unlocked
  l.unlock();
  snd_pcm_sframes_t done = snd_pcm_writei(pcm, pcmData.data(), static_cast<snd_pcm_uframes_t>(n));
  if (done < 0) {  // an underrun (a slow frame): the device recovers and the sound goes on
    snd_pcm_recover(pcm, static_cast<int>(done), 1);
    done = 0;
  }
  l.lock();
  next += n;
  written += done > 0 ? done : 0;
  return true;
}

void SoundPlayer::Impl::work() {
  std::unique_lock<std::mutex> l(lock);
  while (!stop) {
    if (drop) {  // on this thread: the device is only ever used from here
      snd_pcm_drop(pcm);
      rate = 0;  // set (and prepared) again before the next write
      drop = false;
    }
    if (!writeChunk(l)) wake.wait_for(l, std::chrono::milliseconds(5));
  }
  snd_pcm_drop(pcm);  // quitting: the sound stops at once
}

SoundPlayer::SoundPlayer(const std::string& device) : impl_(std::make_unique<Impl>()) {
  impl_->device = device;
  snd_lib_error_set_handler(quiet);  // ALSA's own messages stay off the terminal: errors come back as why()
  if (const int rc = snd_pcm_open(&impl_->pcm, device.c_str(), SND_PCM_STREAM_PLAYBACK, 0); rc < 0) {
    impl_->why = "cannot open the sound device '" + device + "': " + snd_strerror(rc) + " (the music is not played)";
    impl_->pcm = nullptr;
    return;
  }
  impl_->worker = std::thread([m = impl_.get()] { m->work(); });
}

SoundPlayer::~SoundPlayer() {
  Impl& m = *impl_;
  if (!m.pcm) return;
  {
    std::lock_guard<std::mutex> g(m.lock);
    m.stop = true;
  }
  m.wake.notify_all();
  m.worker.join();
  snd_pcm_close(m.pcm);
}

bool SoundPlayer::ok() const {
  return impl_->pcm != nullptr;
}
const std::string& SoundPlayer::why() const {
  return impl_->why;
}
const std::string& SoundPlayer::device() const {
  return impl_->device;
}

long long SoundPlayer::written() const {
  std::lock_guard<std::mutex> g(impl_->lock);
  return impl_->written;
}

void SoundPlayer::update(const Sound* s, double clock, bool running) {
  Impl& m = *impl_;
  if (!m.pcm) return;
  {
    std::lock_guard<std::mutex> g(m.lock);
    const bool changed = s != m.given;
    if (changed) m.given = s, m.sound = s ? std::make_shared<const Sound>(*s) : nullptr;
    const bool jumped = std::abs(clock - m.clockNow()) > 0.1;
    if (m.sound && (changed || jumped || (running && !m.running))) {
      m.next = std::llround(clock * m.sound->rate);  // (re)start at the clock
      m.drop = m.drop || jumped;                     // what was queued for the old place is not heard
    }
    m.drop = m.drop || (!running && m.running);  // paused: silence at once
    m.clock = clock;
    m.at = Clock::now();
    m.running = running;
  }
  m.wake.notify_all();
}

}  // namespace vislab::audio
