// Command-line round trips of the built binary, checked against hand-computed values.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "binary.h"
#include "vislab/color/colormap.h"
#include "vislab/io/npy.h"
#include "vislab/io/png.h"
#include "vislab/io/volume_series.h"

using namespace vislab::test;
namespace io = vislab::io;

TEST_CASE("vislab --help lists the subcommands") {
  const auto r = runVislab("--help");
  CHECK(r.code == 0);
  for (const char* sub : {"colormap", "filter", "smoke", "isolines", "info", "convert", "sample", "render", "compare",
                          "streamlines", "lic"})
    CHECK(r.output.find(sub) != std::string::npos);
}

TEST_CASE("colormap: turbo with 7 colours as CSV") {
  const std::string out = tmp("turbo7.csv");
  const auto r = runVislab("colormap turbo --colors 7 --out " + out);
  REQUIRE(r.code == 0);
  std::ifstream f(out);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(f, line)) lines.push_back(line);
  REQUIRE(lines.size() == 7);
  float rr, g, b;
  char c1, c2;
  std::istringstream(lines[0]) >> rr >> c1 >> g >> c2 >> b;
  CHECK(rr == doctest::Approx(0.18995));  // Google's first Turbo entry
  CHECK(b == doctest::Approx(0.23217));
  const auto* t = vislab::color::turboTable();
  std::istringstream(lines[1]) >> rr >> c1 >> g >> c2 >> b;
  CHECK(g == doctest::Approx(0.5 * (t[42].g + t[43].g)).epsilon(1e-4));
  CHECK(runVislab("colormap nosuchmap --out " + out).code != 0);
  CHECK(runVislab("colormap turbo --colors 1 --out " + out).output.find("error: --colors 1") != std::string::npos);
}

TEST_CASE("colormap: a ParaView preset file is listed, sampled in its colour space, and the lab's maps export to it") {
  const std::string presets = tmp("presets.json"), out = tmp("preset5.csv"), exported = tmp("viridis_preset.json");
  std::ofstream(presets) << R"([{"Name": "Red to magenta", "ColorSpace": "HSV", "RGBPoints": [0, 1, 0, 0, 4, 1, 0, 1]},
    {"Name": "Two", "ColorSpace": "RGB", "RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1], "Points": [0, 0, 0.5, 0, 1, 1, 0.5, 0]}])";
  const auto list = runVislab("colormap --preset-file " + presets + " --list");
  REQUIRE(list.code == 0);
  CHECK(list.output.find("Red to magenta\tHSV") != std::string::npos);
  CHECK(list.output.find("Two\tRGB, with opacity") != std::string::npos);
  REQUIRE(runVislab("colormap --preset-file " + presets + " --name 'Red to magenta' --colors 5 --out " + out).code ==
          0);
  std::ifstream f(out);
  std::vector<std::string> lines;
  for (std::string line; std::getline(f, line);) lines.push_back(line);
  REQUIRE(lines.size() == 5);
  CHECK(lines[2] == "0.000000,1.000000,0.500000");  // hue 5/12 at the middle: HSV without wrap (by hand)
  const auto missing = runVislab("colormap --preset-file " + presets + " --name Nope --out " + out);
  CHECK(missing.code != 0);
  CHECK(missing.output.find("error: " + presets + ": preset 'Nope': not in the file; it has Red to magenta, Two") !=
        std::string::npos);
  // The lab's map exported as a preset and sampled back gives the lab's own colours (4 nodes, 4 samples: exact).
  const std::string direct = tmp("viridis4.csv");
  REQUIRE(runVislab("colormap viridis --colors 4 --out " + direct).code == 0);
  REQUIRE(runVislab("colormap viridis --colors 4 --out " + exported).code == 0);
  const auto back =
      runVislab("colormap --preset-file " + exported + " --name 'vislab viridis' --colors 4 --out " + out);
  REQUIRE(back.code == 0);
  auto text = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(text(out) == text(direct));
  CHECK(text(exported).find("\"ColorSpace\": \"RGB\"") != std::string::npos);
}

TEST_CASE("filter: gaussian and sobel on a hand-made field") {
  vislab::field::ScalarGrid g(4, 4, 0.0f);
  g.at(0, 0) = 16.0f;
  const std::string in = tmp("impulse.npy"), out = tmp("blur.npy");
  io::writeGridNpy(in, g);
  auto r = runVislab("filter " + in + " --op gaussian --out " + out);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  auto b = io::gridFromNpy(io::readNpy(out), out);
  CHECK(b.at(0, 0) == doctest::Approx(4.0));
  CHECK(b.at(3, 3) == doctest::Approx(1.0));  // wrapped corner
  // Ramp in x: gx = 4 * 2 = 8 inside.
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) g.at(x, y) = static_cast<float>(x);
  io::writeGridNpy(in, g);
  r = runVislab("filter " + in + " --op sobel-x --out " + out + " --repeat 3");
  REQUIRE(r.code == 0);
  CHECK(r.output.find("filter: median ") != std::string::npos);
  CHECK(r.output.find("over 3 runs") != std::string::npos);
  b = io::gridFromNpy(io::readNpy(out), out);
  CHECK(b.at(1, 2) == doctest::Approx(8.0));
  CHECK(b.at(0, 2) == doctest::Approx(4.0 * (1.0 - 3.0)));
  r = runVislab("filter " + in + " --op quantize --bits 1 --out " + out);
  REQUIRE(r.code == 0);
  b = io::gridFromNpy(io::readNpy(out), out);
  CHECK(b.at(0, 0) == 0.0f);
  CHECK(b.at(3, 0) == 1.0f);  // u = 255 -> 255 >> 7 = 1
  CHECK(b.at(1, 0) == 0.0f);  // u = 85
}

