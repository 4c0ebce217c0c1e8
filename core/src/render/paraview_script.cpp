// The pvpython text of a ParaViewView. ParaView 5.11's paraview.simple: the first Render resets the camera, so the
// camera goes in after it; the volume representation's BlendMode lists only Composite, Isosurface and Slice, so
// MIP and average go through the raw server-manager property, which every MPI rank applies.
#include "vislab/render/paraview_script.h"

#include "vislab/util/format.h"

#include <cstdio>

namespace vislab::render {

namespace {
std::string num(double x) {
  return util::formatNumber(x, 9);
}
std::string list(const std::vector<double>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? (i % 4 == 0 ? ",\n    " : ", ") : "") + num(v[i]);
  return out + "]";
}
std::string vec(glm::vec3 v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.9g, %.9g, %.9g]", v.x, v.y, v.z);
  return buf;
}

std::string header(const ParaViewView& v) {
  std::string s = "# The lab's volume view as a ParaView pipeline";
  s += v.madeBy.empty() ? ".\n" : " (made by: " + v.madeBy + ").\n";
  s += "#   pvbatch view.py --screenshot out.png [--size WxH]\n"
       "#   mpiexec -n 4 pvbatch view.py --screenshot out.png   (a .pvti's pieces are spread over the ranks)\n";
  if (v.animation.frames > 0)
    s += "#   pvbatch view.py --animate frames/frame.png   (the lab's movie: frame.0000.png ...)\n";
  if (v.skipped.empty()) return s + "# Every setting of the lab's view has its ParaView counterpart here.\n";
  s += "# Settings of the lab's view that ParaView has no counterpart for, left out:\n";
  for (const auto& k : v.skipped) s += "#   - " + k + "\n";
  return s;
}

std::string arguments(const ParaViewView& v) {
  std::string s =
      "import argparse\nimport os\n\nfrom paraview.simple import *\n\n"
      "parser = argparse.ArgumentParser(description=\"Render the exported vislab view with ParaView.\")\n"
      "parser.add_argument(\"--screenshot\", help=\"save the picture to this PNG file\")\n"
      "parser.add_argument(\"--size\", default=\"" +
      std::to_string(v.width) + "x" + std::to_string(v.height) + "\", help=\"image size WxH\")\n";
  if (v.animation.frames > 0)
    s += "parser.add_argument(\"--animate\", help=\"save the lab's movie through SaveAnimation: frames/frame.png "
         "(frame.0000.png ...) or movie.avi\")\n";
  return s +
         "args, _ = parser.parse_known_args()\n"
         "width, height = (int(x) for x in args.size.lower().split(\"x\"))\n\n";
}

// A series goes through ForceTime, which passes the scene's time on until the movie's step track drives it.
std::string reader(const ParaViewView& v) {
  std::string s = "here = os.path.dirname(os.path.abspath(__file__))\nreader = OpenDataFile(os.path.join(here, \"" +
                  v.dataFile + "\"))  # ParaView's reader for .vti / .pvti / .pvd (pieces over the MPI ranks)\n" +
                  "if \"PointArrayStatus\" in reader.ListProperties():  # a .pvd's reader reads every array\n"
                  "    reader.PointArrayStatus = [\"" +
                  v.arrayName + "\"]\n";
  if (!v.animation.series) return s + "source = reader\n\n";
  return s +
         "source = ForceTime(Input=reader)  # the data time: the scene's, or the movie's track below\n"
         "source.IgnorePipelineTime = 0\n"
         "scene = GetAnimationScene()\nscene.UpdateAnimationUsingDataTimeSteps()\nscene.AnimationTime = " +
         num(v.animation.stillTime) + "  # the time step the lab shows\n\n";
}

