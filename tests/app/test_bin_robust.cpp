// Bad input everywhere has one shape: `error: <what>: <why>` and exit 1; never a signal, never a hang.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "binary.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_format.h"
#include "vislab/io/volume_io.h"
#include "vislab/volume/volume.h"

using namespace vislab::test;

namespace {
void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string randomBytes(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(rng() & 0xff);
  return s;
}

// The four bad versions of a valid file: missing, empty, truncated to half, random bytes.
std::vector<std::string> badVersions(const std::string& valid, const std::string& ext, const std::string& tag) {
  const std::string base = tmp("bad_" + tag);
  std::ifstream f(valid, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  writeBytes(base + "_empty" + ext, "");
  writeBytes(base + "_trunc" + ext, bytes.substr(0, bytes.size() / 2));
  writeBytes(base + "_random" + ext, randomBytes(1000, static_cast<unsigned>(bytes.size())));
  return {base + "_missing" + ext, base + "_empty" + ext, base + "_trunc" + ext, base + "_random" + ext};
}

void expectError(const std::string& args) {
  const auto r = runVislab(args);
  INFO(args << "\n" << r.output);
  CHECK(r.code == 1);  // not a signal (-1), not the 120 s timeout (124)
  CHECK(r.output.find("error: ") != std::string::npos);
}
}  // namespace

TEST_CASE("every volume-reading subcommand with missing, empty, truncated and random files of every format") {
  const auto v =
      vislab::volume::makeVolume({6, 5, 4}, [](int x, int y, int z) { return static_cast<float>(x + y + z); });
  const float pts[] = {1, 1, 1};
  vislab::io::writeNpy(tmp("robust_pts.npy"), {1, 3}, pts);
  for (const std::string& ext : vislab::io::formatExtensions(true)) {  // io/volume_format.h's writable rows
    const std::string valid = tmp("robust_valid" + ext);
    vislab::io::writeVolume(valid, v);
    REQUIRE(runVislab("info " + valid).code == 0);
    for (const auto& bad : badVersions(valid, ext, ext.substr(1))) {
      expectError("info " + bad);
      expectError("convert " + bad + " " + tmp("robust_out.nrrd"));
      expectError("sample " + bad + " --points " + tmp("robust_pts.npy") + " --out " + tmp("robust_v.npy"));
      expectError("render " + bad + " --size 16x16 --out " + tmp("robust.png"));
    }
  }
}

TEST_CASE("the mesh-reading subcommands with missing, empty, truncated and random files of every mesh format") {
  for (const std::string ext : {".ply", ".stl", ".obj", ".vtp"}) {
    const std::string valid = tmp("robust_mesh" + ext);
    REQUIRE(runVislab("isosurface builtin:shepp-logan:16 --value 0.5 --out " + valid).code == 0);
    REQUIRE(runVislab("info " + valid).code == 0);
    const auto bad = badVersions(valid, ext, "mesh_" + ext.substr(1));
    for (size_t k = 0; k < bad.size(); ++k) {
      if (ext == ".obj" && k == 2) continue;  // OBJ has no counts: a file cut at a line's end is a smaller mesh
      expectError("info " + bad[k]);
      expectError("convert " + bad[k] + " " + tmp("robust_out.ply"));
    }
  }
}

TEST_CASE("2D-field subcommands, TF files and sessions with bad files") {
  vislab::field::ScalarGrid g(4, 4, 1.0f);
  const std::string field = tmp("robust_field.npy");
  vislab::io::writeGridNpy(field, g);
  for (const auto& bad : badVersions(field, ".npy", "field")) {
    expectError("filter " + bad + " --op gaussian --out " + tmp("robust_f.npy"));
    expectError("isolines " + bad + " --count 3 --out " + tmp("robust_i.json"));
    expectError("sample builtin:shepp-logan:16 --points " + bad + " --out " + tmp("robust_v.npy"));
  }
  const std::string tf = tmp("robust_tf.json");
  writeBytes(tf, R"({"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 1]]})");
  for (const auto& bad : badVersions(tf, ".json", "tf")) {
    expectError("render builtin:shepp-logan:16 --size 16x16 --tf " + bad + " --out " + tmp("robust.png"));
    expectError("render builtin:shepp-logan:16 --mode tf2d --size 16x16 --tf2d " + bad + " --out " + tmp("robust.png"));
    expectError("--session " + bad + " --frames 1");
  }
  // Bad parameters.
  expectError("render builtin:shepp-logan:16 --step 0 --out " + tmp("robust.png"));
  expectError("render builtin:shepp-logan:16 --step -1 --out " + tmp("robust.png"));
  expectError("render builtin:shepp-logan:16 --size 0x5 --out " + tmp("robust.png"));
  expectError("render builtin:shepp-logan:16 --out " + tmp("robust.bmp"));
  expectError("render builtin:shepp-logan:16 --mode xray --out " + tmp("robust.png"));
  expectError("render builtin:shepp-logan:16 --backend quantum --out " + tmp("robust.png"));
  // An unwritable output path.
  expectError("render builtin:shepp-logan:16 --size 8x8 --out /nonexistent/dir/x.png");
}