TEST_CASE("filter: bad input gives error: and a non-zero exit") {
  const std::string out = tmp("bad_out.npy");
  auto r = runVislab("filter /nonexistent.npy --op gaussian --out " + out);
  CHECK(r.code == 1);
  CHECK(r.output.rfind("error: /nonexistent.npy: ", 0) == 0);
  // 1D and 3D arrays.
  const float d[8] = {};
  io::writeNpy(tmp("one.npy"), {8}, d);
  io::writeNpy(tmp("three.npy"), {2, 2, 2}, d);
  CHECK(runVislab("filter " + tmp("one.npy") + " --op gaussian --out " + out).output.find("expected a 2D array") !=
        std::string::npos);
  CHECK(runVislab("filter " + tmp("three.npy") + " --op gaussian --out " + out).code == 1);
  // --bits 3, unknown op.
  io::writeNpy(tmp("two.npy"), {2, 4}, d);
  r = runVislab("filter " + tmp("two.npy") + " --op quantize --bits 3 --out " + out);
  CHECK(r.code == 1);
  CHECK(r.output.find("error: --bits 3") != std::string::npos);
  CHECK(runVislab("filter " + tmp("two.npy") + " --op blur --out " + out).code == 1);
  // Truncated file and a wrong dtype.
  {
    const auto bytes = io::readFileBytes(tmp("two.npy"));
    std::ofstream(tmp("trunc.npy"), std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), bytes.size() - 5);
    std::string hdr(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    hdr.replace(hdr.find("<f4"), 3, "<c8");
    std::ofstream(tmp("complex.npy"), std::ios::binary) << hdr;
  }
  r = runVislab("filter " + tmp("trunc.npy") + " --op gaussian --out " + out);
  CHECK(r.code == 1);
  CHECK(r.output.find("truncated") != std::string::npos);
  r = runVislab("filter " + tmp("complex.npy") + " --op gaussian --out " + out);
  CHECK(r.code == 1);
  CHECK(r.output.find("unsupported dtype") != std::string::npos);
}

TEST_CASE("smoke: deterministic output of the requested size, errors for bad parameters") {
  const std::string a = tmp("smoke_a.npy"), b = tmp("smoke_b.npy");
  REQUIRE(runVislab("smoke --dim 32 --steps 40 --field density --out " + a).code == 0);
  REQUIRE(runVislab("smoke --dim 32 --steps 40 --field density --out " + b).code == 0);
  const auto fa = io::readNpy(a), fb = io::readNpy(b);
  REQUIRE(fa.shape.size() == 2);
  CHECK(fa.shape[0] == 32);
  CHECK(fa.data == fb.data);
  float mx = 0;
  for (float v : fa.data) mx = std::max(mx, v);
  CHECK(mx > 0.1f);  // the scripted stirring put density in
  REQUIRE(runVislab("smoke --dim 32 --steps 40 --field velocity --out " + b).code == 0);
  CHECK(runVislab("smoke --dim 33 --out " + a).code == 1);
  CHECK(runVislab("smoke --dim 32 --field pressure --out " + a).output.find("error: --field pressure") !=
        std::string::npos);
}

TEST_CASE("smoke --every: a series of frames, each the field a run of that many steps ends with") {
  const std::string dir = tmp("smoke_series");
  std::filesystem::remove_all(dir);
  auto r = runVislab("smoke --dim 32 --steps 40 --every 20 --out " + dir + "/");
  REQUIRE_MESSAGE(r.code == 0, r.output);
  CHECK(r.output.find("smoke: 2 frames (every 20 of 40 steps)") != std::string::npos);
  // Frame at step 20 = the last field of a 20-step run (the stirring is scripted by step): density and velocity.
  REQUIRE(runVislab("smoke --dim 32 --steps 20 --out " + tmp("smoke20.npy")).code == 0);
  CHECK(io::readNpy(dir + "/density_000020.npy").data == io::readNpy(tmp("smoke20.npy")).data);
  REQUIRE(runVislab("smoke --dim 32 --steps 40 --field velocity --out " + tmp("smoke40v.npy")).code == 0);
  const auto v40 = io::readNpy(dir + "/velocity_000040.npy");
  CHECK(v40.shape == std::vector<size_t>{32, 32, 2});
  CHECK(v40.data == io::readNpy(tmp("smoke40v.npy")).data);
  // The files are a series whose times are the steps.
  const auto series = io::openSeries(dir + "/velocity_%06d.npy");
  REQUIRE(series.size() == 2);
  CHECK(series.frames[1].time == 40.0);
  // One (T, H, W) array of --field.
  REQUIRE(runVislab("smoke --dim 32 --steps 40 --every 10 --field speed --out " + tmp("speed_t.npy")).code == 0);
  CHECK(io::readNpy(tmp("speed_t.npy")).shape == std::vector<size_t>{4, 32, 32});
  r = runVislab("smoke --dim 32 --steps 10 --every 20 --out " + dir + "/");
  CHECK(r.output.rfind("error: --every 20: must be 1..--steps", 0) == 0);
  CHECK(runVislab("smoke --dim 32 --steps 10 --every 5 --out " + tmp("x.png")).code == 1);
}

