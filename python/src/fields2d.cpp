// vislab.filters, isolines, colormap and png: the 2D core on numpy arrays (README: Python).
#include <algorithm>
#include <cstring>

#include "bindings.h"
#include "common.h"
#include "vislab/color/colormap.h"
#include "vislab/color/paraview_preset.h"
#include "vislab/field/grid2d.h"
#include "vislab/filters/gaussian.h"
#include "vislab/filters/image_metrics.h"
#include "vislab/filters/quantize.h"
#include "vislab/filters/sobel.h"
#include "vislab/io/png.h"
#include "vislab/isolines/marching_squares.h"
#include "vislab/isolines/polyline.h"
#include "vislab/render/raycaster.h"

namespace vislab::python {

namespace {
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// A 2D array (rows = y, columns = x, as `vislab filter` reads a .npy) as a grid of float32 values.
field::ScalarGrid gridOf(const py::array& in, const char* what) {
  const FloatArray a = realArray(in, what);
  if (!a || a.ndim() != 2 || a.shape(0) < 1 || a.shape(1) < 1)
    throw py::value_error(std::string(what) + ": expected a non-empty 2D array (rows = y, columns = x)");
  field::ScalarGrid g(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
  std::memcpy(g.data.data(), a.data(), g.size() * sizeof(float));
  return g;
}

// The grid as an array that owns it (no copy).
py::array arrayOf(field::ScalarGrid&& g) {
  auto* held = new field::ScalarGrid(std::move(g));
  py::capsule owner(held, [](void* p) { delete static_cast<field::ScalarGrid*>(p); });
  return py::array_t<float>({held->height, held->width}, held->data.data(), owner);
}

// Runs a filter, off the GIL where the field is large enough for that to pay (a 64 x 64 one takes microseconds: the
// release would cost a tenth of it). Filters are short: no Ctrl+C check.
template <typename F>
py::array filtered(const py::array& in, F f) {
  const field::ScalarGrid g = gridOf(in, "field");
  if (g.size() < 65536) return arrayOf(f(g));
  py::gil_scoped_release release;
  field::ScalarGrid out = f(g);
  py::gil_scoped_acquire acquire;
  return arrayOf(std::move(out));
}

filters::GradientPart sobelPartOf(const std::string& name) {
  return choice<filters::GradientPart>(filters::gradientPartNames(), "part", name);
}

// The stitched lines of one level: each an (N, 2) array of (x, y) = (column, row); a closed loop ends on its first
// point again, so that plotting the array draws the whole loop.
py::list linesOf(const std::vector<isolines::Segment>& segments) {
  py::list out;
  for (const auto& p : isolines::stitch(segments)) {
    const size_t n = p.points.size() + (p.closed ? 1 : 0);
    FloatArray a({static_cast<py::ssize_t>(n), py::ssize_t{2}});
    float* d = a.mutable_data();
    for (size_t i = 0; i < n; ++i) {
      const auto& q = p.points[i % p.points.size()];
      d[2 * i] = q.x, d[2 * i + 1] = q.y;
    }
    out.append(a);
  }
  return out;
}

py::array segmentsOf(const std::vector<isolines::Segment>& segments) {
  FloatArray a({static_cast<py::ssize_t>(segments.size()), py::ssize_t{4}});
  float* d = a.mutable_data();
  for (const auto& s : segments) *d++ = s.x0, *d++ = s.y0, *d++ = s.x1, *d++ = s.y1;
  return a;
}

py::object isolinesOf(const py::array& in, py::object levels, const std::string& decider, const std::string& interp,
                      bool periodic, bool segments) {
  const field::ScalarGrid g = gridOf(in, "field");
  isolines::Options o;
  o.decider = choice<isolines::Decider>(isolines::deciderNames(), "decider", decider);
  o.placement = choice<isolines::Placement>(isolines::placementNames(), "interp", interp);
  o.periodic = periodic;
  const bool one = !py::isinstance<py::sequence>(levels) && !py::isinstance<py::array>(levels);
  const std::vector<float> values = one ? std::vector<float>{levels.cast<float>()} : levels.cast<std::vector<float>>();
  std::vector<std::vector<isolines::Segment>> found(values.size());
  {
    py::gil_scoped_release release;
    for (size_t k = 0; k < values.size(); ++k) found[k] = isolines::marchingSquares(g, values[k], o);
  }
  py::list out;
  for (const auto& s : found) out.append(segments ? py::object(segmentsOf(s)) : py::object(linesOf(s)));
  return one ? out[0] : py::object(out);
}

// A colormap's table, or with presetFile a ParaView preset's (sampled as ParaView looks it up, `vislab colormap
// --preset-file F --name N`).
py::array colormapOf(const std::string& name, int n, const std::string& presetFile) {
  if (n < 1 || n > 65536) throw py::value_error("n: " + std::to_string(n) + " must be within 1..65536");
  std::vector<color::Rgb> table;
  if (!presetFile.empty()) {
    py::gil_scoped_release release;
    const auto presets = color::readPresetFile(presetFile);
    table = color::presetTable(color::findPreset(presets, name, presetFile), n);
  } else {
    const int i = color::colormapNames().find(name);
    if (i < 0)
      throw py::value_error("name: '" + name + "' is not a colormap: choose " + color::colormapNames().choices());
    table = color::colormapTable(static_cast<color::ColormapKind>(i), n);
  }
  FloatArray a({static_cast<py::ssize_t>(table.size()), py::ssize_t{3}});  // a categorical preset: its own colours
  float* d = a.mutable_data();
  for (const auto& c : table) *d++ = c.r, *d++ = c.g, *d++ = c.b;
  return a;
}

// An (H, W), (H, W, 3) or (H, W, 4) image as 8-bit pixels with `channels` per pixel (1 for a grey image, else as
// given; `opaque`: RGBA's alpha 255, as a render over its background): uint8 as they are, floats clamped to [0, 1]
// and rounded as `vislab render --out F.png` writes them.
struct Pixels8 {
  int width = 0, height = 0, channels = 0;
  std::vector<uint8_t> bytes;
};
Pixels8 pixels8(const py::array& in, const char* what, bool opaque) {
  const bool bytes8 = py::isinstance<py::array_t<uint8_t>>(in);
  const auto a = realArray(in, what);
  if (!a || (a.ndim() != 2 && a.ndim() != 3) || (a.ndim() == 3 && a.shape(2) != 3 && a.shape(2) != 4))
    throw py::value_error(std::string(what) + ": expected an (H, W), (H, W, 3) or (H, W, 4) array");
  Pixels8 p{
      static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)), a.ndim() == 3 ? static_cast<int>(a.shape(2)) : 1, {}};
  p.bytes.resize(static_cast<size_t>(p.width) * p.height * p.channels);
  const float* d = a.data();
  for (size_t i = 0; i < p.bytes.size(); ++i) {
    const bool alpha = p.channels == 4 && i % 4 == 3;
    p.bytes[i] = bytes8            ? static_cast<uint8_t>(d[i])
                 : alpha && opaque ? uint8_t{255}
                                   : vislab::render::channelByte(d[i]);
  }
  return p;
}

// PNG bytes of an image (pixels8, alpha opaque).
py::bytes pngOf(const py::array& in) {
  const Pixels8 p = pixels8(in, "image", true);
  const auto bytes = io::encodePng(p.width, p.height, p.channels, p.bytes.data());
  return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

// The same picture as RGBA, 4 bytes a pixel (what the image metrics read).
std::vector<uint8_t> rgba8(const py::array& in, const char* what, int& w, int& h) {
  const Pixels8 p = pixels8(in, what, true);
  w = p.width, h = p.height;
  std::vector<uint8_t> out(static_cast<size_t>(w) * h * 4, 255);
  for (size_t i = 0; i < static_cast<size_t>(w) * h; ++i)
    for (int c = 0; c < 3; ++c) out[4 * i + c] = p.bytes[i * p.channels + (p.channels == 1 ? 0 : c)];
  return out;
}

// The numbers of `vislab compare --json` for two pictures.
py::dict compareOf(const py::array& a, const py::array& b) {
  int wa = 0, ha = 0, wb = 0, hb = 0;
  const auto pa = rgba8(a, "a", wa, ha), pb = rgba8(b, "b", wb, hb);
  filters::ImageDifference d;
  {
    py::gil_scoped_release release;
    d = filters::compareImages({wa, ha, pa.data()}, {wb, hb, pb.data()});
  }
  py::dict out;
  out["max"] = py::make_tuple(d.max[0], d.max[1], d.max[2]);
  out["mean"] = py::make_tuple(d.mean[0], d.mean[1], d.mean[2]);
  out["psnr"] = d.psnr;
  out["ssim"] = d.ssim;
  out["over_1_255"] = d.over1of255;
  return out;
}
}  // namespace

void bindFields2d(py::module_& m) {
  auto f = m.def_submodule("filters", "The course's preprocessing filters on 2D fields (periodic borders)");
  f.def(
      "gaussian", [](const py::array& a) { return filtered(a, filters::gaussianBlur3x3); }, py::arg("field"),
      "The 3 x 3 Gaussian [1 2 1; 2 4 2; 1 2 1] / 16 (as `vislab filter --op gaussian`).");
  f.def(
      "sobel",
      [](const py::array& a, const std::string& part) {
        const auto p = sobelPartOf(part);
        return filtered(a, [p](const field::ScalarGrid& g) { return filters::sobelPart(g, p); });
      },
      py::arg("field"), py::arg("part") = "magnitude", "A part of the Sobel gradient: x, y, magnitude or direction.");
  f.def(
      "quantize",
      [](const py::array& a, int bits) {
        if (!filters::isValidQuantizationBits(bits))
          throw py::value_error("bits: " + std::to_string(bits) + " must be 1, 2, 4 or 8");
        return filtered(a, [bits](const field::ScalarGrid& g) { return filters::quantize(g, bits); });
      },
      py::arg("field"), py::arg("bits"), "Quantizes to 2^bits levels over the field's range.");
  m.def("isolines", &isolinesOf, py::arg("field"), py::arg("levels"), py::arg("decider") = "asymptotic",
        py::arg("interp") = "linear", py::arg("periodic") = false, py::arg("segments") = false,
        "Marching squares. levels: one value (a list of (N, 2) arrays of (x, y) = (column, row), a closed loop "
        "ending on its first point) or a sequence of values (a list per value). segments=True: an (M, 4) array of "
        "x0, y0, x1, y1 per level instead, as `vislab isolines --out F.json` lists them.");
  m.def("colormap", &colormapOf, py::arg("name"), py::arg("n") = 256, py::arg("preset_file") = "",
        "An (n, 3) float32 table of a colormap, or with preset_file of the ParaView preset called name in that file "
        "(Choose Preset > Export), sampled as ParaView looks it up (a categorical preset: its own colours).");
  m.def(
      "presets",
      [](const std::string& path) {
        std::vector<std::string> names;
        for (const auto& p : color::readPresetFile(path)) names.push_back(p.name);
        return names;
      },
      py::arg("preset_file"), "The names of the presets in a ParaView preset file.");
  m.def("compare", &compareOf, py::arg("a"), py::arg("b"),
        "How far apart two pictures are, as `vislab compare --json`: max and mean |a - b| per channel (0..1), psnr "
        "(dB; inf when equal), ssim (of the luminance, as scikit-image) and over_1_255 (the share of pixels with a "
        "channel off by more than 1/255). Images as png() takes them.");
  m.def("png", &pngOf, py::arg("image"), "PNG bytes of an image (float in [0, 1], or uint8).");
}

}  // namespace vislab::python
