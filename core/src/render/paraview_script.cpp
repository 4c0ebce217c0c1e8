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
  if (v.skipped.empty()) return s + "# Every setting of the lab's view has its ParaView counterpart here.\n";
  s += "# Settings of the lab's view that ParaView has no counterpart for, left out:\n";
  for (const auto& k : v.skipped) s += "#   - " + k + "\n";
  return s;
}

std::string setup(const ParaViewView& v) {
  return "import argparse\nimport os\n\nfrom paraview.simple import *\n\n"
         "parser = argparse.ArgumentParser(description=\"Render the exported vislab view with ParaView.\")\n"
         "parser.add_argument(\"--screenshot\", help=\"save the picture to this PNG file\")\n"
         "parser.add_argument(\"--size\", default=\"" +
         std::to_string(v.width) + "x" + std::to_string(v.height) +
         "\", help=\"image size WxH\")\n"
         "args, _ = parser.parse_known_args()\n"
         "width, height = (int(x) for x in args.size.lower().split(\"x\"))\n\n"
         "here = os.path.dirname(os.path.abspath(__file__))\n"
         "reader = OpenDataFile(os.path.join(here, \"" +
         v.dataFile +
         "\"))  # ParaView's reader for .vti / .pvti (pieces over the MPI ranks)\n"
         "reader.PointArrayStatus = [\"" +
         v.arrayName +
         "\"]\n\n"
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
  return "lut = GetColorTransferFunction(\"" + v.arrayName +
         "\")\n"
         "lut.AutomaticRescaleRangeMode = \"Never\"\n"
         "lut.ColorSpace = \"RGB\"\n"
         "lut.RGBPoints = " +
         list(v.rgbPoints) + "\npwf = GetOpacityTransferFunction(\"" + v.arrayName +
         "\")\n"
         "pwf.AllowDuplicateScalars = 1\n"
         "pwf.Points = " +
         list(v.opacityPoints) + "\n\n";
}

std::string material(const ParaViewView& v, const std::string& d) {
  if (!v.shade) return d + ".Ambient = 1.0\n" + d + ".Diffuse = 0.0\n" + d + ".Specular = 0.0\n";
  return d + ".Ambient = " + num(v.material.x) + "\n" + d + ".Diffuse = " + num(v.material.y) + "\n" + d +
         ".Specular = " + num(v.material.z) + "\n" + d + ".SpecularPower = " + num(v.material.w) + "\n";
}

std::string volumeDisplay(const ParaViewView& v) {
  std::string s =
      "display = Show(reader, view)\ndisplay.SetRepresentationType(\"Volume\")\nColorBy(display, (\"POINTS\", \"" +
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
  return "contour = Contour(Input=reader)\ncontour.ContourBy = [\"POINTS\", \"" + v.arrayName +
         "\"]\ncontour.Isosurfaces = [" + num(v.contourValue) +
         "]\ncontour.ComputeNormals = 1\n"
         "display = Show(contour, view)\ndisplay.SetRepresentationType(\"Surface\")\nColorBy(display, None)\n"
         "display.AmbientColor = " +
         vec(v.contourColor) + "\ndisplay.DiffuseColor = " + vec(v.contourColor) + "\n" + material(v, "display");
}

std::string sliceDisplay(const ParaViewView& v) {
  return "plane = Slice(Input=reader)\nplane.SliceType = \"Plane\"\nplane.SliceType.Origin = " + vec(v.sliceOrigin) +
         "\nplane.SliceType.Normal = " + vec(v.sliceNormal) +
         "\ndisplay = Show(plane, view)\ndisplay.SetRepresentationType(\"Surface\")\nColorBy(display, (\"POINTS\", \"" +
         v.arrayName + "\"))\ndisplay.LookupTable = lut\n" + material(v, "display");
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
  s += "\nRender(view)  # the first Render resets the camera: the lab's camera goes in after it\n";
  s += cameraSpecPython(v.camera, "view");
  s += "Render(view)\nif args.screenshot:\n"
       "    SaveScreenshot(args.screenshot, view, ImageResolution=[width, height], TransparentBackground=0)\n";
  return s;
}

}  // namespace vislab::render