TEST_CASE("isolines: JSON of a hand-made diamond, SVG, and the documented bad inputs") {
  vislab::field::ScalarGrid g(3, 3, 0.0f);
  g.at(1, 1) = 2.0f;
  const std::string in = tmp("diamond.npy"), json = tmp("diamond.json"), svg = tmp("diamond.svg");
  io::writeGridNpy(in, g);
  auto r = runVislab("isolines " + in + " --count 1 --range 1,1 --interp linear --decider midpoint --out " + json);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  std::ifstream f(json);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  CHECK(text.find("{\"isolines\": [") == 0);
  CHECK(text.find("\"value\": 1,") != std::string::npos);
  // Four segments, the crossings halfway from 0 to 2: (0.5, 1), (1, 0.5), (1.5, 1), (1, 1.5).
  CHECK(text.find("[1, 0.5, 0.5, 1]") != std::string::npos);
  size_t n = 0;
  for (size_t p = text.find("], ["); p != std::string::npos; p = text.find("], [", p + 1)) ++n;
  CHECK(n == 3);  // four segments: three separators
  r = runVislab("isolines " + in + " --count 3 --out " + svg);
  REQUIRE(r.code == 0);
  std::ifstream fs(svg);
  const std::string s((std::istreambuf_iterator<char>(fs)), std::istreambuf_iterator<char>());
  CHECK(s.find("<svg") == 0);
  CHECK(s.find("Z\"") != std::string::npos);  // the diamond is a closed path
  CHECK(runVislab("isolines " + in + " --count 0 --out " + json).output.find("error: --count 0") != std::string::npos);
  r = runVislab("isolines " + in + " --count 2 --range 5,1 --out " + json);
  CHECK(r.code == 1);
  CHECK(r.output.find("min is greater than max") != std::string::npos);
  CHECK(runVislab("isolines " + in + " --decider magic --out " + json).code == 1);
  // NaN values and a constant field: no crash, an empty list.
  g.at(0, 0) = std::nanf("");
  io::writeGridNpy(in, g);
  CHECK(runVislab("isolines " + in + " --count 2 --range 0.5,1.5 --out " + json).code == 0);
  io::writeGridNpy(in, vislab::field::ScalarGrid(4, 4, 3.0f));
  CHECK(runVislab("isolines " + in + " --count 4 --out " + json).code == 0);
}

TEST_CASE("info, convert and sample on a built-in volume and a file") {
  auto r = runVislab("info builtin:marschner-lobb:41");
  REQUIRE(r.code == 0);
  CHECK(r.output.find("dims: 41 41 41") != std::string::npos);
  CHECK(r.output.find("spacing: 1 1 1") != std::string::npos);
  CHECK(r.output.find("type: float32") != std::string::npos);
  CHECK(r.output.find("range: ") != std::string::npos);
  // A linear volume written as .nrrd, converted to .nii.gz and .fld, and sampled at known points.
  const std::string npy = tmp("lin.npy"), nii = tmp("lin.nii.gz"), fld = tmp("lin.fld");
  std::vector<float> d(4 * 3 * 2);
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 4; ++x) d[(z * 3 + y) * 4 + x] = static_cast<float>(x + 4 * y + 12 * z);
  io::writeNpy(npy, {2, 3, 4}, d.data());
  REQUIRE(runVislab("convert " + npy + " " + nii).code == 0);
  REQUIRE(runVislab("convert " + nii + " " + fld).code == 0);
  r = runVislab("info " + fld);
  CHECK(r.output.find("dims: 4 3 2") != std::string::npos);
  CHECK(r.output.find("type: uint8") != std::string::npos);
  CHECK(r.output.find("range: 0 23") != std::string::npos);
  const float pts[] = {1.5f, 0.5f, 0.5f, 3, 2, 1, -1, 0, 0, 0.25f, 1, 0};
  io::writeNpy(tmp("pts.npy"), {4, 3}, pts);
  r = runVislab("sample " + fld + " --points " + tmp("pts.npy") + " --interp linear --out " + tmp("vals.npy") +
                " --repeat 2");
  REQUIRE_MESSAGE(r.code == 0, r.output);
  CHECK(r.output.find("sample: median") != std::string::npos);
  const auto vals = io::readNpy(tmp("vals.npy"));
  REQUIRE(vals.data.size() == 4);
  CHECK(vals.data[0] == doctest::Approx(1.5 + 4 * 0.5 + 12 * 0.5));  // linear: exact
  CHECK(vals.data[1] == doctest::Approx(23.0));
  CHECK(vals.data[2] == 0.0f);  // outside the box
  CHECK(vals.data[3] == doctest::Approx(0.25 + 4));
  r = runVislab("sample " + fld + " --points " + tmp("pts.npy") + " --interp nearest --out " + tmp("vals.npy"));
  CHECK(io::readNpy(tmp("vals.npy")).data[3] == doctest::Approx(4.0));
  // Errors.
  CHECK(runVislab("info /nonexistent.nrrd").output.rfind("error: /nonexistent.nrrd: ", 0) == 0);
  CHECK(runVislab("info builtin:teapot").code == 1);
  CHECK(runVislab("convert " + npy + " " + tmp("x.xyz")).output.find("unknown volume format") != std::string::npos);
  CHECK(runVislab("sample " + fld + " --points " + npy + " --out " + tmp("v.npy")).output.find("shape (M, 3)") !=
        std::string::npos);
  CHECK(runVislab("sample " + fld + " --points " + tmp("pts.npy") + " --interp sinc --out " + tmp("v.npy")).code == 1);
}

