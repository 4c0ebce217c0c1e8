#pragma once
// FFmpeg's error codes as text, for the video and sound files' messages.
extern "C" {
#include <libavutil/error.h>
}

#include <string>

namespace vislab::video {

inline std::string averror(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace vislab::video
