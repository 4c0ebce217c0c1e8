// vislab.render, render_session and trace_ray: the ray casters of `vislab render` (CPU; GPU: cli/gpu_session.h), with
// the same settings rows as keyword arguments (README: Python).
#include <cmath>
#include <memory>

#include "bindings.h"
#include "cli/gpu_session.h"
#include "cli/render_scene.h"
#include "common.h"
#include "settings/raycaster_fields.h"
#include "settings/session.h"
#include "settings/state.h"
#include "vislab/render/ray_trace.h"
#include "vislab/render/raycaster.h"
#include "vislab/render/settings_fields.h"
#include "vislab/render/visibility_histogram.h"
#include "vislab/util/error.h"
#include "vislab/util/memory.h"
#include "vislab/util/pixel_hash.h"
#include "volume_handle.h"

namespace vislab::python {

namespace {

// What `vislab render VOLUME` starts from without a session: the command line's defaults, the iso value at the middle
// of the value range and the course's 2D triangle.
app::RaycasterSettings commandDefaults() {
  app::RaycasterSettings rs = app::commandLineDefaults();
  rs.render.isoValue = std::nanf("");
  rs.tf2dWidgets = tf::courseDefault2D().widgets;
  return rs;
}

// The raycaster rows that change the picture (camera, backend): the others are the lab's (drag rates, panels).
bool imageRow(const app::RaycasterField& f) {
  return f.has(fields::kImage);
}

// Every keyword: a render row, else a raycaster row that changes the picture; unknown names are a TypeError as
// Python gives for any function.
void applySettings(const py::dict& settings, app::RaycasterSettings& rs) {
  static const std::vector<app::RaycasterField> picture = [] {
    std::vector<app::RaycasterField> rows;
    for (const auto& f : app::raycasterFields())
      if (imageRow(f)) rows.push_back(f);
    return rows;
  }();
  for (const auto& [k, x] : settings) {
    const std::string name = py::str(k);
    // The command's own file options: --mesh, --labels, --label-table (paths) and --label (labels shown).
    const auto path = [&] {
      return x.is_none() ? std::string() : std::string(py::str(py::module_::import("os").attr("fspath")(x)));
    };
    if (name == "mesh" || name == "labels" || name == "label_table") {
      (name == "mesh" ? rs.meshFile : name == "labels" ? rs.labels : rs.labelTable) = path();
      continue;
    }
    if (name == "label") {  // an int or a sequence of them
      std::string list;
      if (py::isinstance<py::int_>(x))
        list = std::to_string(x.cast<int>());
      else
        for (const auto v : py::reinterpret_borrow<py::iterable>(x))
          list += (list.empty() ? "" : ",") + std::to_string(v.cast<int>());
      rs.labelsShown = list;
      continue;
    }
    if (setFromPython(render::renderFields(), name, x, rs.render)) continue;
    if (setFromPython(std::span<const app::RaycasterField>(picture), name, x, rs)) continue;
    throw py::type_error("render() got an unexpected keyword argument '" + name +
                         "' (vislab.render_settings() lists them)");
  }
}

// The volume the ray caster reads: a small volume of 8- or 16-bit voxels as float32, as `vislab render` holds it
// (volume::floatWhereSmall: the same picture, bit for bit), else the caller's voxels themselves.
const volume::Volume& renderedVoxels(const volume::Volume& v, volume::Volume& floatCopy) {
  if (!volume::floatsWhenSmall(v)) return v;
  floatCopy = volume::withFloatVoxels(v);
  return floatCopy;
}

// The image as a float32 (H, W, 4) array that owns it (no copy).
py::array imageArray(render::Image&& img) {
  auto* held = new render::Image(std::move(img));
  py::capsule owner(held, [](void* p) { delete static_cast<render::Image*>(p); });
  return py::array_t<float>({held->height, held->width, 4}, &held->pixels[0].x, owner);
}

struct Request {
  int w = 512, h = 512;
  std::string view;
  cli::SceneInputs in;
};

// The camera of rs over the scene's volume.
render::VolumeCamera cameraOf(const Request& q, const app::RaycasterSettings& rs, const cli::SceneData& d) {
  const auto& v = d.voxels();
  return app::volumeCamera(rs, v.geometry, v.dims, q.w, q.h, q.view);
}

void checkSize(const Request& q) {
  if (q.w < 1 || q.h < 1 || q.w > 16384 || q.h > 16384)
    throw py::value_error("size: (" + std::to_string(q.w) + ", " + std::to_string(q.h) + ") must be within 1..16384");
}

// Renders the scene d (derived for settings s) off the GIL; Ctrl+C cancels.
py::array renderDerived(const Request& q, const app::RaycasterSettings& rs, const cli::SceneData& d,
                        const render::RenderSettings& s) {
  render::Image img;
  if (rs.gpu) {  // on this thread, whose context it makes current; a GPU frame is short
    py::gil_scoped_release release;
    cli::GpuSession gpu("backend gpu");
    img = cli::renderOnGpu(gpu, d, s, cameraOf(q, rs, d), q.w, q.h, 1);
  } else {
    std::atomic<bool> cancel{false};
    runInterruptible([&] { render::renderImage(d.scene, s, cameraOf(q, rs, d), q.w, q.h, img, &cancel); }, cancel);
  }
  return imageArray(std::move(img));
}

// Derives the scene of rs over c's source (off the GIL: Ctrl+C cancels) as `vislab render --repeat` does: a kept
// scene serves many renders, so gradients are stored where that pays (render::storedGradientsPay).
void derive(cli::SceneInputs in, const app::RaycasterSettings& rs, CachedScene& c) {
  in.manyFrames = true;
  c.settings = rs.render;
  io::LoadProgress progress;
  runInterruptible(
      [&] {
        cli::ProgressLine line("render", progress);
        cli::deriveScene(in, rs, c.settings, c.data, util::availableMemory(), line);
      },
      progress.cancel);
}

// The scene of these settings over the handle's volume: the last one where the key is the same, else derived and kept
// for the next render.
std::shared_ptr<const CachedScene> sceneOf(VolumeHandle& h, const cli::SceneInputs& in,
                                           const app::RaycasterSettings& rs) {
  const std::string key = cli::sceneKey(in, rs);
  {
    std::lock_guard lock(h.sceneMutex);
    if (h.scene && h.scene->key == key) return h.scene;
    h.scene.reset();  // its memory is free for the new one
  }
  auto c = std::make_shared<CachedScene>();
  c->key = key;
  c->data.source = &renderedVoxels(h, c->floatCopy);
  derive(in, rs, *c);
  std::lock_guard lock(h.sceneMutex);
  h.scene = c;
  return c;
}

py::array renderVolume(VolumeHandle& vol, int w, int h, const std::string& tf, const std::string& tf2d,
                       const std::string& view, const py::dict& settings) {
  app::RaycasterSettings rs = commandDefaults();
  applySettings(settings, rs);
  Request q{w, h, view, {}};
  checkSize(q);
  q.in.tf = tf, q.in.tf2d = tf2d;
  const auto scene = sceneOf(vol, q.in, rs);
  return renderDerived(q, rs, scene->data, scene->settings);
}

// A lab session (a file, or its JSON text) as `vislab render --session` draws it, settings applied over it.
py::array renderSession(const std::string& session, bool isText, int w, int h, const std::string& view,
                        const py::dict& settings) {
  app::AppState state;
  std::vector<std::string> warnings;
  if (isText)
    app::sessionFromJson(session, "session", state, warnings);
  else
    app::loadSession(session, state, warnings);
  if (!warnings.empty()) {
    auto warn = py::module_::import("warnings").attr("warn");
    for (const auto& x : warnings) warn("session: " + x);
  }
  app::RaycasterSettings rs = state.a().raycaster;
  applySettings(settings, rs);
  Request q{w, h, view, {}};
  checkSize(q);
  CachedScene c;
  io::LoadProgress progress;
  runInterruptible([&] { c.data.volume = cli::readSceneVolume(q.in, rs, rs.render, progress); }, progress.cancel);
  derive(q.in, rs, c);
  return renderDerived(q, rs, c.data, c.settings);
}

// The ray of pixel (x, y) (column, row from the top) sample by sample, as `render --trace-out RAY.json` writes it.
std::string traceRay(VolumeHandle& vol, int x, int y, int w, int h, const std::string& tf, const std::string& view,
                     const py::dict& settings) {
  app::RaycasterSettings rs = commandDefaults();
  applySettings(settings, rs);
  if (rs.gpu)
    throw py::value_error(
        "backend: trace_ray records the CPU's ray (`vislab render --backend gpu --trace-out` the "
        "GPU's)");
  if (x < 0 || y < 0 || x >= w || y >= h)
    throw py::value_error("pixel: (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                          std::to_string(w) + " x " + std::to_string(h) + " image");
  Request q{w, h, view, {}};
  q.in.tf = tf;
  const auto c = sceneOf(vol, q.in, rs);
  const render::Ray ray = cameraOf(q, rs, c->data).ray(static_cast<float>(x), static_cast<float>(y), w, h);
  const auto& s = c->settings;
  const float jitter = s.jitter ? util::pixelHash(x, y, s.jitterSeed) : 0.0f;
  return render::rayTraceJson(render::traceRay(c->data.scene, s, ray, jitter));
}
// The visibility histogram of the render of these settings (render/visibility_histogram.h), as JSON.
std::string visibility(VolumeHandle& vol, int w, int h, const std::string& tf, const std::string& view,
                       const py::dict& settings, int bins) {
  app::RaycasterSettings rs = commandDefaults();
  applySettings(settings, rs);
  if (rs.gpu) throw py::value_error("backend: the visibility histogram is the CPU's rays'");
  if (bins < 1 || bins > 65536) throw py::value_error("bins: " + std::to_string(bins) + " is not in 1..65536");
  Request q{w, h, view, {}};
  q.in.tf = tf;
  const auto c = sceneOf(vol, q.in, rs);
  try {
    return render::visibilityJson(
        render::visibilityHistogram(c->data.scene, c->settings, cameraOf(q, rs, c->data), w, h, bins));
  } catch (const Error& e) {
    throw py::value_error(e.what());
  }
}
}  // namespace

void bindRender(py::module_& m) {
  m.def("_visibility_histogram", &visibility, py::arg("volume"), py::arg("width"), py::arg("height"), py::arg("tf"),
        py::arg("view"), py::arg("settings"), py::arg("bins"));
  m.def("_render", &renderVolume, py::arg("volume"), py::arg("width"), py::arg("height"), py::arg("tf"),
        py::arg("tf2d"), py::arg("view"), py::arg("settings"));
  m.def("_render_session", &renderSession, py::arg("session"), py::arg("is_text"), py::arg("width"), py::arg("height"),
        py::arg("view"), py::arg("settings"));
  m.def("_trace_ray", &traceRay, py::arg("volume"), py::arg("x"), py::arg("y"), py::arg("width"), py::arg("height"),
        py::arg("tf"), py::arg("view"), py::arg("settings"));
  m.def("_render_rows", [] { return describeRows(render::renderFields(), commandDefaults().render); });
  m.def("_raycaster_rows", [] {
    std::vector<app::RaycasterField> rows;
    for (const auto& f : app::raycasterFields())
      if (imageRow(f)) rows.push_back(f);
    return describeRows(std::span<const app::RaycasterField>(rows), commandDefaults());
  });
}

}  // namespace vislab::python