TEST_CASE("a series on the command line: info lists its times, --frame and --time pick a frame, errors") {
  // Three frames of a numbered pattern (their numbers are their times), each a constant volume of 10 k.
  const std::string dir = tmp("series");
  std::filesystem::create_directories(dir);
  for (int k : {1, 2, 4}) {
    std::vector<float> d(4 * 3 * 2, 10.0f * static_cast<float>(k));
    io::writeNpy(dir + "/f_" + std::to_string(k) + ".npy", {2, 3, 4}, d.data());
  }
  const std::string pattern = "'" + dir + "/f_%d.npy'";
  auto r = runVislab("info " + pattern);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  CHECK(r.output.find("time steps: 3, t = 1 .. 4\n") != std::string::npos);
  r = runVislab("info --json " + pattern + " --frame 2");
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.output);
  CHECK(j["frames"] == 3);
  CHECK(j["times"] == nlohmann::json::array({1.0, 2.0, 4.0}));
  CHECK(j["time_unit"] == "");
  CHECK(j["range"][1] == 40.0);  // frame 2: the file numbered 4
  CHECK(runVislab("info " + pattern + " --time 3.5").output.find("range: 20 20") != std::string::npos);  // t = 2
  const float pts[] = {0, 0, 0};
  io::writeNpy(tmp("series_pts.npy"), {1, 3}, pts);
  r = runVislab("sample " + pattern + " --points " + tmp("series_pts.npy") + " --out " + tmp("v.npy"));
  CHECK(io::readNpy(tmp("v.npy")).data[0] == 10.0f);
  CHECK(r.output.find("note: " + dir + "/f_%d.npy: a series of 3 frames: the first is read") != std::string::npos);
  r = runVislab("info " + pattern + " --frame 3");
  CHECK(r.code == 1);
  CHECK(r.output.rfind("error: " + dir + "/f_%d.npy: no frame 3: the series has 3", 0) == 0);
  CHECK(runVislab("info " + pattern + " --frame 1 --time 2").code != 0);  // one or the other
  r = runVislab("info '" + dir + "/g_%d.npy'");
  CHECK(r.output.rfind("error: " + dir + "/g_%d.npy: no file matches", 0) == 0);
  // convert: every frame into a .pvd (its .vti files beside it, the times kept), and back out to a pattern.
  r = runVislab("convert " + pattern + " " + dir + "/joined.pvd");
  REQUIRE_MESSAGE(r.code == 0, r.output);
  CHECK(std::filesystem::exists(dir + "/joined_0002.vti"));
  r = runVislab("info --json " + dir + "/joined.pvd --frame 1");
  REQUIRE_MESSAGE(r.code == 0, r.output);
  const auto back = nlohmann::json::parse(r.output);
  CHECK(back["times"] == nlohmann::json::array({1.0, 2.0, 4.0}));
  CHECK(back["range"][1] == 20.0);
  r = runVislab("convert " + dir + "/joined.pvd '" + dir + "/split_%02d.nrrd'");
  REQUIRE_MESSAGE(r.code == 0, r.output);
  CHECK(runVislab("info " + dir + "/split_02.nrrd").output.find("range: 40 40") != std::string::npos);
  CHECK(runVislab("convert " + pattern + " '" + dir + "/bad_%d_%d.nrrd'").output.find("one %d") != std::string::npos);
  // --series-range: MIP maps over every frame's values, 10 .. 40 (frame 1, all 20: a third of the way), where a frame
  // alone is a constant volume (white).
  auto centre = [&](const std::string& extra) {
    const auto rr =
        runVislab("render " + pattern + " --frame 1 --mode mip --size 16x16 --out " + tmp("sr.png") + extra);
    REQUIRE_MESSAGE(rr.code == 0, rr.output);
    const auto img = io::decodePng(io::readFileBytes(tmp("sr.png")), "sr.png");
    return static_cast<int>(img.rgba[(8 * 16 + 8) * 4]);
  };
  CHECK(centre("") == 255);
  CHECK(std::abs(centre(" --series-range") - 85) <= 1);
  // Into one 4D NIfTI, and nibabel (an independent reader) finds nibabel's example again: voxels, affine, time step.
  const std::string ex4d = "/usr/lib/python3/dist-packages/nibabel/tests/data/example4d.nii.gz";
  r = runVislab("convert " + pattern + " " + dir + "/joined.nii.gz");
  REQUIRE_MESSAGE(r.code == 0, r.output);
  CHECK(runVislab("info " + dir + "/joined.nii.gz").output.find("time steps: 3, t = 1 .. 4 s") != std::string::npos);
  CHECK(r.output.find("not evenly spaced") != std::string::npos);  // 1, 2, 4: written with the mean step 1.5
  if (std::filesystem::exists(ex4d) && std::system("/usr/bin/python3 -c 'import nibabel' 2>/dev/null") == 0) {
    REQUIRE(runVislab("convert " + ex4d + " " + dir + "/ex4d.nii.gz").code == 0);
    const std::string check =
        "/usr/bin/python3 -c \"import nibabel as n, numpy as np; a = n.load('" + ex4d + "'); b = n.load('" + dir +
        "/ex4d.nii.gz'); print(a.shape == b.shape, " +
        "np.abs(a.get_fdata() - b.get_fdata()).max(), np.abs(a.affine - b.affine).max() < 1e-5, " +
        "b.header.get_zooms()[3], b.header.get_xyzt_units())\"";
    FILE* p = popen(check.c_str(), "r");
    char line[256] = {};
    REQUIRE(p);
    CHECK(std::fgets(line, sizeof line, p) != nullptr);
    pclose(p);
    CHECK(std::string(line) == "True 0.0 True 2000.0 ('mm', 'sec')\n");
  }
}

