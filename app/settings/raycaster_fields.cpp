#include "settings/raycaster_fields.h"

#include <cmath>
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "settings/user_path.h"
#include "vislab/render/camera_spec.h"
#include "vislab/render/settings_fields.h"
#include "vislab/tf/transfer_function.h"
#include "vislab/tf/transfer_function_2d.h"

namespace vislab::app {

namespace {
using fields::field;
using fields::kImage;
using R = RaycasterSettings;

const char* const kBackendNames[] = {"cpu", "gpu"};

const char* const kLabelsAsNames[] = {"surfaces", "mask", "both"};
const char* const kLabelOverlayNames[] = {"none", "fill", "outline", "both"};

const fields::EnumNames& backendNames() {
  static constexpr const char* kLabels[] = {"CPU (core ray caster)", "GPU (shaders/raycast.frag)"};
  static const fields::EnumNames names{kBackendNames, kLabels};
  return names;
}

// The meshes in the view (the settings of the surface, the mesh file's path is a session string).
void surfaceRows(std::vector<RaycasterField>& t) {
  t.insert(
      t.end(),
      {
          field<&R::labelsAs>({"labelsAs", nullptr, -1, "--labels-as", "labels as",
                               "How the segmentation (--labels) shows: each label's surface, a mask (the volume "
                               "inside the labels shown alone, in every mode), or both."},
                              0, 0, kImage, &labelsAsNames()),
          field<&R::labelOverlay>({"labelOverlay", nullptr, -1, "--label-overlay", "on the slicer",
                                   "The labels shown over the slicer's plane, as 3D Slicer and ITK-SNAP show a "
                                   "segmentation over its scan: each label filled in its colour, its outline (the "
                                   "label's voxels beside another label), both, or none."},
                                  0, 0, kImage, &labelOverlayNames()),
          field<&R::labelFill>({"labelFill", nullptr, -1, "--label-fill", "fill opacity",
                                "How opaque a label's fill is on the slicer (times its table's opacity); outlines "
                                "are drawn at the table's opacity."},
                               0, 1, kImage),
          field<&R::surface>({"surface", nullptr, -1, nullptr, "show the surface",
                              "The iso-surface of the volume at the surface value as a mesh in the view (marching "
                              "cubes), composited with the volume: a bone mesh inside the rendered skin."},
                             0, 1, kImage),
          field<&R::surfaceValue>({"surfaceValue", nullptr, -1, "--surface", "surface value",
                                   "Iso value of the surface mesh, data units (render --surface V shows it)."},
                                  -1e30, 1e30, kImage),
          field<&R::surfaceSmooth>(
              {"surfaceSmooth", nullptr, -1, "--surface-smooth", "smoothing",
               "Taubin smoothing passes of the surface and label meshes (0: none); it keeps their volume and takes a "
               "label mask's voxel steps away."},
              0, 500, kImage),
      });
}

// The TF editors' own settings.
void editorRows(std::vector<RaycasterField>& t) {
  t.insert(
      t.end(),
      {
          field<&R::tfAutoDefault>({"tfAutoDefault", nullptr, -1, nullptr, "course TF on load",
                                    "Set the course's default TF when a volume loads."},
                                   0, 1, 0),
          field<&R::histogramLog>(
              {"histogramLog", nullptr, -1, nullptr, "log histogram", "Log counts behind the TF editors."}, 0, 1, 0),
          field<&R::visibilityHistogram>(
              {"visibilityHistogram", nullptr, -1, nullptr, "visibility histogram",
               "Over the TF editor (orange): how much the samples of each value add to the picture, their opacity "
               "times the transmittance in front of them (Correa and Ma 2011), summed over the CPU render's pixels. "
               "A value the TF makes opaque that lies behind others shows low. Compositing modes; `vislab render "
               "--visibility-histogram out.json` writes it."},
              0, 1, kImage),
      });
}

std::vector<RaycasterField> makeTable() {
  std::vector<RaycasterField> t = {
      field<&R::gpu>({"gpu", "backend", -1, nullptr, "backend",
                      "Both implement the same modes with the same names (sampleVolume, classify, shade, ...); a test "
                      "holds their images against each other. The GPU shader hot-reloads when you edit it."},
                     0, 0, kImage, &backendNames()),
      field<&R::frame>({"frame", nullptr, -1, nullptr, "frame",
                        "The frame of a series shown (from 0): a 4D NIfTI's volume, a file pattern's or a .pvd's "
                        "file. The Timeline panel plays them."},
                       0, 1e6, 0),
      field<&R::seriesRange>({"seriesRange", nullptr, -1, "--series-range", "range over the series",
                              "A series' values mapped over the range of all its frames instead of each frame's own: "
                              "the TF's default, MIP and average keep their brightness from frame to frame (the lab "
                              "scans the frames in the background; the frames read so far stand in meanwhile) and the "
                              "histograms show every frame's values."},
                             0, 1, 0),
      field<&R::azimuth>({"azimuth", nullptr, -1, "--azimuth", "azimuth", "Camera angle about +z, degrees."}, -1e4, 1e4,
                         kImage),
      field<&R::elevation>(
          {"elevation", nullptr, -1, "--elevation", "elevation", "Camera angle above the xy plane, degrees."}, -90, 90,
          kImage),
      field<&R::zoom>({"zoom", nullptr, -1, "--zoom", "zoom", "Magnification (1: the course's camera distance)."}, 0.01,
                      100, kImage),
      field<&R::ortho>({"ortho", nullptr, -1, "--ortho", "orthographic", "Orthographic projection."}, 0, 1, kImage),
      field<&R::cameraPosition>({"cameraPosition", nullptr, -1, "--camera-position", "position",
                                 "ParaView's CameraPosition (world units). With a focal point elsewhere it replaces "
                                 "the orbit angles."},
                                -1e9, 1e9, kImage),
      field<&R::focalPoint>({"focalPoint", nullptr, -1, "--focal-point", "focal point",
                             "ParaView's CameraFocalPoint: the point looked at (world units)."},
                            -1e9, 1e9, kImage),
      field<&R::viewUp>({"viewUp", nullptr, -1, "--view-up", "view up",
                         "ParaView's CameraViewUp: points up in the image (made perpendicular to the view)."},
                        -1e9, 1e9, kImage),
      field<&R::viewAngle>({"viewAngle", nullptr, -1, "--view-angle", "view angle",
                            "ParaView's CameraViewAngle: the vertical field of view, degrees (VTK's default 30)."},
                           0.01, 179, kImage),
      field<&R::parallelScale>({"parallelScale", nullptr, -1, "--parallel-scale", "parallel scale",
                                "ParaView's CameraParallelScale (with --ortho): half the image height in world "
                                "units; 0 fits the volume."},
                               0, 1e9, kImage),
      field<&R::clipNear>({"clipNear", nullptr, -1, "--clip-near", "near plane",
                           "Clipping range: the near plane's distance from the eye along the view (0: none)."},
                          0, 1e9, kImage),
      field<&R::clipFar>({"clipFar", nullptr, -1, "--clip-far", "far plane",
                          "Clipping range: the far plane's distance from the eye along the view (0: none)."},
                         0, 1e9, kImage),
      field<&R::showOrientation>({"showOrientation", nullptr, -1, nullptr, "orientation marker",
                                  "A cube labelled R/L, A/P, S/I (anatomical volumes) or an x, y, z triad, turned as "
                                  "the camera sees the world axes (`vislab render --annotations`)."},
                                 0, 1, 0),
      field<&R::showScaleBar>({"showScaleBar", nullptr, -1, nullptr, "scale bar",
                               "A bar of a round length in world units (mm for anatomical volumes) at the focal "
                               "point's depth."},
                              0, 1, 0),
      field<&R::resolutionScale>({"resolutionScale", nullptr, -1, nullptr, "resolution",
                                  "Render resolution relative to the view. While you drag, the view renders at the "
                                  "lower 'interactive' scale and refines when you stop."},
                                 0.25, 2, 0),
      field<&R::interactiveScale>({"interactiveScale", nullptr, -1, nullptr, "interactive",
                                   "Render resolution relative to the view while you drag."},
                                  0.1, 1, 0),
      field<&R::dragFps>({"dragFps", nullptr, -1, nullptr, "drag target",
                          "While you drag, the resolution drops below 'interactive' as far as the last renders say "
                          "is needed for this many updates per second (0: the interactive scale alone)."},
                         0, 120, 0),
      field<&R::dragCoarseStep>({"dragCoarseStep", nullptr, -1, nullptr, "coarser step while dragging",
                                 "While you drag, the CPU ray caster samples at twice the step (opacity-corrected, "
                                 "so the picture keeps its brightness): half the samples, so a finer preview at the "
                                 "same rate."},
                                0, 1, 0),
  };
  editorRows(t);
  surfaceRows(t);
  return t;
}

}  // namespace

bool labelsMask(const RaycasterSettings& rs) {
  return !rs.labels.empty() && rs.labelsAs != LabelsAs::Surfaces;
}

bool labelsOverSlice(const RaycasterSettings& rs) {
  return !rs.labels.empty() && rs.render.mode == render::Mode::Slicer && rs.labelOverlay != render::LabelOverlay::None;
}

const fields::EnumNames& labelOverlayNames() {
  static constexpr const char* kLabels[] = {"none", "filled", "outlined", "filled and outlined"};
  static const fields::EnumNames names{kLabelOverlayNames, kLabels};
  return names;
}

const fields::EnumNames& labelsAsNames() {
  static constexpr const char* kLabels[] = {"surfaces", "mask", "surfaces and mask"};
  static const fields::EnumNames names{kLabelsAsNames, kLabels};
  return names;
}

std::span<const RaycasterField> raycasterFields() {
  static const std::vector<RaycasterField> table = makeTable();
  return table;
}

RaycasterSettings commandLineDefaults() {
  RaycasterSettings d;
  d.render = render::RenderSettings{};
  d.azimuth = 0.0f;
  d.elevation = 0.0f;
  d.zoom = 1.0f;
  d.ortho = false;
  return d;
}

render::VolumeCamera volumeCamera(const RaycasterSettings& rs, const volume::Geometry& g, glm::ivec3 dims, int w, int h,
                                  const std::string& view) {
  if (rs.cameraPosition != rs.focalPoint) {
    render::CameraSpec spec;
    spec.position = rs.cameraPosition;
    spec.focalPoint = rs.focalPoint;
    spec.viewUp = rs.viewUp;
    spec.viewAngle = rs.viewAngle;
    spec.ortho = rs.ortho;
    spec.clipRange = {rs.clipNear, rs.clipFar};
    // Parallel scale 0: the orbit camera's fit across this view direction.
    render::VolumeCamera fit = render::cameraFromSpec({spec.position, spec.focalPoint, spec.viewUp}, w, h);
    fit.fit(g, dims, w, h);
    spec.parallelScale = rs.parallelScale > 0.0f ? rs.parallelScale : 0.5f * static_cast<float>(h) * fit.orthoPixel;
    return render::cameraFromSpec(spec, w, h);
  }
  if (!view.empty()) return render::cameraFromView(g, dims, view, rs.zoom, rs.ortho, w, h);
  return render::cameraFromAngles(g, dims, rs.azimuth, rs.elevation, rs.zoom, rs.ortho, w, h);
}

void resetVolumeCamera(RaycasterSettings& rs) {
  const RaycasterSettings d;
  rs.azimuth = d.azimuth;
  rs.elevation = d.elevation;
  rs.zoom = d.zoom;
  rs.cameraPosition = d.cameraPosition;
  rs.focalPoint = d.focalPoint;
  rs.viewUp = d.viewUp;
  rs.viewAngle = d.viewAngle;
  rs.parallelScale = d.parallelScale;
  rs.clipNear = d.clipNear;
  rs.clipFar = d.clipFar;
}

std::string renderCommand(const RaycasterSettings& settings, int w, int h) {
  RaycasterSettings base = commandLineDefaults(), rs = settings;
  // The command's iso default is the middle of the value range: state the lab's value in iso mode. A value not
  // known yet (NaN: a command line before the volume is read) is that default, so it is left out.
  if (std::isnan(rs.render.isoValue)) rs.render.isoValue = 0.0f;
  base.render.isoValue =
      rs.render.mode == render::Mode::Iso && !std::isnan(settings.render.isoValue) ? std::nanf("") : rs.render.isoValue;
  // The line runs as printed from any folder: the volume by an absolute path where it names a file here, the TFs
  // carried in the line as their JSON (--tf and --tf2d take a file or the JSON itself), not as files that may not
  // exist.
  std::vector<std::string> args = {"vislab", "render", userPath(rs.volume), "--size",
                                   std::to_string(w) + "x" + std::to_string(h)};
  // --surface V turns the surface on: stated whenever it is on (whatever V), never while it is off.
  if (rs.surface) base.surfaceValue = std::nanf("");
  if (!rs.surface) rs.surfaceValue = base.surfaceValue, rs.surfaceSmooth = base.surfaceSmooth;
  if (!rs.meshFile.empty()) args.insert(args.end(), {"--mesh", userPath(rs.meshFile)});
  if (!rs.labels.empty()) args.insert(args.end(), {"--labels", userPath(rs.labels)});
  if (!rs.labels.empty() && !rs.labelTable.empty()) args.insert(args.end(), {"--label-table", userPath(rs.labelTable)});
  if (!rs.labels.empty() && !rs.labelsShown.empty()) args.insert(args.end(), {"--label", rs.labelsShown});
  fields::appendArguments(raycasterFields(), rs, base, args);
  fields::appendArguments(render::renderFields(), rs.render, base.render, args);
  const auto mode = rs.render.mode;
  auto oneLine = [](const std::string& json) { return nlohmann::json::parse(json).dump(); };
  if (!rs.tfPoints.empty() && mode != render::Mode::Tf2d)
    args.insert(args.end(), {"--tf", oneLine(tf::tfToJson(tf::TransferFunction1D(rs.tfPoints)))});
  if (mode == render::Mode::Tf2d)
    args.insert(args.end(), {"--tf2d", oneLine(tf::tf2dToJson(tf::TransferFunction2D{rs.tf2dWidgets}))});
  if (rs.gpu) args.insert(args.end(), {"--backend", kBackendNames[1]});
  if (rs.frame > 0) args.insert(args.end(), {"--frame", std::to_string(rs.frame)});
  args.insert(args.end(), {"--out", "out.png"});
  std::string out;
  for (const auto& a : args) {
    const bool quote = a.find_first_of(" \t'\"") != std::string::npos;
    out += (out.empty() ? "" : " ") + (quote ? "'" + a + "'" : a);
  }
  return out;
}

size_t renderSettingsKey(const RaycasterSettings& rs) {
  size_t k = 0x9e3779b9u;
  auto mix = [&](auto v) { k = (k ^ std::hash<decltype(v)>{}(v)) * 1099511628211u + (k >> 7); };
  auto mixFields = [&](auto table, const auto& s) {
    for (const auto& f : table) {
      if (!f.has(kImage)) continue;
      const fields::Value v = f.get(s);
      for (int i = 0; i < v.n; ++i) mix(v.v[i]);
    }
  };
  mixFields(render::renderFields(), rs.render);
  mixFields(raycasterFields(), rs);
  mix(rs.tfPoints.size());
  for (const auto& p : rs.tfPoints) mix(p.value), mix(p.rgba.x), mix(p.rgba.y), mix(p.rgba.z), mix(p.rgba.w);
  mix(rs.tf2dWidgets.size());
  for (const auto& w2 : rs.tf2dWidgets)
    mix(w2.intensity), mix(w2.radius), mix(w2.color.x), mix(w2.color.y), mix(w2.color.z), mix(w2.color.w),
        mix(static_cast<int>(w2.shape)), mix(w2.gradientLo), mix(w2.gradientHi), mix(w2.secondLo), mix(w2.secondHi);
  return k;
}

}  // namespace vislab::app
