// --record: every frame of the window, as PNGs in a folder or as a video (video/video_writer.h).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "shell/lab_shell.h"
#include "vislab/io/volume_io.h"

namespace vislab::app {

bool recordsVideo(const std::string& record) {
  const std::string ext = io::detail::extensionOf(record);
  return ext == ".mp4" || ext == ".webm";
}

// --record: the window as frame_NNNNN.png in a folder, or as the next frame of a video at the fixed time step.
void recordFrame(Lab& lab) {
  if (!recordsVideo(lab.opt.record)) {
    char name[64];
    std::snprintf(name, sizeof name, "frame_%05d.png", lab.frame - 1);
    saveWindowPng(lab, (std::filesystem::path(lab.opt.record) / name).string());
    return;
  }
  int w = 0, h = 0;
  glfwGetFramebufferSize(lab.window, &w, &h);
  if (!lab.video) {
    const double step = lab.opt.timeStep > 0 ? lab.opt.timeStep : 1.0 / 60.0;
    lab.video = std::make_unique<video::VideoWriter>(lab.opt.record, w, h, static_cast<int>(std::lround(1.0 / step)));
  }
  std::vector<unsigned char> px(static_cast<size_t>(w) * h * 4);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_BGRA, GL_UNSIGNED_BYTE, px.data());  // Mesa's own layout: no swizzle
  lab.video->addFrame(px.data(), true, true);
}

}  // namespace vislab::app
