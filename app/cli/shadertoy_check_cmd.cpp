// vislab shadertoy-check: runs ShaderToy shaders (.glsl files, shadertoy.com exports) headless and reports, per
// shader, whether every pass compiled (errors at their lines), what could not be bound, frames with NaN or Inf
// pixels in any pass, and the time per frame.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/hidden_context.h"
#include "gl/gl.h"
#include "gl/shader_watcher.h"
#include "model/shadertoy_import.h"
#include "settings/user_path.h"
#include "views/shadertoy_view.h"
#include "vislab/color/colormap.h"
#include "vislab/glsl/keyboard.h"
#include "vislab/glsl/webgl_differences.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

namespace vislab::cli {

namespace {
struct CheckOpts {
  std::vector<std::string> paths;
  int frames = 10;
  std::string size = "320x240", media;
  std::array<std::string, 4> ichannel;
  bool json = false;
};

struct CheckResult {
  std::string file;
  bool compiled = false;
  std::vector<std::string> errors, unbound;
  std::vector<std::string> webgl;  // where shadertoy.com's WebGL would draw otherwise (notes: not failures)
  std::vector<std::string> notes;  // what the frames' NaN pixels mean (glsl::imageNanNote)
  int passes = 1, nanFrames = 0;
  double msPerFrame = 0.0;
  bool ok() const { return compiled && nanFrames == 0; }
};

bool isExport(const std::filesystem::path& p) {
  if (io::detail::extensionOf(p.string()) != ".json") return false;
  const auto bytes = io::readFileBytes(p.string());
  return std::string(bytes.begin(), bytes.end()).find("\"renderpass\"") != std::string::npos;
}

// The files to run: the paths given, folders walked (their .glsl, .frag and shadertoy.com exports), in order.
std::vector<std::string> shaderFiles(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const auto& p : paths) {
    std::error_code ec;
    if (!fs::is_directory(p, ec)) {
      if (!fs::exists(p, ec)) throw Error(p, "no such file or folder");
      out.push_back(p);
      continue;
    }
    std::vector<std::string> found;
    for (const auto& e : fs::recursive_directory_iterator(p, ec)) {
      const std::string ext = io::detail::extensionOf(e.path().string());
      if (e.is_regular_file() && (ext == ".glsl" || ext == ".frag" || (ext == ".json" && isExport(e.path()))))
        found.push_back(e.path().string());
    }
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

void addLines(const std::string& text, std::vector<std::string>& out) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
}

// The settings a file runs with: an export's passes, or the file as the image pass; then the --ichannel options.
app::ShadertoySettings settingsFor(const std::string& file, const CheckOpts& o, app::RaycasterSettings& rs,
                                   CheckResult& r) {
  app::ShadertoySettings s;
  if (io::detail::extensionOf(file) == ".json") {
    const auto imp = app::importShadertoy(app::userPath(file), o.media, 0, s);
    s = imp.settings;
    r.unbound = imp.notes;
  } else {
    s.file = app::userPath(file);  // from the working directory, not the lab's folder
  }
  for (int k = 0; k < 4; ++k)
    if (!o.ichannel[k].empty()) app::applyChannelOption(k, o.ichannel[k], s, rs);
  return s;
}

CheckResult checkOne(const std::string& file, const CheckOpts& o, int w, int h, const std::string& root) {
  CheckResult r;
  r.file = file;
  app::RaycasterSettings rs;
  app::ShadertoySettings s;
  try {
    s = settingsFor(file, o, rs, r);
  } catch (const std::exception& e) {
    r.errors.push_back(e.what());
    return r;
  }
  gl::ShaderWatcher watcher;
  app::ShadertoyView view(root);
  view.setChannels(s.channels);
  view.setFile(s.file, watcher, 0.0);
  bool hinted = false;  // what the shader's @iChannel lines ask for, where nothing is bound (as the lab does)
  for (const auto& [k, name] : view.channelHints())
    if (s.channels[k].source == app::ChannelSource::None)
      hinted = app::channelSourceFromName(name, s.channels[k].source) || hinted;
  if (hinted) {
    view.setChannels(s.channels);
    if (view.program()) view.program()->rebuild();
  }
  const std::vector<color::Rgb> colormap = color::colormapTable(color::ColormapKind::Turbo, 256);
  volume::Volume vol;
  const bool wantsVolume = std::any_of(s.channels.begin(), s.channels.end(), [](const app::ChannelSettings& c) {
    return c.source == app::ChannelSource::Volume;
  });
  if (wantsVolume) vol = io::readVolume(rs.volume);
  glsl::KeyboardState keys;
  app::ChannelInputs in;
  in.colormap = &colormap;
  in.volume = wantsVolume ? &vol : nullptr;
  in.keyboard = keys.texels.data();
  std::vector<double> times;
  std::array<size_t, 4> imageNanIn{};  // the most NaN pixels of a frame, per channel
  const float dt = 1.0f / 60.0f;
  for (int f = 0; f < o.frames && view.program() && view.program()->valid(); ++f) {
    const auto t0 = std::chrono::steady_clock::now();
    view.render(w, h, dt * static_cast<float>(f), dt, app::ViewInput{}, s, in);
    glFinish();
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    const auto bad = view.nonFinitePixels(s);
    if (bad.pixels > 0) ++r.nanFrames;
    for (size_t c = 0; c < 4; ++c) imageNanIn[c] = std::max(imageNanIn[c], bad.imageNanIn[c]);
  }
  if (const std::string note = glsl::imageNanNote(imageNanIn); !note.empty()) r.notes.push_back(note);
  if (view.program()) addLines(view.program()->error(), r.errors);
  addLines(view.passErrors(), r.errors);
  r.webgl = view.webglNotes();
  r.compiled = view.program() && view.program()->valid() && view.program()->error().empty() &&
               view.passErrors().find("Buffer ") == std::string::npos &&
               view.passErrors().find("Cube A: ") == std::string::npos &&
               view.passErrors().find("Sound: ") == std::string::npos;
  r.passes = 1 + s.cubeA.enabled + !s.soundFile.empty() +
             static_cast<int>(
                 std::count_if(s.buffers.begin(), s.buffers.end(), [](const app::BufferPass& b) { return b.enabled; }));
  if (!times.empty()) {
    std::sort(times.begin(), times.end());
    r.msPerFrame = times[times.size() / 2];
  }
  return r;
}

void report(const std::vector<CheckResult>& results, bool json) {
  if (json) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();  // the keys in the order documented
    for (const auto& r : results)
      out.push_back({{"file", r.file},
                     {"compiled", r.compiled},
                     {"errors", r.errors},
                     {"passes", r.passes},
                     {"unbound", r.unbound},
                     {"nan_frames", r.nanFrames},
                     {"ms_per_frame", r.msPerFrame},
                     {"webgl", r.webgl},
                     {"notes", r.notes}});
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  for (const auto& r : results) {
    std::printf("%s %s: %d pass%s, %s, %d frame%s with NaN/Inf, %.2f ms/frame\n", r.ok() ? "ok  " : "FAIL",
                r.file.c_str(), r.passes, r.passes == 1 ? "" : "es", r.compiled ? "compiled" : "does not compile",
                r.nanFrames, r.nanFrames == 1 ? "" : "s", r.msPerFrame);
    for (const auto& e : r.errors) std::printf("    %s\n", e.c_str());
    for (const auto& u : r.unbound) std::printf("    unbound: %s\n", u.c_str());
    for (const auto& n : r.webgl) std::printf("    webgl: %s\n", n.c_str());
    for (const auto& n : r.notes) std::printf("    note: %s\n", n.c_str());
  }
}

void runCheck(const CheckOpts& o) {
  int w = 0, h = 0;
  if (!parseSize(o.size, w, h, 1, 8192)) throw Error("--size " + o.size, "expected WxH, e.g. 320x240");
  if (o.frames < 1) throw Error("--frames", "must be >= 1");
  const auto files = shaderFiles(o.paths);
  if (files.empty()) throw Error("shadertoy-check", "no .glsl, .frag or shadertoy.com .json found");
  HiddenContext ctx("shadertoy-check");
  const char* env = std::getenv("VISLAB_ROOT");
  const std::string root = env ? env : VISLAB_SOURCE_DIR;
  std::vector<CheckResult> results;
  for (const auto& f : files) results.push_back(checkOne(f, o, w, h, root));
  report(results, o.json);
  const auto failed = std::count_if(results.begin(), results.end(), [](const CheckResult& r) { return !r.ok(); });
  if (failed)
    throw Error("shadertoy-check", std::to_string(failed) + " of " + std::to_string(results.size()) + " failed");
}
}  // namespace

void addShadertoyCheckCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<CheckOpts>();
  auto* sub = app.add_subcommand("shadertoy-check",
                                 "Run ShaderToy shaders headless and report per shader: compiled (errors at their "
                                 "lines), passes, unbound inputs, frames with NaN/Inf pixels, time per frame");
  sub->add_option("paths", o->paths, ".glsl / .frag files, shadertoy.com exports (.json), or folders of them")
      ->required();
  sub->add_option("--frames", o->frames, "frames to run each shader (default 10, at 1/60 s)");
  sub->add_option("--size", o->size, "image size WxH (default 320x240)");
  for (int k = 0; k < 4; ++k)
    sub->add_option("--ichannel" + std::to_string(k), o->ichannel[static_cast<size_t>(k)],
                    "KIND[:PATH] for the image pass's iChannel" + std::to_string(k) + " (as the lab's option)");
  sub->add_option("--media", o->media, "the textures of the exports (default: media/ next to each)");
  sub->add_flag("--json", o->json,
                "print [{\"file\", \"compiled\", \"errors\", \"passes\", \"unbound\", \"nan_frames\", "
                "\"ms_per_frame\", \"webgl\", \"notes\"}, ...]");
  sub->callback([o, &run] { run = [o] { runCheck(*o); }; });
}

}  // namespace vislab::cli
