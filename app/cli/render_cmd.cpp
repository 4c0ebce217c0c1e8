// vislab render: the ray caster headless (README: Volumes and ray casting; docs/conventions.md); its settings options
// come from the tables.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/field_options.h"
#include "cli/gpu_session.h"
#include "cli/progress_line.h"
#include "cli/render_scene.h"
#include "gl/gl.h"
#include "settings/raycaster_fields.h"
#include "settings/session.h"
#include "settings/state.h"
// clang-format off
#include <GLFW/glfw3.h>
// clang-format on
#include "views/gpu_raycaster.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"
#include "vislab/io/volume_io.h"
#include "vislab/render/march_plan.h"
#include "vislab/render/ray_trace.h"
#include "vislab/render/raycaster.h"
#include "vislab/render/scene_memory.h"
#include "vislab/render/settings_fields.h"
#include "vislab/render/view_annotations.h"
#include "vislab/render/visibility_histogram.h"
#include "vislab/util/error.h"
#include "vislab/util/memory.h"
#include "vislab/util/pixel_hash.h"
#include "vislab/volume/bound_grid.h"

namespace vislab::cli {

namespace {
// What `vislab render` was given besides the settings tables' options.
struct RenderOpts {
  std::string volume, size = "512x512", out, view, backend = "cpu", session, tracePixel, traceOut, clipRange, mesh;
  std::string visibility;                       // --visibility-histogram OUT.json
  std::string labels, labelTable, labelsShown;  // --labels, --label-table, --label
  bool printCommand = false, annotations = false;
  double sampleDistance = 0.0;       // world units; 0: --step (in smallest spacings)
  FieldArguments render, raycaster;  // the settings tables' options
  SceneInputs in;                    // --tf, --tf2d, the volume's read options
  int repeat = 0;                    // --repeat: renders after the first, timed
};

// The settings to render with: the session's volume view (or the command's defaults), then the options.
app::RaycasterSettings settingsFromCommand(const RenderOpts& o, const CLI::App* sub) {
  if (o.backend != "cpu" && o.backend != "gpu") throw Error("--backend " + o.backend, "choose cpu or gpu");
  app::RaycasterSettings rs = app::commandLineDefaults();
  if (!o.session.empty()) {
    app::AppState state;
    std::vector<std::string> warnings;
    app::loadSession(o.session, state, warnings);
    for (const auto& w : warnings) std::fprintf(stderr, "warning: %s: %s\n", o.session.c_str(), w.c_str());
    rs = state.a().raycaster;
  } else {
    rs.render.isoValue = std::nanf("");  // the middle of the value range, once the volume is read
    rs.tf2dWidgets = tf::courseDefault2D().widgets;
  }
  if (!o.volume.empty()) rs.volume = o.volume;
  if (o.volume.empty() && o.session.empty()) throw Error("render", "name a VOLUME (or a --session)");
  if (sub->count("--backend")) rs.gpu = o.backend == "gpu";
  if (!o.mesh.empty()) rs.meshFile = o.mesh;
  if (!o.labels.empty()) rs.labels = o.labels;
  if (!o.labelTable.empty()) rs.labelTable = o.labelTable;
  if (!o.labelsShown.empty()) rs.labelsShown = o.labelsShown;
  applyFieldOptions(sub, render::renderFields(), o.render, rs.render);
  applyFieldOptions(sub, app::raycasterFields(), o.raycaster, rs);
  if (sub->count("--surface")) rs.surface = true;
  if (!o.clipRange.empty()) {  // ParaView's CameraClippingRange: both planes at once
    float n = 0, f = 0;
    char rest = 0;
    if (std::sscanf(o.clipRange.c_str(), "%f,%f%c", &n, &f, &rest) != 2 || !(n >= 0 && f > n))
      throw Error("--clip-range " + o.clipRange, "expected NEAR,FAR with 0 <= NEAR < FAR (distances from the eye)");
    rs.clipNear = n;
    rs.clipFar = f;
  }
  return rs;
}

// --trace-pixel X,Y --trace-out F: the pixel, checked against the image and the file's extension.
glm::ivec2 tracePixelOf(const RenderOpts& o, int w, int h) {
  int x = 0, y = 0;
  char rest = 0;
  if (std::sscanf(o.tracePixel.c_str(), "%d,%d%c", &x, &y, &rest) != 2)
    throw Error("--trace-pixel " + o.tracePixel, "expected X,Y (column, row from the top)");
  if (x < 0 || y < 0 || x >= w || y >= h)
    throw Error("--trace-pixel " + o.tracePixel, "outside the " + o.size + " image");
  const std::string ext = io::detail::extensionOf(o.traceOut);
  if (ext != ".csv" && ext != ".json") throw Error("--trace-out " + o.traceOut, "write .csv or .json");
  return {x, y};
}

void writeTrace(const std::string& path, const render::RayTrace& trace) {
  const std::string text =
      io::detail::extensionOf(path) == ".csv" ? render::rayTraceCsv(trace) : render::rayTraceJson(trace);
  io::writeFileAtomic(path, text.data(), text.size());
}

// The CPU ray caster's ray through pixel px, recorded sample by sample.
render::RayTrace traceCpu(const SceneData& d, const render::RenderSettings& s, const render::VolumeCamera& cam,
                          glm::ivec2 px, int w, int h) {
  const render::Ray ray = cam.ray(static_cast<float>(px.x), static_cast<float>(px.y), w, h);
  return render::traceRay(d.scene, s, ray, s.jitter ? util::pixelHash(px.x, px.y, s.jitterSeed) : 0.0f);
}

// --visibility-histogram: the render's visibility histogram (the CPU's rays, whichever back end draws) as JSON.
void writeVisibility(const std::string& path, const SceneData& d, const render::RenderSettings& s,
                     const render::VolumeCamera& cam, int w, int h) {
  if (io::detail::extensionOf(path) != ".json") throw Error("--visibility-histogram " + path, "write .json");
  const std::string text = render::visibilityJson(render::visibilityHistogram(d.scene, s, cam, w, h, 256));
  io::writeFileAtomic(path, text.data(), text.size());
}

// A pixel the GPU records (--backend gpu --trace-pixel) and where its record goes.
struct GpuTrace {
  bool on = false;
  glm::ivec2 pixel{0};
  std::string path;
};

render::Image renderCommandOnGpu(const SceneData& d, const render::RenderSettings& s, const render::VolumeCamera& cam,
                                 int w, int h, int repeat, const GpuTrace& trace) {
  GpuSession session("--backend gpu");
  uploadScene(session, d, 1);
  app::GpuRaycaster& gpu = session.raycaster();
  if (trace.on) {
    render::RayTrace t;
    if (!gpu.trace(s, cam, d.scene.tf, d.scene.tf2d, w, h, trace.pixel, t))
      throw Error("shaders/raycast.frag (TRACE)", gpu.traceProgram().error());
    writeTrace(trace.path, t);
  }
  timedRepeat("render", repeat, [&] {
    if (!gpu.render(s, cam, d.scene.tf, d.scene.tf2d, w, h)) throw Error("--backend gpu", gpu.error());
    glFinish();  // the time of the whole frame, not of queuing it
  });
  return gpu.readImage();
}

void runRender(const RenderOpts& o, const CLI::App* sub) {
  int w = 0, h = 0;
  if (!parseSize(o.size, w, h, 1, 16384)) throw Error("--size " + o.size, "expected WxH, e.g. 512x512");
  const app::RaycasterSettings rs = settingsFromCommand(o, sub);
  if (o.printCommand) {
    std::printf("%s\n", app::renderCommand(rs, w, h).c_str());
    return;
  }
  if (o.tracePixel.empty() != o.traceOut.empty())
    throw Error("--trace-pixel", "goes with --trace-out RAY.csv|RAY.json");
  if (o.out.empty() && o.traceOut.empty() && o.visibility.empty())
    throw Error("render", "--out IMG.png|IMG.npy is required");
  render::RenderSettings s = rs.render;
  SceneData d;
  io::LoadProgress progress;
  ProgressLine line(rs.volume, progress);
  SceneInputs in = o.in;
  in.manyFrames = in.reportTimes = o.repeat > 0;
  buildScene(in, rs, s, d, progress, line);
  if (o.sampleDistance > 0.0) {  // world units into the step's smallest spacings
    s.step = static_cast<float>(o.sampleDistance / d.volume.geometry.minSpacing());
    if (!(s.step >= 0.01f && s.step <= 16.0f))
      throw Error("--sample-distance", "is " + std::to_string(s.step) + " smallest spacings; keep it within 0.01..16");
  }
  const render::VolumeCamera cam = app::volumeCamera(rs, d.volume.geometry, d.volume.dims, w, h, o.view);
  GpuTrace gpuTrace;
  if (!o.traceOut.empty()) {
    const glm::ivec2 px = tracePixelOf(o, w, h);
    if (rs.gpu)
      gpuTrace = {true, px, o.traceOut};  // recorded by the GPU's TRACE variant in renderOnGpu
    else
      writeTrace(o.traceOut, traceCpu(d, s, cam, px, w, h));
  }
  if (!o.visibility.empty()) writeVisibility(o.visibility, d, s, cam, w, h);
  if (o.out.empty() && !gpuTrace.on) return;
  line.step("rendering");
  render::Image img;
  if (rs.gpu)
    img = renderCommandOnGpu(d, s, cam, w, h, o.repeat, gpuTrace);
  else
    timedRepeat("render", o.repeat, [&] { render::renderImage(d.scene, s, cam, w, h, img); });
  if (o.annotations) {
    const bool anatomical = d.volume.geometry.anatomical;
    render::drawOverlay(img, render::orientationMarker(cam, anatomical, w, h));
    render::drawOverlay(img, render::scaleBar(cam, anatomical, w, h));
  }
  if (!o.out.empty()) writeImage(o.out, img);
}
}  // namespace

void addRenderCommand(CLI::App& app, Runner& run) {
  auto o = std::make_shared<RenderOpts>();
  const app::RaycasterSettings defaults = app::commandLineDefaults();
  auto* sub = app.add_subcommand("render", "Render a volume with the ray caster (PNG or float .npy RGBA)");
  sub->formatter(std::make_shared<CLI::Formatter>());
  sub->get_formatter()->column_width(34);  // "--opacity-unit-distance VALUE" and its help on one line
  sub->add_option("volume", o->volume, "volume file or builtin:NAME[:SIZE] (default with --session: its volume)");
  sub->add_option("--session", o->session,
                  "start from a lab session's volume view (its volume, settings, camera and TFs)");
  sub->add_flag("--print-command", o->printCommand,
                "print the equivalent `vislab render` line (as the Raycaster panel shows it) and exit");
  sub->add_option("--size", o->size, "image size WxH (default 512x512)");
  sub->add_option("--out", o->out, "IMG.png or IMG.npy (float32 (H, W, 4), row 0 at the top)");
  sub->add_option("--tf", o->in.tf,
                  "1D TF: a JSON file {\"points\": [[value, r, g, b, a], ...]} or that JSON itself (default: the "
                  "course's TF)");
  sub->add_option("--tf2d", o->in.tf2d,
                  "2D TF: a JSON file {\"widgets\": [...]} or that JSON itself (default: the course's triangle)");
  sub->add_option("--view", o->view, "+x | -x | +y | -y | +z | -z: look along a world axis");
  sub->add_option("--mesh", o->mesh,
                  "a mesh (PLY, STL, OBJ, VTP) in the volume's world frame, composited with it in depth order");
  sub->add_option("--labels", o->labels,
                  "a segmentation (integer labels, any volume format): each label's surface in the view, in its "
                  "table's colour");
  sub->add_option("--label-table", o->labelTable,
                  "with --labels: ITK-SNAP label description or 3D Slicer colour table (colours, opacities, names)");
  sub->add_option("--label", o->labelsShown, "with --labels: these labels alone, e.g. 3,5");
  addVolumeReadOptions(sub, o->in.read);
  sub->add_flag("--annotations", o->annotations,
                "draw the orientation marker (R/L A/P S/I cube, or an x y z triad) and a scale bar into the image");
  sub->add_option("--sample-distance", o->sampleDistance,
                  "D: the sample step in world units (instead of --step, which counts the smallest spacing)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--clip-range", o->clipRange,
                  "NEAR,FAR: ParaView's CameraClippingRange, planes across the view at these distances from the eye");
  addFieldOptions(sub, render::renderFields(), defaults.render, o->render);
  addFieldOptions(sub, app::raycasterFields(), defaults, o->raycaster);
  sub->add_option("--backend", o->backend,
                  "cpu (the core's ray caster, default) | gpu (shaders/raycast.frag; needs a display)");
  sub->add_option("--repeat", o->repeat, "render N more times and print the median time");
  sub->add_option("--trace-pixel", o->tracePixel,
                  "X,Y: record the ray of that pixel (column, row from the top) sample by sample (with --backend gpu "
                  "the GPU's: t, value, opacity and accumulation)");
  sub->add_option("--trace-out", o->traceOut,
                  "RAY.csv (t,x,y,z,value,r,g,b,a,alpha,acc_r,acc_g,acc_b,acc_a,gradient,skipped; last line "
                  "'# stop: <reason> at t=<t>') or RAY.json (with the skipped spans and the bisection)");
  sub->add_option("--visibility-histogram", o->visibility,
                  "OUT.json: per bin of the TF's range, how much its samples add to the picture (opacity times the "
                  "transmittance before them, Correa and Ma 2011), summed over the pixels; compositing modes");
  sub->callback([o, sub, &run] { run = [o, sub] { runRender(*o, sub); }; });
}

}  // namespace vislab::cli