TEST_CASE("compare: the numbers of two pictures as JSON, the difference picture, and the documented errors") {
  const std::string data = std::string(VISLAB_SOURCE_DIR) + "/tests/core/data/";
  const std::string a = data + "metrics_a.png", b = data + "metrics_b.png", diff = tmp("compare_diff.png");
  std::filesystem::remove(diff);
  auto r = runVislab("compare " + a + " " + b + " --json --out " + diff + " --gain 4");
  REQUIRE_MESSAGE(r.code == 0, r.output);
  // scikit-image's values for this pair (tests/reference/image_metrics.py).
  const auto number = [&](const std::string& key) {
    const size_t at = r.output.find("\"" + key + "\":");
    REQUIRE(at != std::string::npos);
    return std::stod(r.output.substr(at + key.size() + 3));
  };
  CHECK(std::abs(number("ssim") - 0.859907) < 1e-3);
  CHECK(std::abs(number("psnr") - 21.072740) < 1e-3);
  CHECK(std::abs(number("over_1_255") - 0.997070) < 1e-6);
  CHECK(r.output.find("\"max\":[0.15686") != std::string::npos);
  const auto d = io::decodePng(io::readFileBytes(diff), diff);
  CHECK(d.width == 64);
  CHECK(d.height == 48);
  r = runVislab("compare " + a + " " + a + " --json");
  CHECK(r.output.find("\"psnr\":null") != std::string::npos);
  CHECK(r.output.find("\"ssim\":1.0") != std::string::npos);
  r = runVislab("compare " + a + " " + a);
  CHECK(r.output.find("PSNR   infinite (identical)") != std::string::npos);
  // Different sizes, a missing file, something that is no picture: error: and exit 1.
  const std::string small = tmp("compare_small.png");
  const std::vector<uint8_t> px(4 * 4 * 3, 10);
  io::writePng(small, 4, 4, 3, px.data());
  r = runVislab("compare " + a + " " + small);
  CHECK(r.code == 1);
  CHECK(r.output.find("error: " + small + ": is 4x4, " + a + " is 64x48: compare needs one size") != std::string::npos);
  r = runVislab("compare " + a + " " + tmp("no_such.png"));
  CHECK(r.code == 1);
  CHECK(r.output.find("error: ") != std::string::npos);
  r = runVislab("compare " + a + " " + data + "../test_image_metrics.cpp");
  CHECK(r.code == 1);
  CHECK(r.output.find("not a readable image") != std::string::npos);
}

namespace {
std::string readText(const std::string& path) {
  const auto bytes = io::readFileBytes(path);
  return std::string(bytes.begin(), bytes.end());
}
}  // namespace