std::string setup(const ParaViewView& v) {
  return arguments(v) + reader(v) +
         "view = CreateView(\"RenderView\")\n"
         "view.ViewSize = [width, height]\n"
         "view.OrientationAxesVisibility = 0\n"
         "view.UseColorPaletteForBackground = 0\n"
         "view.Background = " +
         vec(v.background) +
         "\n"
         "view.UseLight = 0  # no light kit: one white headlight, as the lab's light at the eye\n"
         "light = AddLight(view=view)\n"
         "light.Coords = \"Headlight\"\n"
         "light.Intensity = 1.0\n\n";
}

std::string transferFunctions(const ParaViewView& v) {
  return "lut = GetColorTransferFunction(\"" + v.arrayName + "\")\nlut.AutomaticRescaleRangeMode = \"Never\"\n" +
         "lut.ColorSpace = \"RGB\"\npwf = GetOpacityTransferFunction(\"" + v.arrayName +
         "\")\npwf.AllowDuplicateScalars = 1\n\n";
}

// The points go in after the display is shown: Show and ColorBy rescale the functions to the data's range.
std::string transferPoints(const ParaViewView& v) {
  return "lut.RGBPoints = " + list(v.rgbPoints) + "\npwf.Points = " + list(v.opacityPoints) + "\n";
}

std::string material(const ParaViewView& v, const std::string& d) {
  if (!v.shade) return d + ".Ambient = 1.0\n" + d + ".Diffuse = 0.0\n" + d + ".Specular = 0.0\n";
  return d + ".Ambient = " + num(v.material.x) + "\n" + d + ".Diffuse = " + num(v.material.y) + "\n" + d +
         ".Specular = " + num(v.material.z) + "\n" + d + ".SpecularPower = " + num(v.material.w) + "\n";
}

std::string volumeDisplay(const ParaViewView& v) {
  std::string s =
      "display = Show(source, view)\ndisplay.SetRepresentationType(\"Volume\")\nColorBy(display, (\"POINTS\", \"" +
      v.arrayName +
      "\"))\ndisplay.LookupTable = lut\ndisplay.ScalarOpacityFunction = pwf\n"
      "display.ScalarOpacityUnitDistance = " +
      num(v.opacityUnitDistance) + "\ndisplay.Shade = " + (v.shade ? "1" : "0") + "\n";
  if (v.shade) s += material(v, "display");
  if (v.mode == ParaViewMode::Mip || v.mode == ParaViewMode::Average) {
    const char* what = v.mode == ParaViewMode::Mip ? "maximum-intensity" : "average-intensity";
    const char* value = v.mode == ParaViewMode::Mip ? "1" : "3";
    s += std::string("# The ") + what + " blend (vtkVolumeMapper blend mode " + value +
         ") is not in the representation's list; set the raw property.\n"
         "display.SMProxy.GetProperty(\"BlendMode\").SetElement(0, " +
         value + ")\ndisplay.SMProxy.UpdateVTKObjects()\n";
  }
  return s;
}

std::string contourDisplay(const ParaViewView& v) {
  return "contour = Contour(Input=source)\ncontour.ContourBy = [\"POINTS\", \"" + v.arrayName +
         "\"]\ncontour.Isosurfaces = [" + num(v.contourValue) +
         "]\ncontour.ComputeNormals = 1\n"
         "display = Show(contour, view)\ndisplay.SetRepresentationType(\"Surface\")\nColorBy(display, None)\n"
         "display.AmbientColor = " +
         vec(v.contourColor) + "\ndisplay.DiffuseColor = " + vec(v.contourColor) + "\n" + material(v, "display");
}

