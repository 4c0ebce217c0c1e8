// Writes the seed corpus of the fuzz targets: small valid files of every format (<out>/<extension or target>/);
// `--formats` prints the extensions fuzz_volume takes (io/volume_format.h's one-file formats, and the meshes of
// io/mesh_io.h), one a line.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "settings/session.h"
#include "settings/state.h"
#include "vislab/io/mesh_io.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_format.h"
#include "vislab/io/volume_io.h"
#include "vislab/tf/transfer_function.h"
#include "vislab/tf/transfer_function_2d.h"
#include "vislab/volume/volume.h"

namespace {
// The extensions (without the dot) of the formats whose one file is the whole input, and which are written.
std::vector<std::string> fuzzedExtensions() {
  std::vector<std::string> out;
  for (const auto& f : vislab::io::volumeFormats())
    if (f.singleFile && f.write)
      for (const auto& e : f.extensions) out.push_back(e.substr(1));
  for (const char* mesh : {"ply", "stl", "obj", "vtp"}) out.push_back(mesh);
  return out;
}

// A tetrahedron with normals: what every mesh format's seed holds.
vislab::surface::Mesh tetrahedron() {
  vislab::surface::Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.normals = {{-0.577f, -0.577f, -0.577f}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}};
  return m;
}
}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc > 1 && std::string(argv[1]) == "--formats") {
    for (const auto& e : fuzzedExtensions()) std::printf("%s\n", e.c_str());
    return 0;
  }
  const fs::path out = argc > 1 ? argv[1] : "corpus";
  auto v =
      vislab::volume::makeVolume({3, 2, 2}, [](int x, int y, int z) { return static_cast<float>(x + 4 * y + 9 * z); });
  for (const auto& ext : fuzzedExtensions()) {
    fs::create_directories(out / ext);
    const std::string seed = (out / ext / ("seed." + ext)).string();
    if (vislab::io::isMeshFile(seed))
      vislab::io::writeMesh(seed, tetrahedron());
    else
      vislab::io::writeVolume(seed, v);
  }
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
  // Meshes as other tools write them: ascii PLY with a quad and another element, ASCII STL.
  text("ply", "ascii.ply",
       "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face "
       "1\nproperty list uchar int vertex_indices\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n"
       "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n0 1\n");
  text("stl", "ascii.stl",
       "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
       "endsolid s\n");
  text("vtk", "ascii.vtk",
       "# vtk DataFile Version 3.0\nseed\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 2 2 1\nX_COORDINATES 2 float\n0 "
       "1\nY_COORDINATES 2 float\n0 3\nZ_COORDINATES 1 float\n0\nPOINT_DATA 4\nSCALARS a float\nLOOKUP_TABLE "
       "default\n1 2 3 4\nFIELD f 1\nb 1 4 int\n5 6 7 8\n");
  // The third-party shapes the readers take (README, Robustness): NRRD byte skip -1 over gzip and line skip, VTI cell
  // data, VTI base64, legacy COLOR_SCALARS, .npy in Fortran order, float16, int64 and big-endian, NIfTI-2, a
  // shadertoy.com volume.
  auto bytes = [&](const char* dir, const char* name, const std::string& head, const std::vector<uint8_t>& body) {
    fs::create_directories(out / dir);
    std::ofstream f(out / dir / name, std::ios::binary);
    f << head;
    f.write(reinterpret_cast<const char*>(body.data()), static_cast<std::streamsize>(body.size()));
  };
  bytes("nrrd", "lineskip.nrrd",
        "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 1\nencoding: raw\nline skip: 1\nbyte skip: -1\n\nskip\n",
        {1, 2, 3, 4});
  text("vti", "cells.vti",
       "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\"><ImageData WholeExtent=\"0 2 0 1 0 1\">"
       "<Piece Extent=\"0 2 0 1 0 1\"><PointData></PointData><CellData><DataArray type=\"Float32\" format=\"ascii\">"
       "1 2</DataArray></CellData></Piece></ImageData></VTKFile>\n");
  text("vti", "binary.vti",  // VTK's inline base64 (a byte count of 8, then 1.0f and 2.0f), which zlib blocks share
       "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" header_type=\"UInt32\">"
       "<ImageData WholeExtent=\"0 1 0 0 0 0\"><Piece Extent=\"0 1 0 0 0 0\"><PointData><DataArray type=\"Float32\" "
       "format=\"binary\">CAAAAAAAgD8AAABA</DataArray></PointData></Piece></ImageData></VTKFile>\n");
  bytes("vtk", "color.vtk",
        "# vtk DataFile Version 3.0\nc\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 1\nORIGIN 0 0 0\nSPACING 1 1 "
        "1\nPOINT_DATA 4\nCOLOR_SCALARS c 1\n",
        {0, 64, 128, 255});
  auto npy = [&](const char* name, const std::string& descr, bool fortran, const std::vector<uint8_t>& body) {
    std::string h =
        "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") + ", 'shape': (2, 1, 2), }";
    while ((10 + h.size() + 1) % 64) h += ' ';
    h += '\n';
    const std::string magic("\x93NUMPY\x01\x00", 8);
    bytes("npy", name, magic + std::string(1, static_cast<char>(h.size())) + std::string(1, '\0') + h, body);
  };
  npy("fortran.npy", "<i2", true, {1, 0, 2, 0, 3, 0, 4, 0});
  npy("half.npy", "<f2", false, {0, 0x3c, 0, 0xc0, 0, 0x38, 0xff, 0x7b});
  npy("int64.npy", "<i8", false, std::vector<uint8_t>(32, 1));
  npy("big.npy", ">f4", false, {0x3f, 0xc0, 0, 0, 0, 0, 0, 0, 0x40, 0, 0, 0, 0x3f, 0x80, 0, 0});
  std::vector<uint8_t> nifti2(546, 0);  // NIfTI-2: 540 bytes of header (sizes, uint8, vox_offset 544), two voxels
  auto put = [&](size_t off, auto x) { std::memcpy(&nifti2[off], &x, sizeof x); };
  put(0, int32_t{540}), put(12, int16_t{2}), put(14, int16_t{8}), put(168, int64_t{544});
  std::memcpy(&nifti2[4], "n+2\0\r\n\032\n", 8);
  const int64_t dim[4] = {3, 2, 1, 1};
  for (int i = 0; i < 4; ++i) put(16 + 8 * i, dim[i]);
  nifti2[544] = 7, nifti2[545] = 9;
  bytes("nii", "nifti2.nii", "", nifti2);
  bytes("stvol", "seed.bin", "",
        {'B', 'I', 'N', 0, 2, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 4, 0, 0, 0, 255, 0, 0, 255, 0, 255, 0, 255});
  fs::create_directories(out / "npymem");
  fs::copy_file(out / "npy" / "seed.npy", out / "npymem" / "seed.npy", fs::copy_options::overwrite_existing);
  return 0;
}
