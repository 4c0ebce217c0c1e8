#pragma once
// A video file's frames by time, decoded with FFmpeg's libraries: what a ShaderToy video input reads.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vislab::video {

class VideoReader {
 public:
  // vislab::Error(path, why) for a file without a video stream FFmpeg decodes.
  explicit VideoReader(const std::string& path);
  ~VideoReader();
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;
  // The frame showing at time t (seconds, the video looping), as RGBA8 rows from the top; decodes forward from the
  // current frame (back to the start when t is earlier), so playing forward costs one decode per frame.
  const std::vector<uint8_t>& frameAt(double t);
  int width() const;
  int height() const;
  double seconds() const;  // the duration (0 where the file does not say)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vislab::video
