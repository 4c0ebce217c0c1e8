// vislab render: the CPU ray caster headless (REFERENCE.md section 9).
#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "gl/gl.h"
// clang-format off
#include <GLFW/glfw3.h>
// clang-format on
#include "views/gpu_raycaster.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"
#include "vislab/io/volume_io.h"
#include "vislab/render/raycaster.h"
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
    std::string volume, mode = "composite", size = "512x512", out, interp = "linear", tf, tf2d, shading = "none",
                view, backend = "cpu", gradient = "central", gooch;
    float aoStrength = 0.0f, aoRadius = 6.0f, goochEdge = 0.0f;
    int aoSamples = 16;
    float step = 1.0f, azimuth = 0.0f, elevation = 0.0f, zoom = 1.0f, gamma = 0.0f, boundary = 0.0f, silhouette = 0.0f,
          depthCue = 0.0f;
    double iso = std::nan("");
    bool ortho = false, jitter = false, noBisection = false;
    int repeat = 0;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand("render", "Render a volume with the ray caster (PNG or float .npy RGBA)");
  sub->add_option("volume", o->volume, "volume file or builtin:NAME[:SIZE]")->required();
  sub->add_option("--mode", o->mode, "slicer | mip | average | iso | composite | tf2d | mida (default composite)");
  sub->add_option("--size", o->size, "image size WxH (default 512x512)");
  sub->add_option("--out", o->out, "IMG.png or IMG.npy (float32 (H, W, 4), row 0 at the top)")->required();
  sub->add_option("--interp", o->interp, "nearest | linear | cubic (default linear)");
  sub->add_option("--step", o->step, "sample distance in voxels (> 0; opacity corrected to a reference of 1)");
  sub->add_option("--iso", o->iso, "iso value for --mode iso (default: the middle of the value range)");
  sub->add_flag("--no-bisection", o->noBisection, "iso mode: take the first sample at or above the iso value as is");
  sub->add_option("--tf", o->tf, "1D TF JSON {\"points\": [[value, r, g, b, a], ...]} (default: the course's TF)");
  sub->add_option("--tf2d", o->tf2d, "2D TF JSON {\"widgets\": [...]} (default: the course's triangle)");
  sub->add_option("--shading", o->shading, "none | phong | gooch (default none)");
  sub->add_option("--gradient", o->gradient, "central | intermediate differences for shading (default central)");
  sub->add_option("--view", o->view, "+x | -x | +y | -y | +z | -z: look along an axis");
  sub->add_flag("--ortho", o->ortho, "orthographic projection");
  sub->add_option("--azimuth", o->azimuth, "degrees about +z (default 0: looking along +y)");
  sub->add_option("--elevation", o->elevation, "degrees above the xy plane (default 0)");
  sub->add_option("--zoom", o->zoom, "magnification (default 1: the course's camera distance)");
  sub->add_flag("--jitter", o->jitter, "per-pixel ray-start jitter (off by default, so output is reproducible)");
  sub->add_option("--gamma", o->gamma, "MIDA gamma in [-1, 1]: -1 compositing, 0 MIDA, +1 MIP");
  sub->add_option("--boundary", o->boundary, "boundary enhancement k_gs (Rheingans and Ebert 2001; 0 = off)");
  sub->add_option("--silhouette", o->silhouette, "silhouette enhancement k_ss (0 = off)");
  sub->add_option("--depth-cue", o->depthCue, "depth cueing k_ds towards the background (0 = off)");
  sub->add_option("--gooch", o->gooch, "Gooch k_blue,k_yellow,alpha,beta (default 0.55,0.3,0.25,0.5; with --shading gooch)");
  sub->add_option("--gooch-edge", o->goochEdge, "Gooch silhouette darkening: colour x min(1, |N.V| / EDGE) (0 = off)");
  sub->add_option("--ao", o->aoStrength, "ambient occlusion strength in [0, 1] (0 = off)");
  sub->add_option("--ao-radius", o->aoRadius, "ambient occlusion radius in voxels (default 6)");
  sub->add_option("--ao-samples", o->aoSamples, "ambient occlusion directions (default 16)");
  sub->add_option("--backend", o->backend, "cpu (the core's ray caster, default) | gpu (shaders/raycast.frag; needs a display)");
  sub->add_option("--repeat", o->repeat, "render N more times and print the median time");
  sub->callback([o, &run] {
    run = [o] {
      int w = 0, h = 0;
      if (!parseSize(o->size, w, h, 1, 16384)) throw Error("--size " + o->size, "expected WxH, e.g. 512x512");
      if (!(o->step > 0.0f && o->step <= 1000.0f)) throw Error("--step", "must be > 0 (in voxels)");
      if (!(o->zoom > 0.0f)) throw Error("--zoom", "must be > 0");
      if (o->backend != "cpu" && o->backend != "gpu") throw Error("--backend " + o->backend, "choose cpu or gpu");
      render::RenderSettings s;
      s.mode = render::modeFromName(o->mode);
      s.interpolation = volume::interpolationFromName(o->interp);
      s.shading = render::shadingFromName(o->shading);
      if (o->gradient == "intermediate") s.gradientScheme = volume::GradientScheme::Intermediate;
      else if (o->gradient != "central") throw Error("--gradient " + o->gradient, "choose central or intermediate");
      s.step = o->step;
      s.jitter = o->jitter;
      s.bisection = !o->noBisection;
      s.midaGamma = std::clamp(o->gamma, -1.0f, 1.0f);
      s.boundaryK = std::max(0.0f, o->boundary);
      s.silhouetteK = std::max(0.0f, o->silhouette);
      s.depthCueK = std::max(0.0f, o->depthCue);
      if (!o->gooch.empty()) {
        float k[4];
        if (std::sscanf(o->gooch.c_str(), "%f,%f,%f,%f", &k[0], &k[1], &k[2], &k[3]) != 4)
          throw Error("--gooch " + o->gooch, "expected four numbers k_blue,k_yellow,alpha,beta, e.g. 0.55,0.3,0.25,0.5");
        s.goochBlue = k[0], s.goochYellow = k[1], s.goochAlpha = k[2], s.goochBeta = k[3];
      }
      if (!(o->goochEdge >= 0.0f && o->goochEdge <= 1.0f)) throw Error("--gooch-edge", "must be in [0, 1]");
      s.goochEdge = o->goochEdge;
      if (!(o->aoStrength >= 0.0f && o->aoStrength <= 1.0f)) throw Error("--ao", "must be in [0, 1]");
      if (!(o->aoRadius >= 1.0f && o->aoRadius <= 64.0f)) throw Error("--ao-radius", "must be in [1, 64] voxels");
      if (o->aoSamples < 1 || o->aoSamples > 256) throw Error("--ao-samples", "must be in 1..256");
      s.aoStrength = o->aoStrength, s.aoRadius = o->aoRadius, s.aoSamples = o->aoSamples;
      const auto v = io::readVolume(o->volume);
      if (v.empty()) throw Error(o->volume, "the volume is empty");
      s.isoValue = std::isnan(o->iso) ? 0.5f * (v.minValue + v.maxValue) : static_cast<float>(o->iso);
      const tf::TransferFunction1D tf1 = o->tf.empty() ? tf::TransferFunction1D::courseDefault(v.maxValue) : tf::readTfFile(o->tf);
      render::Scene sc;
      sc.volume = &v;
      sc.tf = tf::makeTable(tf1, v.minValue, v.maxValue);
      sc.tf2d = o->tf2d.empty() ? tf::courseDefault2D() : tf::readTf2dFile(o->tf2d);
      volume::GradientVolume g;
      volume::SecondDerivativeVolume second;
      if (s.shading != render::Shading::None || s.mode == render::Mode::Tf2d || o->backend == "gpu" || s.boundaryK > 0 ||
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
      const bool cpu = o->backend != "gpu";
      // The skip bound of MIP and compositing (both backends), and on the CPU its compact copies.
      const bool bounded = s.mode == render::Mode::Mip || s.mode == render::Mode::Composite;
      const auto bound = bounded ? volume::mipBound(v) : volume::Volume{};
      if (cpu && !bound.empty()) sc.mipBound = &bound;
      const auto compact = cpu && !bound.empty() ? volume::compactVolume(v, bound) : volume::CompactVolume{};
      if (!compact.empty()) sc.compact = &compact;
      const auto compactGradients = cpu && s.shading == render::Shading::Phong && !g.empty()
                                        ? volume::compactGradients(g)
                                        : volume::CompactGradients{};
      if (!compactGradients.empty()) sc.compactGradients = &compactGradients;
      const render::VolumeCamera cam = o->view.empty()
                                           ? render::cameraFromAngles(v.dims, o->azimuth, o->elevation, o->zoom, o->ortho, w, h)
                                           : render::cameraFromView(v.dims, o->view, o->zoom, o->ortho, w, h);
      render::Image img;
      if (o->backend == "gpu") {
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
