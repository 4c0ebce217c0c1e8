// Screenshots: the whole window, or the view alone (at a multiple of its size for figures).
#include <algorithm>

#include "shell/lab_shell.h"
#include "vislab/io/png.h"
#include "vislab/util/error.h"

namespace vislab::app {

namespace {
// Writes RGBA pixels as an opaque PNG, row 0 at the top; `bottomUp` pixels (GL's order) are flipped first.
void writeOpaquePng(const std::string& path, int w, int h, std::vector<unsigned char>& px, bool bottomUp) {
  std::vector<unsigned char> out(px.size());
  const size_t row = static_cast<size_t>(w) * 4;
  for (int y = 0; y < h; ++y) std::copy_n(&px[(bottomUp ? h - 1 - y : y) * row], row, &out[y * row]);
  for (size_t i = 3; i < out.size(); i += 4) out[i] = 255;
  io::writePng(path, w, h, 4, out.data());
}

void saveViewPng(Lab& lab, const std::string& path) {
  int w = 0, h = 0;
  std::vector<unsigned char> px = readPicture(currentPicture(lab), w, h);
  if (w <= 0 || h <= 0) throw Error(path, "the view has no picture yet");
  render::Overlay overlay;
  if (volumeAnnotations(lab, w, h, overlay)) {  // the marker and bar the view shows, drawn into the picture
    render::Image img;
    img.width = w;
    img.height = h;
    img.pixels.resize(static_cast<size_t>(w) * h);
    for (size_t i = 0; i < img.pixels.size(); ++i)
      img.pixels[i] = glm::vec4(px[4 * i], px[4 * i + 1], px[4 * i + 2], 255.0f) / 255.0f;
    render::drawOverlay(img, overlay);
    px = render::toRgba8(img);
  }
  writeOpaquePng(path, w, h, px, false);
}

void setBlocking(Lab& lab, bool b) {
  for (auto& side : lab.sides)
    if (side.made()) side.volume().pipeline().setBlocking(b);
}
}  // namespace

std::vector<unsigned char> readPicture(const SidePicture& pic, int& w, int& h) {
  w = h = 0;
  if (pic.texture == 0) return {};
  glBindTexture(GL_TEXTURE_2D, pic.texture);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
  if (w <= 0 || h <= 0) return {};
  std::vector<unsigned char> px(static_cast<size_t>(w) * h * 4), out(px.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  const size_t row = static_cast<size_t>(w) * 4;
  for (int y = 0; y < h; ++y) std::copy_n(&px[(pic.bottomUp ? h - 1 - y : y) * row], row, &out[y * row]);
  return out;
}

void saveWindowPng(Lab& lab, const std::string& path) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(lab.window, &w, &h);
  std::vector<unsigned char> px(static_cast<size_t>(w) * h * 4);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  writeOpaquePng(path, w, h, px, true);
}

// The views render once more at `scale` times the size (the volume views wait for their full-resolution
// render), then the next frame goes back to the window's size.
void saveViewScaled(Lab& lab, const std::string& path, int scale) {
  if (scale <= 1) {
    saveViewPng(lab, path);
    return;
  }
  const glm::ivec2 keep = lab.viewSize;
  const ViewInput input = lab.viewInput;
  lab.viewSize = keep * scale;
  lab.viewInput = ViewInput{};  // the mouse already acted this frame
  auto restore = [&] {
    setBlocking(lab, lab.opt.frames > 0);
    lab.viewSize = keep;
    lab.viewInput = input;
  };
  setBlocking(lab, true);
  try {
    renderView(lab, 0.0f);
    saveViewPng(lab, path);
  } catch (...) {
    restore();
    throw;
  }
  restore();
}

void saveRequestedScreenshot(Lab& lab) {
  Dialogs& d = lab.dialogs;
  if (!d.screenshotPending) return;
  d.screenshotPending = false;
  try {
    if (d.screenshotViewOnly)
      saveViewScaled(lab, d.screenshotPath, d.screenshotDouble ? 2 : 1);
    else
      saveWindowPng(lab, d.screenshotPath);
    lab.model.message = "saved " + d.screenshotPath;
  } catch (const std::exception& e) {
    lab.model.message = std::string("error: ") + e.what();
  }
}

}  // namespace vislab::app
