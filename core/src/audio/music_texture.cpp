#include "vislab/audio/music_texture.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <numbers>

#include "vislab/io/npy.h"
#include "vislab/util/error.h"

namespace vislab::audio {

namespace {
constexpr int kFft = 2048;

uint32_t u32(const uint8_t* p) {
  return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<uint32_t>(p[3]) << 24);
}
uint16_t u16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}

// One sample of `bits` bits at p as [-1, 1].
float sampleAt(const uint8_t* p, int bits, bool isFloat) {
  if (isFloat && bits == 32) {
    float f;
    std::memcpy(&f, p, 4);
    return f;
  }
  if (isFloat && bits == 64) {
    double d;
    std::memcpy(&d, p, 8);
    return static_cast<float>(d);
  }
  switch (bits) {
    case 8:
      return (static_cast<float>(p[0]) - 128.0f) / 128.0f;
    case 16:
      return static_cast<float>(static_cast<int16_t>(u16(p))) / 32768.0f;
    case 24: {
      const int32_t v = static_cast<int32_t>((p[0] << 8) | (p[1] << 16) | (static_cast<uint32_t>(p[2]) << 24)) >> 8;
      return static_cast<float>(v) / 8388608.0f;
    }
    default:
      return static_cast<float>(static_cast<int32_t>(u32(p))) / 2147483648.0f;
  }
}

// The spectrum bins of a window; FFTW's planner is not thread-safe, so plans are made under a lock.
void magnitudes(const float* window, float* mag) {
  static std::mutex planLock;
  float in[kFft];
  fftwf_complex out[kFft / 2 + 1];
  fftwf_plan plan;
  {
    std::lock_guard<std::mutex> lock(planLock);
    plan = fftwf_plan_dft_r2c_1d(kFft, in, out, FFTW_ESTIMATE);
  }
  std::copy(window, window + kFft, in);
  fftwf_execute(plan);
  for (int k = 0; k < kFft / 2; ++k) mag[k] = std::hypot(out[k][0], out[k][1]) / kFft;
  std::lock_guard<std::mutex> lock(planLock);
  fftwf_destroy_plan(plan);
}
}  // namespace

Sound parseWav(const std::vector<uint8_t>& b, const std::string& name) {
  if (b.size() < 12 || std::memcmp(b.data(), "RIFF", 4) != 0 || std::memcmp(b.data() + 8, "WAVE", 4) != 0)
    throw Error(name, "not a WAV file (RIFF/WAVE)");
  int format = 0, channels = 0, bits = 0;
  Sound s;
  const uint8_t* data = nullptr;
  size_t dataBytes = 0;
  for (size_t at = 12; at + 8 <= b.size();) {
    const uint32_t size = u32(&b[at + 4]);
    const size_t body = at + 8, avail = std::min<size_t>(size, b.size() - body);
    if (std::memcmp(&b[at], "fmt ", 4) == 0 && avail >= 16) {
      format = u16(&b[body]);
      channels = u16(&b[body + 2]);
      s.rate = static_cast<int>(u32(&b[body + 4]));
      bits = u16(&b[body + 14]);
      if (format == 0xFFFE && avail >= 26) format = u16(&b[body + 24]);  // WAVE_FORMAT_EXTENSIBLE: the sub-format
    } else if (std::memcmp(&b[at], "data", 4) == 0) {
      data = &b[body];
      dataBytes = avail;
    }
    at = body + size + (size & 1);
    if (at < body) break;  // overflow
  }
  const bool isFloat = format == 3;
  if (format != 1 && !isFloat) throw Error(name, "WAV format " + std::to_string(format) + " is not PCM or float");
  if (channels < 1 || s.rate < 1 || !(bits == 8 || bits == 16 || bits == 24 || bits == 32 || (isFloat && bits == 64)))
    throw Error(name, "unsupported WAV layout (" + std::to_string(channels) + " channels, " + std::to_string(bits) +
                          " bits, " + std::to_string(s.rate) + " Hz)");
  if (!data) throw Error(name, "no data chunk");
  const size_t frame = static_cast<size_t>(channels) * (bits / 8), frames = dataBytes / frame;
  s.samples.resize(frames);
  for (size_t i = 0; i < frames; ++i) {
    float sum = 0.0f;
    for (int c = 0; c < channels; ++c) sum += sampleAt(data + i * frame + c * (bits / 8), bits, isFloat);
    s.samples[i] = std::clamp(sum / static_cast<float>(channels), -1.0f, 1.0f);
  }
  return s;
}

