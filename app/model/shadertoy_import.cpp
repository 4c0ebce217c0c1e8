#include "model/shadertoy_import.h"

#include <cctype>
#include <filesystem>

#include "settings/user_path.h"
#include "vislab/glsl/shadertoy_json.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"
#include "vislab/io/shadertoy_volume.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

namespace vislab::app {

namespace fs = std::filesystem;

namespace {
std::string slug(const std::string& name) {
  std::string s;
  for (char c : name) s += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '_';
  return s.empty() ? "pass" : s;
}

// A 64 x 64 checkerboard of 8-pixel squares: what a missing texture reads.
std::string checkerboard(const std::string& folder) {
  const std::string path = folder + "/missing_texture.png";
  std::vector<uint8_t> px(64 * 64 * 4);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const uint8_t v = ((x / 8 + y / 8) % 2) ? 200 : 60;
      uint8_t* p = &px[(static_cast<size_t>(y) * 64 + x) * 4];
      p[0] = p[1] = p[2] = v;
      p[3] = 255;
    }
  io::writePng(path, 64, 64, 4, px.data());
  return path;
}

// A 32^3 RGBA noise volume (a hash of the texel), what a missing shadertoy.com volume reads: its own Noise3D inputs
// are noise of this size, so a shader that samples one runs much as it does there.
std::string noiseVolume(const std::string& folder) {
  const std::string path = folder + "/missing_volume.bin";
  io::ChannelVolume v;
  v.dims = glm::ivec3(32);
  v.channels = 4;
  v.bytes.resize(32 * 32 * 32 * 4);
  uint32_t h = 2166136261u;
  for (auto& b : v.bytes) {  // FNV-style mixing: deterministic, evenly spread
    h = (h ^ 0x9e3779b9u) * 16777619u;
    h ^= h >> 15;
    b = static_cast<uint8_t>(h >> 24);
  }
  const auto bytes = io::shadertoyVolumeBytes(v);
  io::writeFileAtomic(path, bytes.data(), bytes.size());
  return path;
}

struct Context {
  const glsl::ShadertoyShader& shader;
  std::vector<std::string> mediaDirs;
  std::string folder;
  std::vector<std::string>& notes;
};

// The media folder's file of an input's src (by its file name: the site names them /media/a/<hash>.<ext>), or "".
std::string inMedia(const std::string& src, const Context& c) {
  const std::string file = fs::path(src).filename().string();
  for (const auto& d : c.mediaDirs)
    if (!file.empty() && fs::exists(d + "/" + file)) return d + "/" + file;
  return "";
}

// A cubemap input: Cube A's output (shadertoy.com's id 4dX3Rr, or its preview picture), else a cube from the media
// folder (the file and its name_1 .. name_5, or a cross); a checkerboard on every face where it is missing.
ChannelSettings cubemapChannel(const glsl::ShadertoyInput& in, ChannelSettings ch, const std::string& where,
                               Context& c) {
  if (in.id == "4dX3Rr" || in.src.find("previz/cubemap") != std::string::npos) {
    ch.source = ChannelSource::CubeA;
    return ch;
  }
  ch.source = ChannelSource::Cubemap;
  if (ch.file = inMedia(in.src, c); !ch.file.empty()) return ch;
  c.notes.push_back(where + "cubemap " + in.src + " is not in the media folder (" + c.mediaDirs.front() +
                    "; its six faces are name, name_1 .. name_5): a checkerboard on every face");
  ch.file = checkerboard(c.folder);
  return ch;
}

ChannelSettings channelOf(const glsl::ShadertoyInput& in, const std::string& pass, Context& c) {
  ChannelSettings ch;
  ch.filter = in.filter == "nearest"  ? ChannelFilter::Nearest
              : in.filter == "linear" ? ChannelFilter::Linear
                                      : ChannelFilter::Mipmap;
  ch.repeat = in.wrap == "repeat";
  ch.vflip = in.vflip;
  const std::string where = "pass " + pass + ": iChannel" + std::to_string(in.channel) + ": ";
  if (in.ctype == "buffer") {
    int k = glsl::shadertoyBufferIndex(in.id, in.src);
    for (const auto& p : c.shader.passes)
      if (k < 0 && p.type == "buffer" && !in.id.empty() && p.outputId == in.id) k = p.buffer;
    if (k < 0) {
      c.notes.push_back(where + "a buffer input that names no Buffer A..D (id " + in.id + "): unbound");
      return ch;
    }
    ch.source = static_cast<ChannelSource>(static_cast<int>(ChannelSource::BufferA) + k);
    return ch;
  }
  if (in.ctype == "texture" || in.ctype == "video") {
    const std::string file = fs::path(in.src).filename().string();
    for (const auto& d : c.mediaDirs)
      if (!file.empty() && fs::exists(d + "/" + file)) {
        ch.source = in.ctype == "video" ? ChannelSource::Video : ChannelSource::Image;
        ch.file = d + "/" + file;
        return ch;
      }
    c.notes.push_back(where + in.src + " is not in the media folder (" + c.mediaDirs.front() + "): a checkerboard");
    ch.source = ChannelSource::Image;
    ch.file = checkerboard(c.folder);
    return ch;
  }
  if (in.ctype == "cubemap") return cubemapChannel(in, ch, where, c);
  if (in.ctype == "volume") {  // the site's 3D textures: its .bin files in the media folder, a sampler3D
    ch.source = ChannelSource::Volume;
    if (ch.file = inMedia(in.src, c); !ch.file.empty()) return ch;
    c.notes.push_back(where + "volume " + in.src + " is not in the media folder (" + c.mediaDirs.front() +
                      "): a 32^3 RGBA noise volume stands in");
    ch.file = noiseVolume(c.folder);
    return ch;
  }
  if (in.ctype == "music" || in.ctype == "musicstream" || in.ctype == "mic") {
    // The file itself (the site's MP3 / OGG, decoded by FFmpeg), else a WAV or FLAC of the same name.
    const fs::path file = fs::path(in.src).filename();
    std::vector<fs::path> names = {file};
    for (const char* ext : {".wav", ".flac", ".ogg", ".mp3"}) names.push_back(fs::path(file).replace_extension(ext));
    for (const auto& d : c.mediaDirs)
      for (const auto& f : names)
        if (!file.empty() && fs::is_regular_file(d + "/" + f.string()))
          return {ChannelSource::Audio, d + "/" + f.string(), ChannelFilter::Nearest};
    c.notes.push_back(where + in.ctype + " input " + (in.src.empty() ? "" : in.src + " ") +
                      "is not in the media folder (" + c.mediaDirs.front() +
                      "): put it there or bind a sound with --ichannel" + std::to_string(in.channel) +
                      " audio:FILE; unbound");
    return ch;
  }
  if (in.ctype == "keyboard") {
    ch.source = ChannelSource::Keyboard;
    ch.filter = ChannelFilter::Nearest;
    return ch;
  }
  c.notes.push_back(where + (in.ctype.empty() ? std::string("an input without a type (null ctype): unbound")
                                              : in.ctype + " input is not supported yet: unbound"));
  return ch;
}

std::array<ChannelSettings, 4> channelsOf(const glsl::ShadertoyPass& p, Context& c) {
  std::array<ChannelSettings, 4> out{};
  for (const auto& in : p.inputs)
    if (in.channel >= 0 && in.channel < 4) out[in.channel] = channelOf(in, p.name, c);
  return out;
}

std::string writePass(const glsl::ShadertoyPass& p, const glsl::ShadertoyPass* common, const std::string& folder) {
  const std::string path = folder + "/" + slug(p.name.empty() ? p.type : p.name) + ".glsl";
  const std::string text = (common ? common->code + "\n" : std::string()) + p.code + "\n";
  io::writeFileAtomic(path, text.data(), text.size());
  return path;
}
}  // namespace