TEST_CASE("render --trace-pixel: a slab's ray as CSV, sample by sample, with its stop; JSON; bad input") {
  // (Z, Y, X) = (20, 4, 4): value 1 for z in [5, 14]; the TF gives value 1 opacity 0.25, red.
  std::vector<float> vox(20 * 4 * 4, 0.0f);
  for (int z = 5; z <= 14; ++z)
    for (int i = 0; i < 16; ++i) vox[z * 16 + i] = 1.0f;
  const std::string vol = tmp("trace_slab.npy"), tf = tmp("trace_tf.json"), csv = tmp("trace.csv");
  io::writeNpy(vol, {20, 4, 4}, vox.data());
  std::ofstream(tf) << R"({"points": [[0, 1, 0, 0, 0], [1, 1, 0, 0, 0.25]]})";
  const std::string base = "render " + vol + " --view +z --ortho --size 4x4 --tf " + tf + " --no-skipping";
  auto r = runVislab(base + " --trace-pixel 1,1 --trace-out " + csv);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  std::istringstream in(readText(csv));
  std::string line;
  std::getline(in, line);
  CHECK(line == "t,x,y,z,value,r,g,b,a,alpha,acc_r,acc_g,acc_b,acc_a,gradient,skipped");
  std::vector<std::vector<double>> rows;
  std::string stop;
  while (std::getline(in, line)) {
    if (line.rfind("# stop: ", 0) == 0) {
      stop = line;
      break;
    }
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    REQUIRE(row.size() == 16);
    rows.push_back(row);
  }
  REQUIRE(rows.size() == 20);  // z = 0 .. 19, one voxel apart
  for (int z = 0; z < 20; ++z) {
    INFO(z);
    const int inside = std::clamp(z - 4, 0, 10);
    CHECK(rows[z][3] == doctest::Approx(z));                               // z
    CHECK(rows[z][0] - rows[0][0] == doctest::Approx(z));                  // t, step 1
    CHECK(rows[z][9] == doctest::Approx(z >= 5 && z <= 14 ? 0.25 : 0.0));  // alpha
    CHECK(rows[z][13] == doctest::Approx(1.0 - std::pow(0.75, inside)));   // acc_a
  }
  CHECK(stop.rfind("# stop: left-box at t=", 0) == 0);
  CHECK(std::stod(stop.substr(std::string("# stop: left-box at t=").size())) == doctest::Approx(rows[19][0]));
  // The GPU's TRACE variant records the same rows (t, value, opacity, accumulation) and the same stop.
  const std::string gpuCsv = tmp("trace_gpu.csv");
  r = runVislab(base + " --backend gpu --trace-pixel 1,1 --trace-out " + gpuCsv);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  const std::string gpuText = readText(gpuCsv);
  CHECK(std::count(gpuText.begin(), gpuText.end(), '\n') == 22);  // header, 20 samples, stop
  CHECK(gpuText.find("# stop: left-box at t=") != std::string::npos);
  // JSON has the same samples and the stop.
  const std::string json = tmp("trace.json");
  r = runVislab(base + " --trace-pixel 1,1 --trace-out " + json);
  REQUIRE(r.code == 0);
  CHECK(readText(json).find("\"stop\": \"left-box\"") != std::string::npos);
  // Bad input: outside the image, malformed, without --trace-out, an unknown extension.
  for (const char* bad : {" --trace-pixel 4,0 --trace-out x.csv", " --trace-pixel 1 --trace-out x.csv",
                          " --trace-pixel 1,1", " --trace-pixel 1,1 --trace-out x.txt"}) {
    INFO(bad);
    r = runVislab(base + bad);
    CHECK(r.code == 1);
    CHECK(r.output.find("error: --trace-") != std::string::npos);
  }
}

