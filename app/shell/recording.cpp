// --record and File > Record: every frame of the window, as PNGs in a folder or as a video (video/video_writer.h).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "shell/lab_shell.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

namespace vislab::app {

bool recordsVideo(const std::string& record) {
  const std::string ext = io::detail::extensionOf(record);
  return ext == ".mp4" || ext == ".webm";
}

void startRecording(Lab& lab, const std::string& path, double step) {
  stopRecording(lab);
  lab.recording.path = path;
  lab.recording.step = step > 0 ? step : 1.0 / 60.0;
  lab.recording.frames = 0;
  lab.recording.audioRate = 0;
  lab.recording.audioClock = -1.0;
  if (recordsVideo(path)) return;
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) {
    lab.recording.path.clear();
    throw Error(path, "cannot create the folder for the frames: " + ec.message());
  }
}

void stopRecording(Lab& lab) {
  Recording& r = lab.recording;
  if (!r.active()) return;
  std::string message = "recorded " + std::to_string(r.frames) + " frames to " + r.path;
  try {
    if (r.video) r.video->finish();  // the trailer, and the file renamed into place
  } catch (const std::exception& e) {
    message = std::string("error: ") + e.what();
  }
  std::fprintf(stderr, "%s\n", message.c_str());
  lab.model.message = message;
  r.video.reset();
  r.path.clear();
}

namespace {
// One frame's time of the sound track: the ShaderToy view's music up to its clock, or silence while the clock stands
// (paused) or no music of the track's rate plays.
std::vector<float> frameAudio(Lab& lab, const audio::Sound* sound) {
  Recording& r = lab.recording;
  if (r.audioRate <= 0) return {};
  const int n = static_cast<int>(std::lround(r.step * r.audioRate));
  const double clock = lab.views(Side::A).shadertoy().frameTime();
  const bool plays = sound && sound->rate == r.audioRate && clock != r.audioClock;
  r.audioClock = clock;
  return plays ? audio::samplesBefore(*sound, clock, n) : std::vector<float>(static_cast<size_t>(n), 0.0f);
}
}  // namespace

// The window as frame_NNNNN.png in a folder, or as the next frame of a video at the recording's step. A window that
// changes size ends the recording (a video's frames are all one size).
void recordFrame(Lab& lab) {
  Recording& r = lab.recording;
  int w = 0, h = 0;
  glfwGetFramebufferSize(lab.window, &w, &h);
  try {
    if (!recordsVideo(r.path)) {
      char name[64];
      std::snprintf(name, sizeof name, "frame_%05d.png", r.frames++);
      saveWindowPng(lab, (std::filesystem::path(r.path) / name).string());
      return;
    }
    const audio::Sound* sound = lab.state().view == ViewKind::ShaderToy
                                    ? lab.views(Side::A).shadertoy().playingSound(lab.state().a().shadertoy)
                                    : nullptr;
    if (!r.video) {
      r.audioRate = sound ? sound->rate : 0;
      r.video =
          std::make_unique<video::VideoWriter>(r.path, w, h, static_cast<int>(std::lround(1.0 / r.step)), r.audioRate);
    } else if (w - w % 2 != r.video->width() || h - h % 2 != r.video->height())
      throw Error(r.path, "the window changed size: recording stopped, the frames so far are kept");
    std::vector<unsigned char> px = r.video->buffer();  // reused from encoded frames: no fresh pages a frame
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_BGRA, GL_UNSIGNED_BYTE, px.data());  // Mesa's own layout: no swizzle
    r.video->addFrame(std::move(px), true, true, frameAudio(lab, sound));
    ++r.frames;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    if (r.frames > 0) {
      stopRecording(lab);  // the frames so far are kept, and said so
    } else {               // nothing was written: the error alone, no "recorded 0 frames"
      r.video.reset();
      r.path.clear();
    }
    lab.model.message = std::string("error: ") + e.what();
  }
}

}  // namespace vislab::app
