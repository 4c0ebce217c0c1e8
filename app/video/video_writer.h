#pragma once
// Frames into a video file with FFmpeg's libraries (libavcodec / libavformat from Debian): H.264 in MP4, VP9 in
// WebM, by the file's extension, with a mono sound track (AAC in MP4, Vorbis in WebM) when asked for. The file is
// written as <path>.part and renamed when it is finished, so a run that stops half way leaves no broken video under
// the name asked for.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vislab::video {

class VideoWriter {
 public:
  // width and height are made even (the codecs' 4:2:0 chroma needs it: the last column / row is dropped);
  // audioRate > 0 adds a sound track of that many samples a second (each frame brings its samples). vislab::Error(path,
  // why) for an unknown extension or an encoder that does not open.
  VideoWriter(const std::string& path, int width, int height, int fps, int audioRate = 0);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  // One frame of RGBA8 pixels (BGRA8 with bgra: what software OpenGL reads back without a swizzle), `width` x
  // `height` as given to the constructor; bottomUp: row 0 is the bottom (glReadPixels), else the top.
  // `audio`: the sound during this frame (mono, at audioRate; any count: they are encoded in the codec's chunks).
  void addFrame(const uint8_t* rgba, bool bottomUp, bool bgra = false, std::vector<float> audio = {});
  // The same without a copy: `pixels` (width x height x 4 bytes) is handed over; buffer() gives one to fill, reused
  // from frames already encoded (a fresh 3.7 MB buffer a frame costs its page faults).
  void addFrame(std::vector<uint8_t>&& pixels, bool bottomUp, bool bgra, std::vector<float> audio);
  std::vector<uint8_t> buffer();
  // Flushes the encoder, writes the trailer and renames the file into place (also done by the destructor).
  void finish();
  int frames() const;
  int width() const;  // the video's (even) size
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// What a video file holds: its first video stream's frames (counted packet by packet), size, duration and codec.
struct VideoInfo {
  int frames = 0, width = 0, height = 0;
  double seconds = 0.0;
  std::string codec;
  std::string audioCodec;     // the first audio stream's codec, "" for none
  double audioSeconds = 0.0;  // its duration (from its packets)
  int audioRate = 0;
};
VideoInfo probeVideo(const std::string& path);

}  // namespace vislab::video