TEST_CASE("streamlines: a rotation's lines as JSON, the smoke's velocity as (H, W, 2), and the documented errors") {
  // v = (-(y - 16), x - 16) on a 33 x 33 grid: circles about (16, 16).
  std::vector<float> v(33 * 33 * 2);
  for (int y = 0; y < 33; ++y)
    for (int x = 0; x < 33; ++x) {
      v[(y * 33 + x) * 2] = -(y - 16.0f);
      v[(y * 33 + x) * 2 + 1] = x - 16.0f;
    }
  const std::string field = tmp("rotation.npy"), out = tmp("lines.json");
  io::writeNpy(field, {33, 33, 2}, v.data());
  auto r = runVislab("streamlines " + field + " --seeds rake:20,16,26,16,3 --integrator rk4 --step 0.1 --max-length " +
                     std::to_string(2 * 3.14159265 * 4) + " --out " + out);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  const std::string text = readText(out);
  CHECK(text.rfind("{\"streamlines\":[", 0) == 0);
  CHECK(std::count(text.begin(), text.end(), 's') >= 3);
  // The first line starts at its seed (20, 16) and ends a turn later where it started.
  const size_t first = text.find("\"points\":[[20.0,16.0]");
  REQUIRE(first != std::string::npos);
  const size_t end = text.find("]]", first);
  const size_t last = text.rfind("[", end);
  float x = 0, y = 0;
  REQUIRE(std::sscanf(text.c_str() + last, "[%f,%f]", &x, &y) == 2);
  CHECK(std::hypot(x - 20.0f, y - 16.0f) < 0.15f);  // within one step of the seed
  CHECK(std::abs(std::hypot(x - 16.0f, y - 16.0f) - 4.0f) < 4e-4f);
  // The smoke's velocity has both components; speed and vorticity are scalars.
  const std::string vel = tmp("vel.npy"), vort = tmp("vort.npy");
  REQUIRE(runVislab("smoke --dim 32 --steps 20 --field velocity --out " + vel).code == 0);
  CHECK(io::readNpy(vel).shape == std::vector<size_t>{32, 32, 2});
  REQUIRE(runVislab("smoke --dim 32 --steps 20 --field vorticity --out " + vort).code == 0);
  CHECK(io::readNpy(vort).shape == std::vector<size_t>{32, 32});
  REQUIRE(runVislab("streamlines " + vel + " --seeds grid:4x4 --periodic --out " + tmp("lines.svg")).code == 0);
  CHECK(readText(tmp("lines.svg")).find("<polyline") != std::string::npos);
  // Glyphs of the rotation as SVG: 6 x 6 arrows (no glyph centre falls on the still centre), and a legend.
  const std::string glyphs = tmp("glyphs.svg");
  r = runVislab("glyphs " + field + " --grid 6x6 --kind arrows --color vorticity --clamp --out " + glyphs);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  const std::string svg = readText(glyphs);
  size_t polygons = 0;
  for (size_t at = svg.find("<polygon"); at != std::string::npos; at = svg.find("<polygon", at + 1)) ++polygons;
  CHECK(polygons == 36);
  CHECK(svg.find(">vorticity</text>") != std::string::npos);
  for (const std::string bad : {" --grid 0x3", " --kind cones", " --length cubic", " --color heat", " --scale -1"}) {
    INFO(bad);
    r = runVislab("glyphs " + field + bad + " --out " + glyphs);
    CHECK(r.code == 1);
    CHECK(r.output.find("error: --") != std::string::npos);
  }
  // Evenly spaced lines of the rotation: circles 4 cells apart, each as a forward and a backward entry.
  REQUIRE(runVislab("streamlines " + field + " --seeds even:4 --step 0.1 --max-steps 3000 --out " + out).code == 0);
  const std::string even = readText(out);
  size_t entries = 0;
  for (size_t at = even.find("\"seed\""); at != std::string::npos; at = even.find("\"seed\"", at + 1)) ++entries;
  CHECK(entries >= 6);
  CHECK(entries % 2 == 0);
  for (const std::string bad :
       {" --seeds rake:1,2 --out x.json", " --seeds grid:2x2 --integrator rk3 --out x.json",
        " --seeds grid:2x2 --out x.txt", " --seeds grid:2x2 --step 0 --out x.json", " --seeds even:0.1 --out x.json",
        " --seeds even:x --out x.json", " --seeds bad --out x.json"}) {
    INFO(bad);
    r = runVislab("streamlines " + field + bad);
    CHECK(r.code == 1);
    CHECK(r.output.find("error: --") != std::string::npos);
  }
  // LIC of the same field: float (H, W) in [0, 1], or a grey PNG; its documented errors.
  const std::string lic = tmp("lic.npy"), licPng = tmp("lic.png");
  REQUIRE(runVislab("lic " + vel + " --length 5 --out " + lic).code == 0);
  const auto licArray = io::readNpy(lic);
  CHECK(licArray.shape == std::vector<size_t>{32, 32});
  CHECK(*std::max_element(licArray.data.begin(), licArray.data.end()) <= 1.0f);
  REQUIRE(runVislab("lic " + vel + " --length 5 --seed 3 --out " + licPng).code == 0);
  CHECK(io::decodePng(io::readFileBytes(licPng), licPng).width == 32);
  CHECK(runVislab("lic " + vel + " --length 300 --out " + lic).output.find("error: --length") != std::string::npos);
  CHECK(runVislab("lic " + vel + " --out x.txt").output.find("error: --out x.txt") != std::string::npos);
  CHECK(runVislab("lic " + vel + " --step 2 --out " + lic).output.find("error: --step 2: must be in [0.05, 1]") !=
        std::string::npos);
  REQUIRE(runVislab("lic " + vel + " --length 5 --step 0.25 --out " + lic).code == 0);
  // A rippled kernel: another picture than the box's, another again at another phase; its errors.
  const std::string rippled = tmp("lic_ripple.npy");
  REQUIRE(runVislab("lic " + vel + " --length 5 --out " + lic).code == 0);
  REQUIRE(runVislab("lic " + vel + " --length 5 --ripple 6 --phase 1 --out " + rippled).code == 0);
  const auto box = io::readNpy(lic).data, ripple1 = io::readNpy(rippled).data;
  CHECK(ripple1 != box);
  REQUIRE(runVislab("lic " + vel + " --length 5 --ripple 6 --phase 2 --out " + rippled).code == 0);
  CHECK(io::readNpy(rippled).data != ripple1);
  CHECK(runVislab("lic " + vel + " --ripple 1 --out " + lic).output.find("error: --ripple 1: must be 0 (none)") !=
        std::string::npos);
  CHECK(runVislab("lic " + vel + " --ripple 8 --phase inf --out " + lic).code == 1);
  r = runVislab("streamlines " + vort + " --seeds grid:2x2 --out " + out);  // a scalar field
  CHECK(r.code == 1);
  CHECK(r.output.find("expected a float array of shape (H, W, 2)") != std::string::npos);
}

