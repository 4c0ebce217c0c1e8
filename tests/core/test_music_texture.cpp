// ShaderToy's music channel: WAV files read, and the spectrum / waveform texture against hand values.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "vislab/audio/music_texture.h"
#include "vislab/util/error.h"

namespace a = vislab::audio;

namespace {
void put16(std::vector<uint8_t>& b, int v) {
  b.push_back(static_cast<uint8_t>(v & 0xff));
  b.push_back(static_cast<uint8_t>((v >> 8) & 0xff));
}
void put32(std::vector<uint8_t>& b, uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
// A 16-bit PCM WAV of `channels` interleaved channels.
std::vector<uint8_t> wav16(const std::vector<int16_t>& interleaved, int channels, int rate) {
  std::vector<uint8_t> b = {'R', 'I', 'F', 'F'};
  put32(b, static_cast<uint32_t>(36 + 2 * interleaved.size()));
  for (char c : std::string("WAVEfmt ")) b.push_back(static_cast<uint8_t>(c));
  put32(b, 16);
  put16(b, 1);
  put16(b, channels);
  put32(b, static_cast<uint32_t>(rate));
  put32(b, static_cast<uint32_t>(rate * channels * 2));
  put16(b, channels * 2);
  put16(b, 16);
  for (char c : std::string("data")) b.push_back(static_cast<uint8_t>(c));
  put32(b, static_cast<uint32_t>(2 * interleaved.size()));
  for (int16_t v : interleaved) put16(b, v);
  return b;
}
}  // namespace

TEST_CASE("music: a 16-bit stereo WAV reads as the mean of its channels") {
  const auto s = a::parseWav(wav16({16384, 0, -32768, -32768, 100, 300}, 2, 8000), "t.wav");
  CHECK(s.rate == 8000);
  REQUIRE(s.samples.size() == 3);
  CHECK(s.samples[0] == doctest::Approx(0.25));  // (0.5 + 0) / 2
  CHECK(s.samples[1] == doctest::Approx(-1.0));
  CHECK(s.samples[2] == doctest::Approx(200.0 / 32768.0));
  CHECK_THROWS_WITH_AS(a::parseWav({'O', 'g', 'g', 'S', 0, 0, 0, 0, 0, 0, 0, 0}, "x.ogg"),
                       doctest::Contains("not a WAV file"), vislab::Error);
}

TEST_CASE("music: a pure tone peaks at its bin at the level worked out by hand; the waveform row is the samples") {
  // 44.1 kHz, a sine at bin 100 exactly (100 x 44100 / 2048 Hz), amplitude 0.01. Through the Blackman window the
  // peak is A / 2 x a0 = 0.01 / 2 x 0.42 = 0.0021: -53.56 dB, 255 x 46.44 / 70 = 169.2 -> 169. One bin off the
  // main lobe holds a1 / 2 / a0 = 0.595 of it (-4.5 dB): 153.
  a::Sound s;
  s.rate = 44100;
  const double f = 100.0 * 44100.0 / 2048.0;
  for (int i = 0; i < 44100; ++i)
    s.samples.push_back(static_cast<float>(0.01 * std::sin(2.0 * std::numbers::pi * f * i / 44100.0)));
  const auto tex = a::musicTexture(s, 0.5);
  int peak = 0;
  for (int k = 1; k < 512; ++k)
    if (tex[k] > tex[peak]) peak = k;
  CHECK(peak == 100);
  CHECK(std::abs(int(tex[100]) - 169) <= 1);
  CHECK(std::abs(int(tex[101]) - 153) <= 2);
  CHECK(tex[300] == 0);  // far from the tone: below -100 dB
  // Waveform: the last 512 samples up to t = 0.5 s (sample 22050) as floor(128 (1 + x)).
  for (int i : {0, 100, 511}) {
    const float x = s.samples[static_cast<size_t>(22050 - 511 + i)];
    CHECK(int(tex[512 + i]) == static_cast<int>(std::floor(128.0 * (1.0 + x))));
  }
  // Silence: no spectrum, the waveform at its middle 128.
  a::Sound quiet;
  quiet.samples.assign(4096, 0.0f);
  const auto q = a::musicTexture(quiet, 0.01);
  CHECK(q[10] == 0);
  CHECK(q[600] == 128);
}

TEST_CASE("music: the samples before time t, the sound looping (a recording's sound track)") {
  a::Sound s;
  s.rate = 10;
  for (int i = 0; i < 10; ++i) s.samples.push_back(static_cast<float>(i));
  // t = 0.35 s is sample 3: the four up to it are 0 1 2 3; at t = 0.15 they wrap to the end: 8 9 0 1.
  CHECK(a::samplesBefore(s, 0.35, 4) == std::vector<float>{0, 1, 2, 3});
  CHECK(a::samplesBefore(s, 0.15, 4) == std::vector<float>{8, 9, 0, 1});
  CHECK(a::samplesBefore(s, 2.05, 2) == std::vector<float>{9, 0});  // the third loop
  CHECK(a::samplesBefore(a::Sound{}, 1.0, 3) == std::vector<float>{0, 0, 0});
}
