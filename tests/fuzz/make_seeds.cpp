// Writes the seed corpus of the fuzz targets: small valid files of every format (tests/fuzz/corpus/<target>/).
#include <filesystem>
#include <fstream>

#include "state.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_io.h"
#include "vislab/tf/transfer_function.h"
#include "vislab/tf/transfer_function_2d.h"
#include "vislab/volume/volume.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path out = argc > 1 ? argv[1] : "corpus";
  auto v =
      vislab::volume::makeVolume({3, 2, 2}, [](int x, int y, int z) { return static_cast<float>(x + 4 * y + 9 * z); });
  for (const char* ext : {"fld", "nrrd", "nii", "mha", "vti", "vtk", "npy"}) {
    fs::create_directories(out / ext);
    vislab::io::writeVolume((out / ext / (std::string("seed.") + ext)).string(), v);
  }
  fs::create_directories(out / "niigz");
  vislab::io::writeVolume((out / "niigz" / "seed.nii.gz").string(), v);
  auto text = [&](const char* dir, const char* name, const std::string& s) {
    fs::create_directories(out / dir);
    std::ofstream(out / dir / name) << s;
  };
  text("tf", "seed.json", vislab::tf::tfToJson(vislab::tf::TransferFunction1D::courseDefault(0.0f, 255)));
  text("tf2d", "seed.json", vislab::tf::tf2dToJson(vislab::tf::courseDefault2D()));
  text(
      "preset", "seed.json",
      R"([{"Name": "d", "ColorSpace": "Diverging", "RGBPoints": [0, 0.23, 0.3, 0.75, 0.5, 0.86, 0.86, 0.86, 1, 0.7, 0.02, 0.15],
  "Points": [0, 0, 0.5, 0, 1, 1, 0.5, 0]}, {"Name": "s", "ColorSpace": "Step", "RGBPoints": [0, 1, 0, 0, 1, 0, 0, 1]},
  {"Name": "h", "ColorSpace": "HSV", "RGBPoints": [0, 1, 0, 0, 1, 1, 0, 1]},
  {"Name": "c", "Annotations": ["1", "a", "2", "b"], "IndexedColors": [1, 0, 0, 0, 1, 0], "NanColor": [1, 1, 0]}])");
  text("session", "seed.json", vislab::app::sessionToJson(vislab::app::AppState{}));
  text("glsl", "seed.glsl",
       "#version 330 core\n#include \"lib/b.glsl\"\nuniform float s; // @range 0 1 = 0.5\n#define A // @toggle\nvoid "
       "main() {}\n"
       "uniform int t; // @choice X Y\nfloat f() { return 1.0; }\n");
  text("vtk", "ascii.vtk",
       "# vtk DataFile Version 3.0\nseed\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 2 2 1\nX_COORDINATES 2 float\n0 "
       "1\nY_COORDINATES 2 float\n0 3\nZ_COORDINATES 1 float\n0\nPOINT_DATA 4\nSCALARS a float\nLOOKUP_TABLE "
       "default\n1 2 3 4\nFIELD f 1\nb 1 4 int\n5 6 7 8\n");
  fs::create_directories(out / "npymem");
  fs::copy_file(out / "npy" / "seed.npy", out / "npymem" / "seed.npy", fs::copy_options::overwrite_existing);
  return 0;
}