TEST_CASE("physical space: info --json, convert keeps the affine, sample --world, a ParaView camera") {
  const std::string src = std::string(VISLAB_SOURCE_DIR) + "/tests/core/data/geometry_sform.nii";
  auto r = runVislab("info --json " + src);
  REQUIRE_MESSAGE(r.code == 0, r.output);
  // nibabel's affine of this file (tests/reference/nifti_geometry.py), row 0 and the orientation code.
  CHECK(r.output.find("\"dims\":[4,5,6]") != std::string::npos);
  CHECK(r.output.find("\"orientation\":\"LAS\"") != std::string::npos);
  CHECK(r.output.find("\"index_to_world\":[[-1.96961") != std::string::npos);
  CHECK(r.output.find("117.8000") != std::string::npos);
  r = runVislab("info " + src);
  CHECK(r.output.find("orientation: LAS (world: RAS)") != std::string::npos);
  // Through MetaImage (LPS on disk) and legacy VTK; .npy cannot keep it and says so.
  REQUIRE(runVislab("convert " + src + " " + tmp("g.mha")).code == 0);
  r = runVislab("info --json " + tmp("g.mha"));
  CHECK(r.output.find("\"index_to_world\":[[-1.96961") != std::string::npos);
  r = runVislab("convert " + src + " " + tmp("g.npy"));
  CHECK(r.code == 0);
  CHECK(r.output.find("warning: " + tmp("g.npy") + ": .npy stores no spacing") != std::string::npos);
  // .npy with a spacing and origin given: world points sample where the grid puts them.
  std::vector<float> d(4 * 3 * 2);
  for (int i = 0; i < 24; ++i) d[static_cast<size_t>(i)] = static_cast<float>(i % 4);  // value = x index
  io::writeNpy(tmp("x.npy"), {2, 3, 4}, d.data());
  const float world[] = {10.5f + 2.0f * 2.5f, 0, 0};  // x index 2.5 at spacing 2 from origin 10.5
  io::writeNpy(tmp("wpts.npy"), {1, 3}, world);
  r = runVislab("sample " + tmp("x.npy") + " --spacing 2,1,1 --origin 10.5,0,0 --world --points " + tmp("wpts.npy") +
                " --out " + tmp("wv.npy"));
  REQUIRE_MESSAGE(r.code == 0, r.output);
  CHECK(io::readNpy(tmp("wv.npy")).data[0] == doctest::Approx(2.5));
  CHECK(runVislab("info " + tmp("x.npy") + " --spacing 1,a,2").output.find("error: --spacing 1,a,2") !=
        std::string::npos);
  // A camera as ParaView states it: the same picture as the orbit camera it describes. Azimuth 0, elevation 0
  // looks along +y from the -y side at the centre of the 32 x 32 x 24 box, from where its bounding sphere (radius
  // sqrt(32^2 + 32^2 + 24^2) / 2 = 25.612497) fits the 60 degree vertical field of view (narrower than the
  // horizontal one at 48 x 40): 25.612497 / sin(30) = 51.224994 away, at y = 15.5 - 51.224994.
  const std::string vol = "builtin:ct-phantom:32";
  REQUIRE(runVislab("render " + vol + " --size 48x40 --out " + tmp("orbit.png")).code == 0);
  r = runVislab("render " + vol + " --size 48x40 --camera-position 15.5,-35.724994,11.5 --focal-point 15.5,15.5,11.5 " +
                "--view-up 0,0,1 --view-angle 60 --out " + tmp("spec.png"));
  REQUIRE_MESSAGE(r.code == 0, r.output);
  r = runVislab("compare " + tmp("orbit.png") + " " + tmp("spec.png") + " --json");
  CHECK(r.output.find("\"max\":[0.0,0.0,0.0]") != std::string::npos);
  r = runVislab("render " + vol + " --camera-position 1,2,3 --focal-point 0,0,0 --view-angle 200 --out " +
                tmp("x.png"));
  CHECK(r.output.find("error: --view-angle") != std::string::npos);
  r = runVislab("render " + vol + " --camera-position 0,0,9 --focal-point 0,0,0 --view-up 0,0,1 --out " + tmp("x.png"));
  CHECK(r.output.find("error: --view-up") != std::string::npos);
}

TEST_CASE("what a new user reads: switch help, the iso default, --record, info's zeros, convert's float32 note") {
  const auto help = runVislab("render --help");
  REQUIRE(help.code == 0);
  CHECK(help.output.find("--no-bisection                  Turns off bisection (on by default)") != std::string::npos);
  CHECK(help.output.find("--no-skipping                   Turns off empty-space skipping (on by default)") !=
        std::string::npos);
  const size_t iso = help.output.find("--iso VALUE");
  REQUIRE(iso != std::string::npos);
  const std::string isoLine = help.output.substr(iso, help.output.find('\n', iso) - iso);
  CHECK(isoLine.find("the middle of the value range") != std::string::npos);
  CHECK(isoLine.find("default 0.5") == std::string::npos);
  CHECK(runVislab("--help").output.find(".mp4 (H.264)") != std::string::npos);
  // An LPS frame at the origin: x and y turn to RAS as -0, printed as 0.
  const std::string lps = tmp("lps_origin.nrrd");
  {
    std::ofstream f(lps, std::ios::binary);
    f << "NRRD0004\ntype: uchar\ndimension: 3\nspace: LPS\nsizes: 2 1 1\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n"
         "space origin: (0,0,0)\nencoding: raw\n\n";
    f.put(1);
    f.put(2);
  }
  const auto info = runVislab("info " + lps);
  REQUIRE_MESSAGE(info.code == 0, info.output);
  CHECK(info.output.find("origin: 0 0 0") != std::string::npos);
  CHECK(info.output.find("-0") == std::string::npos);
  const auto conv = runVislab("convert " + lps + " " + tmp("lps_origin.nii"));
  CHECK(conv.code == 0);
  CHECK(conv.output.find("note: " + tmp("lps_origin.nii") + ": the uint8 voxels are written as float32") !=
        std::string::npos);
}