ShadertoyImport importShadertoy(const std::string& jsonPath, const std::string& mediaDir, int index,
                                const ShadertoySettings& base) {
  const auto bytes = io::readFileBytes(jsonPath);
  const auto shaders = glsl::parseShadertoyJson(std::string(bytes.begin(), bytes.end()), jsonPath);
  if (index < 0 || index >= static_cast<int>(shaders.size()))
    throw Error(jsonPath, "has " + std::to_string(shaders.size()) + " shaders; no number " + std::to_string(index));
  const glsl::ShadertoyShader& sh = shaders[index];
  ShadertoyImport r;
  const fs::path json(jsonPath);
  r.folder = (json.parent_path() / (json.stem().string() + ".passes")).string();
  std::error_code ec;
  fs::create_directories(r.folder, ec);
  if (ec) throw Error(r.folder, "cannot create the folder for the passes: " + ec.message());
  const std::string dir = json.parent_path().empty() ? "." : json.parent_path().string();
  Context c{sh, {}, r.folder, r.notes};
  if (!mediaDir.empty()) c.mediaDirs.push_back(mediaDir);
  c.mediaDirs.push_back(dir + "/media");
  c.mediaDirs.push_back(dir);
  r.settings = base;
  r.settings.buffers = {};
  r.settings.cubeA = {};
  r.settings.soundFile.clear();
  const glsl::ShadertoyPass* common = sh.pass("common");
  for (const auto& p : sh.passes) {
    if (p.type == "image") {
      r.settings.file = writePass(p, common, r.folder);
      r.settings.channels = channelsOf(p, c);
    } else if (p.type == "buffer") {
      BufferPass& b = r.settings.buffers[p.buffer];
      b.enabled = true;
      b.file = writePass(p, common, r.folder);
      b.channels = channelsOf(p, c);
    } else if (p.type == "sound") {
      r.settings.soundFile = writePass(p, common, r.folder);
      r.notes.push_back("pass " + p.name +
                        ": a sound pass (mainSound) is compiled, not played (the lab has no sound "
                        "output)");
    } else if (p.type == "cubemap") {
      r.settings.cubeA.enabled = true;
      r.settings.cubeA.file = writePass(p, common, r.folder);
      r.settings.cubeA.channels = channelsOf(p, c);
    }
  }
  return r;
}

}  // namespace vislab::app