std::vector<uint8_t> encodeWav16(const Sound& s, int channels) {
  std::vector<uint8_t> b;
  auto put = [&](uint32_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
  };
  const uint32_t data = static_cast<uint32_t>(s.samples.size() * channels * 2);
  b.insert(b.end(), {'R', 'I', 'F', 'F'});
  put(36 + data, 4);
  b.insert(b.end(), {'W', 'A', 'V', 'E', 'f', 'm', 't', ' '});
  put(16, 4);
  put(1, 2);  // PCM
  put(static_cast<uint32_t>(channels), 2);
  put(static_cast<uint32_t>(s.rate), 4);
  put(static_cast<uint32_t>(s.rate * channels * 2), 4);
  put(static_cast<uint32_t>(channels * 2), 2);
  put(16, 2);
  b.insert(b.end(), {'d', 'a', 't', 'a'});
  put(data, 4);
  for (float x : s.samples) {
    const auto v = static_cast<int16_t>(std::lround(std::clamp(x, -1.0f, 1.0f) * 32767.0f));
    for (int c = 0; c < channels; ++c) put(static_cast<uint16_t>(v), 2);
  }
  return b;
}

Sound readWav(const std::string& path) {
  return parseWav(io::readFileBytes(path), path);
}

std::vector<float> samplesBefore(const Sound& s, double t, int n) {
  std::vector<float> out(static_cast<size_t>(std::max(n, 0)), 0.0f);
  const long size = static_cast<long>(s.samples.size());
  if (size == 0) return out;
  const long end = static_cast<long>(std::floor(std::max(0.0, t) * s.rate));
  for (int i = 0; i < n; ++i)
    out[static_cast<size_t>(i)] = s.samples[static_cast<size_t>(((end - n + 1 + i) % size + size) % size)];
  return out;
}

std::array<uint8_t, 1024> musicTexture(const Sound& s, double t) {
  std::array<uint8_t, 1024> tex{};
  const long n = static_cast<long>(s.samples.size());
  if (n == 0) {
    std::fill(tex.begin() + 512, tex.end(), uint8_t{128});
    return tex;
  }
  const long end = static_cast<long>(std::floor(std::max(0.0, t) * s.rate));  // the sample at t, looping
  float window[kFft], raw[kFft];
  for (int i = 0; i < kFft; ++i) {
    const long k = ((end - kFft + 1 + i) % n + n) % n;
    raw[i] = s.samples[static_cast<size_t>(k)];
    const double x = 2.0 * std::numbers::pi * i / kFft;  // WebAudio's Blackman window (alpha 0.16)
    window[i] = raw[i] * static_cast<float>(0.42 - 0.5 * std::cos(x) + 0.08 * std::cos(2.0 * x));
  }
  float mag[kFft / 2];
  magnitudes(window, mag);
  for (int k = 0; k < 512; ++k) {
    const double db = mag[k] > 0.0f ? 20.0 * std::log10(mag[k]) : -1e9;
    tex[k] = static_cast<uint8_t>(std::clamp(std::floor(255.0 * (db + 100.0) / 70.0), 0.0, 255.0));
  }
  for (int i = 0; i < 512; ++i)
    tex[512 + i] = static_cast<uint8_t>(std::clamp(std::floor(128.0 * (1.0 + raw[kFft - 512 + i])), 0.0, 255.0));
  return tex;
}

}  // namespace vislab::audio
