// vislab: the lab window by default; subcommands run the same core headless.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "shell/lab.h"
#include "vislab/util/error.h"

namespace {

// The folder holding shaders/: $VISLAB_ROOT, else the source tree this binary was built from, else
// two levels above the binary (an installed layout bin/../shaders).
std::string findShaderRoot(const char* argv0) {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("VISLAB_ROOT")) return env;
  std::error_code ec;
  if (fs::exists(fs::path(VISLAB_SOURCE_DIR) / "shaders", ec)) return VISLAB_SOURCE_DIR;
  const fs::path exe = fs::weakly_canonical(fs::path(argv0), ec);
  return exe.parent_path().parent_path().string();
}

// The ShaderToy view's options: the shader or export, scripted keys, channels, media.
void addShadertoyOptions(CLI::App& app, vislab::app::LabOptions& lab) {
  app.add_option("--shadertoy", lab.shadertoy,
                 "run this mainImage() shader in the ShaderToy view, or a shadertoy.com export (.json: every pass)");
  app.add_option("--keys", lab.keys,
                 "scripted ShaderToy keys: time:keycode,... (JavaScript key codes; each event flips the key, the first "
                 "presses it), e.g. --keys 0.5:32,1.0:32; the window's keys are then not read");
  for (int k = 0; k < 4; ++k)
    app.add_option(
        "--ichannel" + std::to_string(k), lab.ichannel[static_cast<size_t>(k)],
        k ? "the same for iChannel" + std::to_string(k)
          : "bind the image pass's iChannel0 without a session: texture:IMG, video:FILE, volume:FILE (a volume, or a "
            "shadertoy.com .bin volume), keyboard, "
            "audio:FILE (WAV, FLAC, OGG, MP3), cubemap:PATH (a cross picture, six files or a folder), "
            "colormap, field, buffer-a:FILE.glsl .. buffer-d:FILE.glsl, cube-a:FILE.glsl (mainCubemap)");
  app.add_option("--media", lab.media,
                 "where a ShaderToy export's textures are (/media/a/<file> by file name; default: media/ next to it)");
}

// A view pixel "X,Y" of an option, or an error naming it.
void parsePixel(const std::string& option, const std::string& text, int& x, int& y) {
  char rest = 0;
  if (std::sscanf(text.c_str(), "%d,%d%c", &x, &y, &rest) != 2 || x < 0 || y < 0)
    throw vislab::Error(option + " " + text, "expected X,Y (a column and a row of the view, from 0)");
}

// The window's options as given: sizes, counts and the traced pixel in range, or an error naming the option.
void checkLabOptions(vislab::app::LabOptions& lab, const std::string& size, const std::string& tracePixel,
                     const std::string& probePixel) {
  if (!size.empty() && !vislab::cli::parseSize(size, lab.width, lab.height, 64, 8192))
    throw vislab::Error("--size " + size, "expected WxH with each side in 64..8192");
  if (lab.frames < 0) throw vislab::Error("--frames", "must be >= 0");
  if (!(lab.timeStep >= 0.0 && lab.timeStep < 3600.0)) throw vislab::Error("--time-step", "must be in [0, 3600)");
  if (!lab.screenshot.empty() && lab.frames == 0) lab.frames = 1;
  if (lab.screenshotScale != 1 && lab.screenshotScale != 2) throw vislab::Error("--screenshot-scale", "choose 1 or 2");
  if (lab.screenshotScale == 2) lab.screenshotView = true;
  if (!tracePixel.empty()) parsePixel("--trace-pixel", tracePixel, lab.traceX, lab.traceY), lab.tracing = true;
  if (!probePixel.empty()) parsePixel("--probe-pixel", probePixel, lab.probeX, lab.probeY), lab.probing = true;
  if (!(lab.seconds >= 0.0 && lab.seconds < 86400.0)) throw vislab::Error("--seconds", "must be in [0, 86400)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "vislab: a lab for scientific visualization (smoke, colormaps, isolines, volumes, shaders).\n"
      "Without a subcommand it opens the lab window."};
  vislab::app::LabOptions lab;
  std::string size;
  app.add_option("--session", lab.session, "open a session file (JSON)");
  app.add_option("--volume", lab.volume, "volume to load: a file or builtin:NAME");
  app.add_option("--replay", lab.replay,
                 "replay a recorded 2D series instead of the live simulation: the folder `vislab smoke --every K --out "
                 "DIR/` writes, a pattern of its files, or a (T, H, W) / (T, H, W, 2) .npy");
  app.add_option("--view", lab.view, "main view: field2d | heightplot | volume | shadertoy");
  addShadertoyOptions(app, lab);
  app.add_option("--size", size, "window size WxH (default 1280x720)");
  app.add_option("--frames", lab.frames, "render N frames, then exit (with --screenshot / --record)");
  app.add_option("--seconds", lab.seconds,
                 "run the live lab (real time, reading and rendering in the background) for S seconds, then exit: "
                 "with VISLAB_FRAME_STATS=1, the rates a user sees");
  app.add_option("--screenshot", lab.screenshot, "after the last frame, save the whole window as PNG");
  app.add_flag("--screenshot-view", lab.screenshotView, "with --screenshot: save the view alone, not the whole window");
  app.add_option("--screenshot-scale", lab.screenshotScale,
                 "with --screenshot-view: render the view at 1x or 2x its size");
  app.add_option("--time-step", lab.timeStep, "fixed lab time per frame in seconds (repeatable frames)");
  app.add_option("--record", lab.record,
                 "with --frames: record every frame, as a video where the path ends in .mp4 (H.264) or .webm (VP9), "
                 "else as DIR/frame_NNNNN.png");
  std::string tracePixel, probePixel;
  app.add_option("--probe-pixel", probePixel,
                 "X,Y: the volume view's probe reads that pixel as if the cursor were over it (the Raycaster panel's "
                 "point, the Surface panel's case inspector)");
  app.add_option("--trace-pixel", tracePixel,
                 "X,Y: the Ray panel records the volume view's ray through that pixel (column, row from the top)");
  vislab::cli::Runner run;
  vislab::cli::addColormapCommand(app, run);
  vislab::cli::addFilterCommand(app, run);
  vislab::cli::addSmokeCommand(app, run);
  vislab::cli::addIsolinesCommand(app, run);
  vislab::cli::addInfoCommand(app, run);
  vislab::cli::addConvertCommand(app, run);
  vislab::cli::addSampleCommand(app, run);
  vislab::cli::addRenderCommand(app, run);
  vislab::cli::addAnimateCommand(app, run);
  vislab::cli::addCompareCommand(app, run);
  vislab::cli::addStreamlinesCommand(app, run);
  vislab::cli::addLicCommand(app, run);
  vislab::cli::addGlyphsCommand(app, run);
  vislab::cli::addParaViewExportCommand(app, run);
  vislab::cli::addShadertoyCheckCommand(app, run);
  vislab::cli::addIsosurfaceCommand(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: command line: " << e.what() << "\n";
    return 2;
  }
  try {
    if (run) {
      run();
      return 0;
    }
    checkLabOptions(lab, size, tracePixel, probePixel);
    lab.shaderRoot = findShaderRoot(argv[0]);
    return vislab::app::runLab(lab);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
