// vislab render: the ray caster headless (docs/command_line.md); its settings options come from the tables.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/field_options.h"
#include "gl/gl.h"
#include "raycaster_fields.h"
#include "state.h"
// clang-format off
#include <GLFW/glfw3.h>
// clang-format on
#include "views/gpu_raycaster.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"
#include "vislab/io/volume_io.h"
#include "vislab/render/march_plan.h"
#include "vislab/render/raycaster.h"
#include "vislab/render/settings_fields.h"
#include "vislab/util/error.h"
#include "vislab/volume/dilated_max.h"

namespace vislab::cli {

namespace {
// A hidden window, only for its OpenGL 3.3 context (the GPU backend).
struct HiddenContext {
  GLFWwindow* window = nullptr;
  HiddenContext() {
    if (!glfwInit()) throw Error("--backend gpu", "no OpenGL context (no display: run under xvfb-run or set DISPLAY)");
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
    window = glfwCreateWindow(64, 64, "vislab render", nullptr, nullptr);
    if (!window) {
      glfwTerminate();
      throw Error("--backend gpu", "cannot create an OpenGL 3.3 core context");
    }
    glfwMakeContextCurrent(window);
    if (!gladLoadGL(glfwGetProcAddress)) throw Error("--backend gpu", "cannot load OpenGL functions");
  }
  ~HiddenContext() {
    glfwDestroyWindow(window);
    glfwTerminate();
  }
};
}  // namespace

void addRenderCommand(CLI::App& app, Runner& run) {
  struct Opts {
    std::string volume, size = "512x512", out, tf, tf2d, view, backend = "cpu", session;
    bool printCommand = false;
    int repeat = 0;
    FieldArguments render, raycaster;  // the settings tables' options
  };
  auto o = std::make_shared<Opts>();
  const app::RaycasterSettings defaults = app::commandLineDefaults();
  auto* sub = app.add_subcommand("render", "Render a volume with the ray caster (PNG or float .npy RGBA)");
  sub->add_option("volume", o->volume, "volume file or builtin:NAME[:SIZE] (default with --session: its volume)");
  sub->add_option("--session", o->session,
                  "start from a lab session's volume view (its volume, settings, camera and TFs)");
  sub->add_flag("--print-command", o->printCommand,
                "print the equivalent `vislab render` line (as the Raycaster panel "
                "shows it) and exit");
  sub->add_option("--size", o->size, "image size WxH (default 512x512)");
  sub->add_option("--out", o->out, "IMG.png or IMG.npy (float32 (H, W, 4), row 0 at the top)");
  sub->add_option("--tf", o->tf, "1D TF JSON {\"points\": [[value, r, g, b, a], ...]} (default: the course's TF)");
  sub->add_option("--tf2d", o->tf2d, "2D TF JSON {\"widgets\": [...]} (default: the course's triangle)");
  sub->add_option("--view", o->view, "+x | -x | +y | -y | +z | -z: look along an axis");
  addFieldOptions(sub, render::renderFields(), defaults.render, o->render);
  addFieldOptions(sub, app::raycasterFields(), defaults, o->raycaster);
  sub->add_option("--backend", o->backend,
                  "cpu (the core's ray caster, default) | gpu (shaders/raycast.frag; needs a display)");
  sub->add_option("--repeat", o->repeat, "render N more times and print the median time");
  sub->callback([o, sub, &run] {
    run = [o, sub] {
      int w = 0, h = 0;
      if (!parseSize(o->size, w, h, 1, 16384)) throw Error("--size " + o->size, "expected WxH, e.g. 512x512");
      if (o->backend != "cpu" && o->backend != "gpu") throw Error("--backend " + o->backend, "choose cpu or gpu");
      app::RaycasterSettings rs = app::commandLineDefaults();
      if (!o->session.empty()) {
        app::AppState state;
        std::vector<std::string> warnings;
        app::loadSession(o->session, state, warnings);
        for (const auto& wmsg : warnings) std::fprintf(stderr, "warning: %s: %s\n", o->session.c_str(), wmsg.c_str());
        rs = state.raycaster;
      } else {
        rs.render.isoValue = std::nanf("");  // the middle of the value range, once the volume is read
        rs.tf2dWidgets = tf::courseDefault2D().widgets;
      }
      if (!o->volume.empty()) rs.volume = o->volume;
      if (o->volume.empty() && o->session.empty()) throw Error("render", "name a VOLUME (or a --session)");
      if (sub->count("--backend")) rs.gpu = o->backend == "gpu";
      applyFieldOptions(sub, render::renderFields(), o->render, rs.render);
      applyFieldOptions(sub, app::raycasterFields(), o->raycaster, rs);
      if (o->printCommand) {
        std::printf("%s\n", app::renderCommand(rs, w, h).c_str());
        return;
      }
      if (o->out.empty()) throw Error("render", "--out IMG.png|IMG.npy is required");
      render::RenderSettings s = rs.render;
      const bool gpuBackend = rs.gpu;
      const auto v = io::readVolume(rs.volume);
      if (v.empty()) throw Error(rs.volume, "the volume is empty");
      if (std::isnan(s.isoValue)) s.isoValue = 0.5f * (v.minValue + v.maxValue);
      const tf::TransferFunction1D tf1 = !o->tf.empty()         ? tf::readTfFile(o->tf)
                                         : !rs.tfPoints.empty() ? tf::TransferFunction1D(rs.tfPoints)
                                                                : tf::TransferFunction1D::courseDefault(v.maxValue);
      render::Scene sc;
      sc.volume = &v;
      sc.tf = tf::makeTable(tf1, v.minValue, v.maxValue);
      sc.tf2d = !o->tf2d.empty() ? tf::readTf2dFile(o->tf2d) : tf::TransferFunction2D{rs.tf2dWidgets};
      volume::GradientVolume g;
      volume::SecondDerivativeVolume second;
      if (s.shading != render::Shading::None || s.mode == render::Mode::Tf2d || gpuBackend || s.boundaryK > 0 ||
          s.silhouetteK > 0) {
        g = volume::computeGradients(v, s.gradientScheme);
        sc.gradients = &g;
      }
      const bool third = std::any_of(sc.tf2d.widgets.begin(), sc.tf2d.widgets.end(),
                                     [](const tf::Widget2D& x) { return x.secondLo > -1.0f || x.secondHi < 1.0f; });
      if (s.mode == render::Mode::Tf2d && third) {
        second = volume::computeSecondDerivative(g);
        sc.second = &second;
      }
      render::OcclusionVolume occlusion;
      if (s.aoStrength > 0.0f) {
        if (g.empty()) g = volume::computeGradients(v, s.gradientScheme);  // the occlusion's hemispheres
        const auto t0 = std::chrono::steady_clock::now();
        const auto opacity = render::occlusionOpacity(s, v, sc.tf, sc.tf2d, &g, sc.second);
        occlusion = render::computeOcclusion(v.dims, opacity, s.aoRadius, s.aoSamples, 0, &g);
        if (o->repeat > 0)  // computed once per TF: reported on its own
          std::printf("occlusion grid %d x %d x %d: %.3f ms\n", occlusion.dims.x, occlusion.dims.y, occlusion.dims.z,
                      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        sc.occlusion = &occlusion;
      }
      render::BrickGrid bricks = render::buildBricks(v);
      render::classifyBricks(bricks, sc.tf);
      sc.bricks = &bricks;
      const bool cpu = !gpuBackend;
      // The skip bound of MIP and compositing (both backends), and on the CPU its compact copies.
      const auto bound = render::usesBoundVolume(s.mode) ? volume::mipBound(v) : volume::Volume{};
      if (cpu && !bound.empty()) sc.mipBound = &bound;
      const auto compact = cpu && !bound.empty() ? volume::compactVolume(v, bound) : volume::CompactVolume{};
      if (!compact.empty()) sc.compact = &compact;
      const auto compactGradients = cpu && s.shading == render::Shading::Phong && !g.empty()
                                        ? volume::compactGradients(g)
                                        : volume::CompactGradients{};
      if (!compactGradients.empty()) sc.compactGradients = &compactGradients;
      const render::VolumeCamera cam =
          o->view.empty() ? render::cameraFromAngles(v.dims, rs.azimuth, rs.elevation, rs.zoom, rs.ortho, w, h)
                          : render::cameraFromView(v.dims, o->view, rs.zoom, rs.ortho, w, h);
      render::Image img;
      if (gpuBackend) {
        HiddenContext ctx;
        char* root = std::getenv("VISLAB_ROOT");
        app::GpuRaycaster gpu(root ? root : VISLAB_SOURCE_DIR);
        if (!gpu.program().rebuild()) throw Error("shaders/raycast.frag", gpu.program().error());
        gpu.setVolume(v, g, sc.second, 0, bound.empty() ? nullptr : &bound);
        gpu.setOcclusion(sc.occlusion, 1);
        gpu.setBricks(&bricks, 1);
        timedRepeat("render", o->repeat, [&] {
          gpu.render(s, cam, sc.tf, sc.tf2d, w, h);
          glFinish();  // the time of the whole frame, not of queuing it
        });
        img = gpu.readImage();
      } else {
        timedRepeat("render", o->repeat, [&] { render::renderImage(sc, s, cam, w, h, img); });
      }
      const std::string ext = io::detail::extensionOf(o->out);
      if (ext == ".npy") {
        io::writeNpy(o->out, {static_cast<size_t>(h), static_cast<size_t>(w), 4}, &img.pixels[0].x);
      } else if (ext == ".png") {
        const auto px = render::toRgba8(img);
        io::writePng(o->out, w, h, 4, px.data());
      } else {
        throw Error("--out " + o->out, "write .png or .npy");
      }
    };
  });
}

}  // namespace vislab::cli