namespace vislab::app {

void applyChannelOption(int k, const std::string& spec, ShadertoySettings& s, RaycasterSettings& r) {
  const std::string what = "--ichannel" + std::to_string(k) + " " + spec;
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string path = userPath(colon == std::string::npos ? "" : spec.substr(colon + 1));
  ChannelSettings& c = s.channels[static_cast<size_t>(k)];
  auto needPath = [&] {
    if (path.empty()) throw Error(what, kind + " needs a file: " + kind + ":PATH");
  };
  if (kind == "texture") {
    needPath();
    c = {ChannelSource::Image, path};
  } else if (kind == "volume") {
    needPath();
    c = {ChannelSource::Volume};
    if (io::detail::extensionOf(path) == ".bin")
      c.file = path;  // a shadertoy.com volume: this channel's own 3D texture
    else
      r.volume = path;  // any other volume is the lab's (the ray caster shows it too)
  } else if (kind == "keyboard" || kind == "colormap" || kind == "field") {
    c = {kind == "keyboard"   ? ChannelSource::Keyboard
         : kind == "colormap" ? ChannelSource::Colormap
                              : ChannelSource::Field};
    if (kind == "keyboard") c.filter = ChannelFilter::Nearest;
  } else if (kind.size() == 8 && kind.rfind("buffer-", 0) == 0 && kind[7] >= 'a' && kind[7] <= 'd') {
    needPath();
    const int b = kind[7] - 'a';
    BufferPass& pass = s.buffers[static_cast<size_t>(b)];
    pass.enabled = true;
    pass.file = path;
    if (pass.channels[0].source == ChannelSource::None)
      pass.channels[0] = {static_cast<ChannelSource>(static_cast<int>(ChannelSource::BufferA) + b)};
    c = {static_cast<ChannelSource>(static_cast<int>(ChannelSource::BufferA) + b)};
  } else if (kind == "audio") {
    needPath();
    c = {ChannelSource::Audio, path};
    c.filter = ChannelFilter::Nearest;
  } else if (kind == "cubemap") {
    needPath();
    c = {ChannelSource::Cubemap, path};
  } else if (kind == "video") {
    needPath();
    c = {ChannelSource::Video, path};
  } else if (kind == "cube-a") {
    needPath();
    s.cubeA.enabled = true;
    s.cubeA.file = path;
    c = {ChannelSource::CubeA};
  } else {
    throw Error(what, "unknown kind '" + kind +
                          "': texture, video, volume, keyboard, audio, cubemap, colormap, field, buffer-a..buffer-d or "
                          "cube-a");
  }
}

}  // namespace vislab::app
