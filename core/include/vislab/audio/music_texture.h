#pragma once
// Sound as ShaderToy's music channel reads it: a WAV file's samples, and the 512 x 2 texture of the moment t.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vislab::audio {

// Mono samples in [-1, 1] (the channels averaged) and their rate.
struct Sound {
  std::vector<float> samples;
  int rate = 44100;
  double seconds() const { return rate > 0 ? static_cast<double>(samples.size()) / rate : 0.0; }
};

// A RIFF/WAVE file: PCM 8, 16, 24 or 32 bit, or IEEE float 32 / 64, any channel count; vislab::Error(path, why)
// for anything else (compressed WAV, FLAC, OGG: the lab decodes those with FFmpeg, app/video/sound_file.h).
Sound readWav(const std::string& path);
Sound parseWav(const std::vector<uint8_t>& bytes, const std::string& name);
// The sound as a 16-bit PCM WAV with `channels` equal channels (for test tones and examples).
std::vector<uint8_t> encodeWav16(const Sound& s, int channels = 1);

// ShaderToy's music texture at time t (the sound loops): row 0 (texels 0..511) the spectrum of the 2048 samples up
// to t (Blackman window, |X_k| / 2048 in dB mapped from [-100, -30] to 0..255, WebAudio's AnalyserNode defaults
// without its temporal smoothing, so a frame at time t depends on t alone), bins 0..511 of 1024 (0 to rate / 4);
// row 1 (texels 512..1023) the waveform, the last 512 of those samples as 128 (1 + x).
std::array<uint8_t, 1024> musicTexture(const Sound& s, double t);

// The n samples up to the sample at time t (the one musicTexture ends at), the sound looping: what plays during the
// frame that shows time t (a recording's sound track).
std::vector<float> samplesBefore(const Sound& s, double t, int n);

}  // namespace vislab::audio