std::string sliceDisplay(const ParaViewView& v) {
  return "plane = Slice(Input=source)\nplane.SliceType = \"Plane\"\nplane.SliceType.Origin = " + vec(v.sliceOrigin) +
         "\nplane.SliceType.Normal = " + vec(v.sliceNormal) +
         "\ndisplay = Show(plane, view)\ndisplay.SetRepresentationType(\"Surface\")\nColorBy(display, (\"POINTS\", \"" +
         v.arrayName + "\"))\ndisplay.LookupTable = lut\n" + material(v, "display");
}
// ParaView's scene in Sequence mode has frame k at StartTime + k (EndTime - StartTime) / (n - 1): with EndTime
// D (n - 1) / n that is the lab's t_k = D k / n. Keyframe times are fractions of the scene, k / (n - 1).
std::string movieScene(const ParaViewAnimation& a) {
  const int n = a.frames;
  return "\n# The lab's movie: " + std::to_string(n) + " frames at t_k = " + num(a.seconds) + " k / " +
         std::to_string(n) +
         " s,\n# the camera at each frame a camera keyframe (ParaView's spline passes through each).\n"
         "scene = GetAnimationScene()\nscene.PlayMode = \"Sequence\"\nscene.StartTime = 0.0\nscene.EndTime = " +
         num(n > 1 ? a.seconds * (n - 1) / n : 0.0) + "\nscene.NumberOfFrames = " + std::to_string(n) +
         "\nframes = " + std::to_string(n) + "\n\n\ndef key_time(k):\n    return k / max(frames - 1, 1)\n\n\n";
}

std::string movieCameras(const ParaViewAnimation& a) {
  if (a.cameras.empty()) return "";
  std::string s = "movie_cameras = [  # position, focal point, view up, view angle, parallel scale\n";
  for (const CameraSpec& c : a.cameras)
    s += "    (" + vec(c.position) + ", " + vec(c.focalPoint) + ", " + vec(c.viewUp) + ", " + num(c.viewAngle) + ", " +
         num(c.parallelScale) + "),\n";
  return s +
         "]\ncamera_keys = []\nfor k, (p, f, u, a, s) in enumerate(movie_cameras):\n"
         "    key = CameraKeyFrame()\n    key.KeyTime = key_time(k)\n    key.Position = p\n"
         "    key.FocalPoint = f\n    key.ViewUp = u\n    key.ViewAngle = a\n    key.ParallelScale = s\n"
         "    camera_keys.append(key)\nGetCameraTrack(view=view).KeyFrames = camera_keys\n";
}

std::string movieTimes(const ParaViewAnimation& a) {
  if (a.dataTimes.empty() || !a.series) return "";
  std::string s = "movie_times = [";
  for (size_t k = 0; k < a.dataTimes.size(); ++k) s += (k ? ", " : "") + num(a.dataTimes[k]);
  return s +
         "]  # the data time of the series frame each movie frame shows\n"
         "source.IgnorePipelineTime = 1\n"
         "GetAnimationTrack(\"ForcedTime\", proxy=source).KeyFrames = [\n"
         "    CompositeKeyFrame(KeyTime=key_time(k), KeyValues=[t], Interpolation=\"Boolean\")\n"
         "    for k, t in enumerate(movie_times)]\n";
}

std::string movie(const ParaViewView& v) {
  const ParaViewAnimation& a = v.animation;
  if (a.frames <= 0) return "";
  return movieScene(a) + movieCameras(a) + movieTimes(a) +
         "if args.animate:\n"
         "    os.makedirs(os.path.dirname(os.path.abspath(args.animate)), exist_ok=True)\n"
         "    SaveAnimation(args.animate, view, ImageResolution=[width, height], FrameRate=" +
         std::to_string(a.fps) + ",\n                  FrameWindow=[0, frames - 1], TransparentBackground=0)\n";
}
}  // namespace

std::string paraViewScript(const ParaViewView& v) {
  std::string s = header(v) + setup(v) + transferFunctions(v);
  switch (v.mode) {
    case ParaViewMode::Contour:
      s += contourDisplay(v);
      break;
    case ParaViewMode::Slice:
      s += sliceDisplay(v);
      break;
    default:
      s += volumeDisplay(v);
  }
  s += transferPoints(v);
  s += "\nRender(view)  # the first Render resets the camera: the lab's camera goes in after it\n";
  s += cameraSpecPython(v.camera, "view");
  s += "Render(view)\nif args.screenshot:\n"
       "    SaveScreenshot(args.screenshot, view, ImageResolution=[width, height], TransparentBackground=0)\n";
  return s + movie(v);
}

}  // namespace vislab::render
