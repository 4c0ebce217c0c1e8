#include "views/shadertoy_view.h"

#include <stb_image.h>

#include "model/setting_bindings.h"
#include "video/sound_file.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "vislab/glsl/cubemap.h"
#include "vislab/glsl/webgl_differences.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"
#include "vislab/io/shadertoy_volume.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

namespace vislab::app {

ShadertoyView::ShadertoyView(std::string shaderRoot)
    : root_(std::move(shaderRoot)),
      inspectProgram_(
          "pass inspector", root_,
          {{GL_VERTEX_SHADER, "shaders/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "shaders/pass_inspect.frag"}}) {}

ShadertoyView::~ShadertoyView() {
  if (!watcher_) return;
  if (program_) watcher_->unwatch(program_.get());
  for (auto& p : passes_)
    if (p.program) watcher_->unwatch(p.program.get());
  if (cube_.program) watcher_->unwatch(cube_.program.get());
  if (sound_) watcher_->unwatch(sound_.get());
}

void ShadertoyView::setFile(const std::string& path, gl::ShaderWatcher& watcher, double now) {
  if (program_) watcher.unwatch(program_.get());
  watcher_ = &watcher;
  file_ = path;
  prologBase_ = gl::fileReaderUnder(root_)("shaders/shadertoy_prolog.glsl").value_or("#version 330 core\n");
  // The file's channel hints decide the sampler types of unbound channels before the first build.
  hints_ = glsl::parseChannelHints(gl::fileReaderUnder(root_)(path).value_or(""));
  for (const auto& [k, name] : hints_)
    if (channels_[k].source == ChannelSource::None) channelSourceFromName(name, channels_[k].source);
  program_ = std::make_unique<gl::Program>(
      "shadertoy", root_,
      std::vector<gl::ShaderStage>{{GL_VERTEX_SHADER, "shaders/fullscreen.vert"}, {GL_FRAGMENT_SHADER, path}},
      prologFor(channels_));
  watcher.watch(program_.get(), now);
}

std::string ShadertoyView::prologFor(const std::array<ChannelSettings, 4>& channels, PassKind kind) const {
  return passProlog(prologBase_, channels, kind);
}

// A pass's program for its file, watched for hot reload (built at once where the view has no watcher).
std::unique_ptr<gl::Program> ShadertoyView::passProgram(const std::string& name, const std::string& file,
                                                        const std::string& prolog) {
  auto program = std::make_unique<gl::Program>(
      name, root_,
      std::vector<gl::ShaderStage>{{GL_VERTEX_SHADER, "shaders/fullscreen.vert"}, {GL_FRAGMENT_SHADER, file}}, prolog);
  if (watcher_)
    watcher_->watch(program.get(), 0.0);
  else
    program->rebuild();
  return program;
}

namespace {
// PNG by the core's reader; JPEG (most of shadertoy.com's textures) and the other formats stb_image reads.
io::Image decodeImage(const std::string& path) {
  const auto bytes = io::readFileBytes(path);
  if (io::detail::extensionOf(path) == ".png") return io::decodePng(bytes, path);
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &n, 4);
  if (!px) throw Error(path, std::string("cannot decode the image: ") + stbi_failure_reason());
  io::Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(px, px + static_cast<size_t>(w) * h * 4);
  stbi_image_free(px);
  return img;
}

// RGBA rows (row 0 at the top) in GL's order, row 0 at the bottom: with vflip the last row goes first, so the picture
// appears upright as on shadertoy.com.
std::vector<uint8_t> rowsForGl(const std::vector<uint8_t>& rgba, int w, int h, bool vflip) {
  std::vector<uint8_t> out(rgba.size());
  const size_t row = static_cast<size_t>(w) * 4;
  for (int y = 0; y < h; ++y)
    std::copy_n(&rgba[static_cast<size_t>(vflip ? h - 1 - y : y) * row], row, &out[static_cast<size_t>(y) * row]);
  return out;
}
}  // namespace

const audio::Sound* ShadertoyView::soundOf(const std::string& path) {
  if (auto it = sounds_.find(path); it != sounds_.end()) return &it->second;
  if (imageErrors_.count(path)) return nullptr;
  try {
    return &(sounds_[path] = video::readSound(path));
  } catch (const std::exception& e) {
    imageErrors_[path] = e.what();  // reported with the channels' other problems
    return nullptr;
  }
}

const audio::Sound* ShadertoyView::playingSound(const ShadertoySettings& s) {
  for (const auto& c : s.channels)
    if (c.source == ChannelSource::Audio && !c.file.empty())
      if (const audio::Sound* sound = soundOf(c.file)) return sound;
  return nullptr;
}

namespace {
// A volume as a one-channel float 3D texture, its value range mapped to 0..1 (what a volume channel reads).
void uploadOverRange(gl::Texture& tex, const volume::Volume& v) {
  const float lo = v.minValue, span = v.maxValue > lo ? v.maxValue - lo : 1.0f;
  std::vector<float> f(v.voxelCount());
  for (size_t i = 0; i < f.size(); ++i) f[i] = (v.value(i) - lo) / span;
  tex.upload(v.dims.x, v.dims.y, v.dims.z, GL_R32F, GL_RED, GL_FLOAT, f.data());
}
}  // namespace

// A volume channel's own file as a 3D texture: shadertoy.com's .bin volumes with their 1-4 channels, any other
// volume the lab reads as one channel over its value range (as the lab's loaded volume is bound).
gl::Texture* ShadertoyView::volumeFileTexture(const std::string& path) {
  const std::string key = "volume|" + path;
  if (auto it = images_.find(key); it != images_.end()) return it->second.get();
  if (imageErrors_.count(key)) return nullptr;
  try {
    auto tex = std::make_unique<gl::Texture>(GL_TEXTURE_3D);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of 1-3 byte texels
    if (io::detail::extensionOf(path) == ".bin") {
      const io::ChannelVolume v = io::readShadertoyVolume(path);
      static constexpr GLenum kFormats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
      static constexpr GLenum kBytes[] = {GL_R8, GL_RG8, GL_RGB8, GL_RGBA8};
      static constexpr GLenum kFloats[] = {GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F};
      const int k = v.channels - 1;
      tex->upload(v.dims.x, v.dims.y, v.dims.z, v.isFloat ? kFloats[k] : kBytes[k], kFormats[k],
                  v.isFloat ? GL_FLOAT : GL_UNSIGNED_BYTE,
                  v.isFloat ? static_cast<const void*>(v.floats.data()) : v.bytes.data());
    } else {
      uploadOverRange(*tex, io::readVolume(path));
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    return (images_[key] = std::move(tex)).get();
  } catch (const std::exception& e) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    imageErrors_[key] = e.what();  // reported with the channels' other problems
    return nullptr;
  }
}

gl::Texture* ShadertoyView::imageTexture(const ChannelSettings& c) {
  const std::string key = c.file + (c.vflip ? "|flip" : "|");
  if (auto it = images_.find(key); it != images_.end()) return it->second.get();
  if (imageErrors_.count(key)) return nullptr;
  try {
    const auto img = decodeImage(c.file);
    const std::vector<uint8_t> rgba = rowsForGl(img.rgba, img.width, img.height, c.vflip);
    auto tex = std::make_unique<gl::Texture>(GL_TEXTURE_2D);
    tex->upload(img.width, img.height, 1, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    return (images_[key] = std::move(tex)).get();
  } catch (const std::exception& e) {
    imageErrors_[key] = e.what();
    return nullptr;
  }
}

// A video channel's frame at this frame's ShaderToy time (the video looping), flipped as the sampler says.
GLuint ShadertoyView::videoTexture(const ChannelSettings& c, glm::vec3& size) {
  if (imageErrors_.count(c.file)) return 0;
  auto& reader = videos_[c.file];
  try {
    if (!reader) reader = std::make_unique<video::VideoReader>(c.file);
    const int w = reader->width(), h = reader->height();
    const std::vector<uint8_t> px = rowsForGl(reader->frameAt(frameTime_), w, h, c.vflip);
    auto& tex = videoTextures_[c.file];
    if (!tex) tex = std::make_unique<gl::Texture>(GL_TEXTURE_2D);
    tex->upload(w, h, 1, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    size = glm::vec3(w, h, 1);
    return tex->id();
  } catch (const std::exception& e) {
    imageErrors_[c.file] = e.what();
    videos_.erase(c.file);
    return 0;
  }
}

// The six faces of a cubemap channel: one cross picture, or six files (glsl/cubemap.h), each uploaded first row
// first as a cube map takes them (no flip).
gl::Texture* ShadertoyView::cubemapTexture(const ChannelSettings& c) {
  const std::string key = "cube|" + c.file;
  if (auto it = images_.find(key); it != images_.end()) return it->second.get();
  if (imageErrors_.count(key)) return nullptr;
  try {
    glsl::CubeFaces faces;
    const auto files = glsl::cubeFaceFiles(c.file);
    if (files[0].empty())
      faces = glsl::cubeFacesOfCross(decodeImage(c.file), c.file);
    else
      for (int f = 0; f < glsl::kCubeFaces; ++f) faces[f] = decodeImage(files[f]);
    for (int f = 0; f < glsl::kCubeFaces; ++f)
      if (faces[f].width != faces[0].width || faces[f].height != faces[0].width)
        throw Error(files[0].empty() ? c.file : files[f], std::string("cubemap face ") + glsl::kCubeFaceNames[f] +
                                                              " is not a square of the first face's size");
    auto tex = std::make_unique<gl::Texture>(GL_TEXTURE_CUBE_MAP);
    for (int f = 0; f < glsl::kCubeFaces; ++f)
      tex->uploadFace(f, faces[f].width, faces[f].height, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, faces[f].rgba.data());
    return (images_[key] = std::move(tex)).get();
  } catch (const std::exception& e) {
    imageErrors_[key] = e.what();
    return nullptr;
  }
}

// The texture channel c reads (uploaded when it comes from the lab's data), its target and size; 0 for none.
GLuint ShadertoyView::channelTexture(const ChannelSettings& c, const ChannelInputs& in, GLenum& target,
                                     glm::vec3& size) {
  GLuint id = 0;
  switch (c.source) {
    case ChannelSource::Image:
      if (gl::Texture* t = imageTexture(c)) id = t->id(), size = glm::vec3(t->size().x, t->size().y, 1);
      break;
    case ChannelSource::Colormap:
      if (in.colormap && !in.colormap->empty()) {
        std::vector<glm::vec4> px;
        for (const auto& rgb : *in.colormap) px.emplace_back(rgb.r, rgb.g, rgb.b, 1.0f);
        colormapTex_.upload(static_cast<int>(px.size()), 1, 1, GL_RGBA32F, GL_RGBA, GL_FLOAT, px.data());
        id = colormapTex_.id(), size = glm::vec3(px.size(), 1, 1);
      }
      break;
    case ChannelSource::Field:
      if (in.field && !in.field->empty()) {
        const float span = in.fieldMax > in.fieldMin ? in.fieldMax - in.fieldMin : 1.0f;
        std::vector<float> v(in.field->data.size());
        for (size_t i = 0; i < v.size(); ++i) v[i] = (in.field->data[i] - in.fieldMin) / span;
        fieldTex_.upload(in.field->width, in.field->height, 1, GL_R32F, GL_RED, GL_FLOAT, v.data());
        id = fieldTex_.id(), size = glm::vec3(in.field->width, in.field->height, 1);
      }
      break;
    case ChannelSource::Volume:
      target = GL_TEXTURE_3D;
      if (!c.file.empty()) {  // its own file (a shadertoy.com volume), else the lab's loaded volume
        if (gl::Texture* t = volumeFileTexture(c.file)) id = t->id(), size = glm::vec3(t->size());
      } else if (in.volume && !in.volume->empty()) {
        if (in.volume != uploadedVolume_ || volumeTex_.size() != in.volume->dims) {
          uploadOverRange(volumeTex_, *in.volume);
          uploadedVolume_ = in.volume;
        }
        id = volumeTex_.id(), size = glm::vec3(in.volume->dims);
      }
      break;
    case ChannelSource::BufferA:
    case ChannelSource::BufferB:
    case ChannelSource::BufferC:
    case ChannelSource::BufferD: {
      const Pass& src = passes_[static_cast<int>(c.source) - static_cast<int>(ChannelSource::BufferA)];
      if (src.front) id = src.front->colorTexture(), size = glm::vec3(src.front->width(), src.front->height(), 1);
      break;
    }
    case ChannelSource::Keyboard:
      if (in.keyboard) {
        keyboardTex_.upload(256, 3, 1, GL_R8, GL_RED, GL_UNSIGNED_BYTE, in.keyboard);
        id = keyboardTex_.id(), size = glm::vec3(256, 3, 1);
      }
      break;
    case ChannelSource::Audio:
      if (const audio::Sound* sound = soundOf(c.file)) {  // spectrum and waveform at this frame's time
        const auto texels = audio::musicTexture(*sound, frameTime_);
        audioTex_.upload(512, 2, 1, GL_R8, GL_RED, GL_UNSIGNED_BYTE, texels.data());
        id = audioTex_.id(), size = glm::vec3(512, 2, 1);
      }
      break;
    case ChannelSource::Cubemap:
      target = GL_TEXTURE_CUBE_MAP;
      if (gl::Texture* t = cubemapTexture(c)) id = t->id(), size = glm::vec3(t->size().x, t->size().y, 1);
      break;
    case ChannelSource::CubeA:
      target = GL_TEXTURE_CUBE_MAP;
      if (cube_.front) id = cube_.front->texture(), size = glm::vec3(cube_.front->size(), cube_.front->size(), 1);
      break;
    case ChannelSource::Video:
      id = videoTexture(c, size);
      break;
    case ChannelSource::None:
      break;
  }
  return id;
}

void ShadertoyView::bindChannels(const gl::Program& p, const std::array<ChannelSettings, 4>& channels,
                                 const ChannelInputs& in) {
  glm::vec3 res[4] = {};
  for (int k = 0; k < 4; ++k) {
    const ChannelSettings& c = channels[k];
    glActiveTexture(GL_TEXTURE0 + k);  // before any upload: an upload binds to the active unit
    GLenum target = GL_TEXTURE_2D;
    glm::vec3 size(0.0f);
    const GLuint id = channelTexture(c, in, target, size);
    glActiveTexture(GL_TEXTURE0 + k);
    glBindTexture(target, id);
    if (id) {
      // ShaderToy's sampler settings, on the texture itself.
      const GLint wrap = c.repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
      glTexParameteri(target, GL_TEXTURE_WRAP_S, wrap);
      glTexParameteri(target, GL_TEXTURE_WRAP_T, wrap);
      if (target != GL_TEXTURE_2D) glTexParameteri(target, GL_TEXTURE_WRAP_R, wrap);
      const bool mip = c.filter == ChannelFilter::Mipmap;
      if (mip) glGenerateMipmap(target);
      glTexParameteri(target, GL_TEXTURE_MIN_FILTER,
                      mip                                  ? GL_LINEAR_MIPMAP_LINEAR
                      : c.filter == ChannelFilter::Nearest ? GL_NEAREST
                                                           : GL_LINEAR);
      glTexParameteri(target, GL_TEXTURE_MAG_FILTER, c.filter == ChannelFilter::Nearest ? GL_NEAREST : GL_LINEAR);
    }
    p.set(("iChannel" + std::to_string(k)).c_str(), k);
    res[k] = size;
  }
  glActiveTexture(GL_TEXTURE0);
  const GLint loc = p.location("iChannelResolution");
  if (loc >= 0) glUniform3fv(loc, 4, &res[0].x);
}

std::string ShadertoyView::passErrors() const {
  std::string out;
  for (int i = 0; i < 4; ++i)
    if (passes_[i].program && !passes_[i].program->error().empty())
      out += std::string("Buffer ") + static_cast<char>('A' + i) + ": " + passes_[i].program->error() + "\n";
  if (cube_.program && !cube_.program->error().empty()) out += "Cube A: " + cube_.program->error() + "\n";
  if (sound_ && !sound_->error().empty()) out += "Sound: " + sound_->error() + "\n";
  for (const auto& [key, why] : imageErrors_) out += "iChannel image: " + why + "\n";
  return out;
}

const std::vector<glsl::Annotation>& ShadertoyView::annotations() {
  if (program_ && program_->contentHash() != annotatedHash_) {
    annotatedHash_ = program_->contentHash();
    const auto src = glsl::assemble(file_, "shaders", "", gl::fileReaderUnder(root_));
    annotations_ = src.error.empty() ? glsl::parseAnnotations(src.text) : std::vector<glsl::Annotation>{};
  }
  return annotations_;
}

bool ShadertoyView::inspect(glm::vec2 px, glm::vec4& rgba) const {
  const int x = static_cast<int>(px.x), y = fbo_.height() - 1 - static_cast<int>(px.y);
  if (x < 0 || y < 0 || x >= fbo_.width() || y >= fbo_.height()) return false;
  unsigned char p[4] = {};
  fbo_.bind();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  gl::Framebuffer::unbind();
  rgba = glm::vec4(p[0], p[1], p[2], p[3]);
  return true;
}

std::vector<ShadertoyView::PassValue> ShadertoyView::passValues(glm::vec2 px) const {
  std::vector<PassValue> out;
  auto read = [&](const gl::Framebuffer& f, const std::string& name) {
    const int x = static_cast<int>(px.x), y = f.height() - 1 - static_cast<int>(px.y);
    if (x < 0 || y < 0 || x >= f.width() || y >= f.height()) return;
    glm::vec4 v(0.0f);
    f.bind();
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_FLOAT, &v.x);
    out.push_back({name, v});
  };
  read(fbo_, "Image");
  for (int i = 0; i < 4; ++i)
    if (passes_[i].front && passes_[i].program && passes_[i].program->valid())
      read(*passes_[i].front, std::string("Buffer ") + static_cast<char>('A' + i));
  gl::Framebuffer::unbind();
  return out;
}

namespace {
// Counts the shown pass's invalid pixels on the CPU (the same tests the shader marks with).
ShadertoyView::InvalidCounts countInvalid(const gl::Framebuffer& f) {
  ShadertoyView::InvalidCounts n;
  std::vector<float> px(static_cast<size_t>(f.width()) * f.height() * 4);
  f.bind();
  glReadPixels(0, 0, f.width(), f.height(), GL_RGBA, GL_FLOAT, px.data());
  for (size_t i = 0; i < px.size(); i += 4) {
    bool nan = false, inf = false, below = false, above = false;
    for (int c = 0; c < 4; ++c) {
      n.nanIn[c] += std::isnan(px[i + c]);
      nan |= std::isnan(px[i + c]);
      inf |= std::isinf(px[i + c]);
      below |= c < 3 && px[i + c] < 0.0f;
      above |= c < 3 && px[i + c] > 1.0f;
    }
    n.nan += nan;
    n.inf += !nan && inf;
    n.below += !nan && !inf && below;
    n.above += !nan && !inf && !below && above;
  }
  return n;
}
}  // namespace

ShadertoyView::NonFinite ShadertoyView::nonFinitePixels(const ShadertoySettings& s) const {
  InvalidCounts c = countInvalid(fbo_);
  NonFinite out{c.nan + c.inf, c.nanIn};
  size_t& n = out.pixels;
  for (int i = 0; i < 4; ++i)
    if (s.buffers[i].enabled && passes_[i].front) {
      c = countInvalid(*passes_[i].front);
      n += c.nan + c.inf;
    }
  if (s.cubeA.enabled && cube_.front)
    for (int f = 0; f < glsl::kCubeFaces; ++f)
      for (float v : cube_.front->readFace(f)) n += !std::isfinite(v);  // counts values, not pixels: any is a fault
  gl::Framebuffer::unbind();
  return out;
}

void ShadertoyView::drawInspector(const ShadertoySettings& s, int w, int h) {
  const int k = std::clamp(s.shownPass, 0, 4);
  const gl::Framebuffer* src = k == 0 ? &fbo_ : passes_[k - 1].front.get();
  inspecting_ = (k != 0 || s.markInvalid) && src && inspectProgram_.valid();
  counts_ = {};
  if (!inspecting_) return;
  if (s.markInvalid) counts_ = countInvalid(*src);
  shown_.resize(w, h);
  shown_.bind();
  inspectProgram_.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, src->colorTexture());
  inspectProgram_.set("src", 0);
  inspectProgram_.set("mark", s.markInvalid ? 1 : 0);
  pass_.draw();
  gl::Framebuffer::unbind();
}

void ShadertoyView::updateWebglNotes(const ShadertoySettings& s) {
  // Found again when the passes' files or any program's text changed.
  const std::vector<std::string> files = passFiles(s);
  size_t hash = files.size();
  for (const auto& file : files) hash = hash * 1000003u ^ std::hash<std::string>{}(file);
  for (const gl::Program* p : {program_.get(), passes_[0].program.get(), passes_[1].program.get(),
                               passes_[2].program.get(), passes_[3].program.get(), cube_.program.get(), sound_.get()})
    hash = hash * 1000003u ^ (p ? p->contentHash() : 0);
  if (hash == webglHash_) return;
  webglHash_ = hash;
  webglLines_.clear();
  for (const auto& file : files) {
    for (const auto& d : glsl::webglDifferences(gl::fileReaderUnder(root_)(file).value_or(""))) {
      webglLines_.push_back(file + ":" + std::to_string(d.line) + ": note: " + d.message);
      if (watcher_) watcher_->note("WebGL differences", webglLines_.back(), frameTime_);
    }
  }
}

std::string ShadertoyView::generatedSource() const {
  if (!program_ || program_->sources().size() < 2) return {};
  return program_->sources()[1].text;
}

void ShadertoyView::setFrameUniforms(const gl::Program& P, int w, int h, float time, float dt, int frame) const {
  P.set("iResolution", glm::vec3(w, h, 1.0f));
  P.set("iTime", time);
  P.set("iTimeDelta", dt);
  P.set("iFrame", frame);
  P.set("iFrameRate", dt > 0.0f ? 1.0f / dt : 60.0f);
  P.set("iMouse", clock_.mouse());
  const std::time_t t = std::time(nullptr);
  std::tm lt{};
  localtime_r(&t, &lt);
  P.set("iDate", glm::vec4(lt.tm_year + 1900, lt.tm_mon, lt.tm_mday, lt.tm_hour * 3600 + lt.tm_min * 60 + lt.tm_sec));
  P.set("iSampleRate", 44100.0f);
}

// Buffer pass i's program for its file (made, and watched, when the file changes) and its two float targets
// (cleared to black at a new size). False while the program does not build.
bool ShadertoyView::preparePass(int i, const BufferPass& b, int w, int h) {
  Pass& pass = passes_[i];
  if (!pass.program || pass.file != b.file) {
    if (pass.program && watcher_) watcher_->unwatch(pass.program.get());
    pass.file = b.file;
    pass.program = passProgram(std::string("buffer ") + static_cast<char>('A' + i), b.file,
                               prologFor(b.channels, PassKind::Buffer));
  }
  pass.program->setProlog(prologFor(b.channels, PassKind::Buffer));
  if (!pass.front || !pass.back) {  // new targets start from black
    pass.front = std::make_unique<gl::Framebuffer>(GL_RGBA32F);
    pass.back = std::make_unique<gl::Framebuffer>(GL_RGBA32F);
    for (auto* f : {pass.front.get(), pass.back.get()}) {
      f->resize(w, h);
      f->bind();
      glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
      glClear(GL_COLOR_BUFFER_BIT);
    }
  }
  // A new size keeps what the buffer holds (the window's first layout resizes the view after frame 0, whose writes
  // a buffer that initialises itself at iFrame 0 needs).
  for (auto* f : {pass.front.get(), pass.back.get()}) f->resizeKeeping(w, h);
  return pass.program->valid();
}

// Cube A's program for its file and its two cube targets at the settings' size. False while it does not build.
bool ShadertoyView::prepareCube(const ShadertoySettings& s) {
  const BufferPass& b = s.cubeA;
  if (!cube_.program || cube_.file != b.file) {
    if (cube_.program && watcher_) watcher_->unwatch(cube_.program.get());
    cube_.file = b.file;
    cube_.program = passProgram("cube A", b.file, prologFor(b.channels, PassKind::Cube));
  }
  cube_.program->setProlog(prologFor(b.channels, PassKind::Cube));
  if (!cube_.front) cube_.front = std::make_unique<gl::CubeTarget>();
  if (!cube_.back) cube_.back = std::make_unique<gl::CubeTarget>();
  const int n = std::clamp(s.cubeSize, 16, 2048);
  cube_.front->resize(n);
  cube_.back->resize(n);
  return cube_.program->valid();
}

// The sound pass is built for its errors only (nothing plays it). shadertoy.com's mainSound takes (int samp, float
// time) today and (float time) in older shaders: the prolog declares the form the file uses.
void ShadertoyView::compileSound(const std::string& file) {
  if (file == soundFile_ && (sound_ || file.empty())) return;
  if (sound_ && watcher_) watcher_->unwatch(sound_.get());
  sound_.reset();
  soundFile_ = file;
  if (file.empty()) return;
  const std::string text = gl::fileReaderUnder(root_)(file).value_or("");
  sound_ = passProgram("sound", file, passProlog(prologBase_, {}, PassKind::Sound, text));
}

// Cube A's six faces (+x .. -z), each a fullscreen pass whose rays leave the cube's centre through its texels; the
// pass reads its own previous faces, as shadertoy.com's does.
void ShadertoyView::drawCube(const ShadertoySettings& s, float time, float dt, int frame, const ChannelInputs& inputs) {
  if (!s.cubeA.enabled || s.cubeA.file.empty() || !prepareCube(s)) return;
  const gl::Program& P = *cube_.program;
  P.use();
  const int n = cube_.back->size();
  setFrameUniforms(P, n, n, time, dt, frame);
  bindChannels(P, s.cubeA.channels, inputs);
  for (int f = 0; f < glsl::kCubeFaces; ++f) {
    cube_.back->bindFace(f);
    P.set("vislabCubeFace", glsl::cubeFaceBasis(f));
    pass_.draw();
  }
  gl::Framebuffer::unbind();
  std::swap(cube_.front, cube_.back);
}

// Annotated uniforms: the panel's values, else the annotation's defaults; @setting ones the render settings'.
void ShadertoyView::setAnnotatedUniforms(const gl::Program& P, const ShadertoySettings& s,
                                         const render::RenderSettings* r) {
  for (const auto& a : annotations()) {
    if (a.kind == glsl::AnnotationKind::Toggle || (a.kind == glsl::AnnotationKind::Setting && a.type == "define"))
      continue;
    const auto it = s.uniforms.find(a.name);
    const std::vector<float> bound =
        a.kind == glsl::AnnotationKind::Setting && r ? settingUniform(a, *r) : std::vector<float>{};
    const std::vector<float>& v = a.kind == glsl::AnnotationKind::Setting ? bound
                                  : it != s.uniforms.end()                ? it->second
                                                                          : a.defaults;
    if (v.empty()) continue;
    const GLint loc = P.location(a.name.c_str());
    if (loc < 0) continue;
    if (a.type == "int")
      glUniform1i(loc, static_cast<int>(v[0]));
    else if (a.type == "float")
      glUniform1f(loc, v[0]);
    else if (a.type == "vec2" && v.size() >= 2)
      glUniform2f(loc, v[0], v[1]);
    else if (a.type == "vec3" && v.size() >= 3)
      glUniform3f(loc, v[0], v[1], v[2]);
    else if (a.type == "vec4" && v.size() >= 4)
      glUniform4f(loc, v[0], v[1], v[2], v[3]);
  }
}

void ShadertoyView::render(int w, int h, float time, float dt, const ViewInput& in, const ShadertoySettings& s,
                           const ChannelInputs& inputs) {
  const ShadertoyClock::Frame f = clock_.begin(time);
  if (f.reset) {  // the clock set back (Reset, a session): frame 0, the buffers recreated black
    for (Pass& p : passes_) p.front.reset(), p.back.reset();
    cube_.front.reset();
    cube_.back.reset();
  }
  const int frame = f.frame;
  clock_.updateMouse(in, h);
  frameTime_ = time;
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // cubemap lookups filter across face edges, as WebGL 2 does
  // Buffer A..D in order: a buffer reads the others' latest output (this frame's for those already drawn)
  // and its own previous frame, as ShaderToy does.
  for (int i : bufferPasses(s)) {
    const BufferPass& b = s.buffers[i];
    if (!preparePass(i, b, w, h)) continue;
    Pass& pass = passes_[i];
    pass.back->bind();
    pass.program->use();
    setFrameUniforms(*pass.program, w, h, time, dt, frame);
    bindChannels(*pass.program, b.channels, inputs);
    pass_.draw();
    std::swap(pass.front, pass.back);
  }
  drawCube(s, time, dt, frame, inputs);
  compileSound(s.soundFile);
  updateWebglNotes(s);
  fbo_.resize(w, h);
  fbo_.bind();
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (program_) setChannels(s.channels);
  if (!program_ || !program_->valid()) {
    gl::Framebuffer::unbind();
    drawInspector(s, w, h);  // a buffer can still be inspected
    return;
  }
  const auto& P = *program_;
  P.use();
  setFrameUniforms(P, w, h, time, dt, frame);
  bindChannels(P, s.channels, inputs);
  setAnnotatedUniforms(P, s, inputs.render);
  pass_.draw();
  gl::Framebuffer::unbind();
  drawInspector(s, w, h);
}

}  // namespace vislab::app
