#pragma once
// Frames into a video file with FFmpeg's libraries (libavcodec / libavformat from Debian): H.264 in MP4, VP9 in
// WebM, by the file's extension. The file is written as <path>.part and renamed when it is finished, so a run that
// stops half way leaves no broken video under the name asked for.
#include <cstdint>
#include <memory>
#include <string>

namespace vislab::video {

class VideoWriter {
 public:
  // width and height are made even (the codecs' 4:2:0 chroma needs it: the last column / row is dropped);
  // vislab::Error(path, why) for an unknown extension or an encoder that does not open.
  VideoWriter(const std::string& path, int width, int height, int fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  // One frame of RGBA8 pixels (BGRA8 with bgra: what software OpenGL reads back without a swizzle), `width` x
  // `height` as given to the constructor; bottomUp: row 0 is the bottom (glReadPixels), else the top.
  void addFrame(const uint8_t* rgba, bool bottomUp, bool bgra = false);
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
};
VideoInfo probeVideo(const std::string& path);

}  // namespace vislab::video