TEST_CASE("a volume that would not fit in memory is refused before it is read: render, convert, info") {
  // A 1024^3 uint16 scan as a detached NRRD header and a sparse 2 GiB data file (no disk used, nothing read).
  const std::string raw = tmp("huge.raw"), header = tmp("huge.nhdr");
  std::ofstream(raw, std::ios::binary).close();
  std::filesystem::resize_file(raw, 2ull << 30);
  writeBytes(header,
             "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 1024 1024 1024\nspacings: 1 1 1\n"
             "encoding: raw\nendian: little\ndata file: huge.raw\n\n");
  ::setenv("VISLAB_MEMORY_LIMIT", "1.5G", 1);
  // Hand-worked needs for 2^30 voxels: uint16 voxels as they are, 2 GiB (and 8 bytes of padding); Gooch shading adds
  // gradients (12 GiB) and the skip bound's 256^3 cells (64 MiB), plus 128^3 bricks of 9 bytes (18 MiB): 14.1 GiB.
  // Phong differentiates the voxels (no gradients) and MIP reads none: voxels, bound and bricks, 2.1 GiB. Converting
  // to .nrrd holds a float32 copy of the voxels and the file's float image too: 10.0 GiB; .npy keeps uint16, its file's
  // image beside the voxels: 4.0 GiB.
  const std::pair<std::string, std::string> cases[] = {
      {"render " + header + " --shading gooch --out " + tmp("huge.png"), "needs 14.1 GiB, 1.5 GiB available"},
      {"render " + header + " --shading phong --out " + tmp("huge.png"), "needs 2.1 GiB, 1.5 GiB available"},
      {"render " + header + " --mode mip --out " + tmp("huge.png"), "needs 2.1 GiB, 1.5 GiB available"},
      {"convert " + header + " " + tmp("huge_out.nrrd"), "needs 10.0 GiB, 1.5 GiB available"},
      {"convert " + header + " " + tmp("huge_out.npy"), "needs 4.0 GiB, 1.5 GiB available"},
      {"info " + header, "needs 2.0 GiB, 1.5 GiB available"}};
  for (const auto& [args, message] : cases) {
    const auto r = runVislab(args);
    INFO(args << "\n" << r.output);
    CHECK(r.code == 1);
    CHECK(r.output.find("error: " + header + ": " + message) != std::string::npos);
  }
  // Refused from the header: the 2 GiB payload is not mapped in before the check (a populated mapping would have
  // made the refusal itself 2 GiB resident). The sanitizer build's own shadow stays far below the bound.
  const long peak = peakResidentKib("info " + header);
  CHECK(peak > 0);
  CHECK(peak < 512 * 1024);
  ::setenv("VISLAB_MEMORY_LIMIT", "2x", 1);
  const auto bad = runVislab("info builtin:ct-phantom");
  CHECK(bad.code == 1);
  CHECK(bad.output.find("error: VISLAB_MEMORY_LIMIT=2x: expected a size such as 2G") != std::string::npos);
  // Within the limit the same commands run; VISLAB_PROGRESS=1 logs the progress line's steps.
  ::setenv("VISLAB_MEMORY_LIMIT", "2G", 1);
  ::setenv("VISLAB_PROGRESS", "1", 1);
  const auto ok = runVislab("render builtin:ct-phantom:64 --shading phong --size 64x64 --out " + tmp("small.png"));
  ::unsetenv("VISLAB_PROGRESS");
  ::unsetenv("VISLAB_MEMORY_LIMIT");
  INFO(ok.output);
  CHECK(ok.code == 0);
  CHECK(ok.output.find("progress: builtin:ct-phantom:64: ") != std::string::npos);
  std::filesystem::remove(raw);
}
