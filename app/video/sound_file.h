#pragma once
// Sound files with FFmpeg's libraries: any format libavformat opens and libavcodec decodes (FLAC, Ogg Vorbis / Opus,
// MP3, AAC, WAV ...) as the mono samples ShaderToy's music channel reads; and the way back, for test tones.
#include <string>

#include "vislab/audio/music_texture.h"

namespace vislab::video {

// The file's first audio stream, channels averaged, at its own rate. WAV files go through the core's reader (every
// PCM and float layout, exactly; compressed ones through FFmpeg); vislab::Error(path, why) for a file without an audio
// stream or that does not decode.
audio::Sound readSound(const std::string& path);
// Writes s with the encoder the extension names (.flac: FLAC, .ogg: Vorbis, .mp3: MP3, .wav: 16-bit PCM), mono.
// Written as <path>.part and renamed into place. vislab::Error(path, why) where there is no such encoder.
void writeSound(const audio::Sound& s, const std::string& path);

}  // namespace vislab::video
