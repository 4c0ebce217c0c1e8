// Marching cubes held to hand values (one voxel: an octahedron), analytic surfaces (a sphere's area and volume, a
// torus' Euler characteristic) and random fields: every surface closed and consistently oriented, the ambiguous
// faces included, and the same mesh for any number of threads.
#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include <tbb/task_arena.h>

#include "vislab/surface/isosurface.h"
#include "vislab/surface/marching_cubes.h"
#include "vislab/surface/mesh.h"
#include "vislab/surface/mesh_filters.h"
#include "vislab/util/error.h"
#include "vislab/volume/builtin.h"

namespace vol = vislab::volume;
namespace sf = vislab::surface;

TEST_CASE("marching cubes: every case's triangles use only its crossed edges, and close up with its neighbours") {
  for (int c = 0; c < 256; ++c) {
    std::set<int> crossed, used;
    for (int e = 0; e < 12; ++e) {
      const auto [a, b] = sf::edgeCorners(e);
      if (((c >> a) & 1) != ((c >> b) & 1)) crossed.insert(e);
    }
    for (const auto& t : sf::cubeCase(c))
      for (int e : t) used.insert(e);
    CHECK(used == crossed);               // every crossed edge carries a vertex, no other does
    CHECK(sf::cubeCase(c).size() <= 10);  // what the cell loop's flat table holds
  }
  CHECK(sf::cubeCase(0).empty());
  CHECK(sf::cubeCase(255).empty());
  CHECK(sf::cubeCase(1).size() == 1);
  CHECK(sf::cubeCase(0b00001111).size() == 2);  // a plane through four edges: a quad
}

TEST_CASE("marching cubes: one voxel above the iso value is an octahedron, by hand") {
  // 3^3 zeros, the centre 1, iso 0.5: a vertex half way along each of the 6 edges from the centre, 8 triangles,
  // facing out; volume (4/3) a^3 with a = 0.5, area 8 (sqrt(3)/4) (a sqrt(2))^2.
  vol::Volume v =
      vol::makeVolume({3, 3, 3}, [](int x, int y, int z) { return x == 1 && y == 1 && z == 1 ? 1.0f : 0.0f; });
  const sf::Mesh m = sf::marchingCubes(v, 0.5f);
  const sf::MeshStats s = sf::measure(m);
  CHECK(s.vertices == 6);
  CHECK(s.triangles == 8);
  CHECK(s.closed);
  CHECK(s.euler == 2);
  CHECK(s.volume == doctest::Approx(4.0 / 3.0 * 0.125));
  CHECK(s.area == doctest::Approx(8.0 * std::sqrt(3.0) / 4.0 * 0.5));
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    CHECK(glm::length(m.vertices[i] - glm::vec3(1.0f)) == doctest::Approx(0.5));
    CHECK(glm::dot(m.normals[i], m.vertices[i] - glm::vec3(1.0f)) == doctest::Approx(0.5));  // unit, radial, out
  }
  CHECK(sf::marchingCubes(v, 1.5f).empty());  // outside the range: no surface
  // A mirroring affine (x flipped, as an LPS file read as RAS): still facing out, the volume still positive.
  v.geometry.direction[0] = glm::dvec3(-1.0, 0.0, 0.0);
  const sf::Mesh flipped = sf::marchingCubes(v, 0.5f);
  CHECK(sf::measure(flipped).volume == doctest::Approx(4.0 / 3.0 * 0.125));
  for (size_t i = 0; i < flipped.vertices.size(); ++i)
    CHECK(glm::dot(flipped.normals[i], flipped.vertices[i] - glm::vec3(-1.0f, 1.0f, 1.0f)) == doctest::Approx(0.5));
}

TEST_CASE("marching cubes: a sphere's area and volume within 1%, closed, Euler characteristic 2; in world space") {
  const float r = 30.0f;
  const glm::ivec3 d{72, 72, 72};
  const glm::vec3 c(35.5f, 35.2f, 35.7f);
  vol::Volume v = vol::makeVolume(d, [&](int x, int y, int z) { return r - glm::length(glm::vec3(x, y, z) - c); });
  v.geometry.spacing = {0.5, 0.5, 0.5};  // world: half the index lengths, moved
  v.geometry.origin = {10.0, -4.0, 2.0};
  const sf::MeshStats s = sf::measure(sf::marchingCubes(v, 0.0f));
  const double R = 0.5 * r;
  CHECK(s.closed);
  CHECK(s.euler == 2);
  CHECK(s.area == doctest::Approx(4.0 * std::numbers::pi * R * R).epsilon(0.01));
  CHECK(s.volume == doctest::Approx(4.0 / 3.0 * std::numbers::pi * R * R * R).epsilon(0.01));
  CHECK(s.lo.x == doctest::Approx(10.0 + 0.5 * (c.x - r)).epsilon(0.01));
  CHECK(s.hi.z == doctest::Approx(2.0 + 0.5 * (c.z + r)).epsilon(0.01));
}

TEST_CASE("marching cubes: a torus is closed with Euler characteristic 0") {
  const glm::ivec3 d{60, 60, 30};
  vol::Volume v = vol::makeVolume(d, [](int x, int y, int z) {
    const float px = x - 29.5f, py = y - 29.5f, pz = z - 14.5f;
    const float q = std::sqrt(px * px + py * py) - 18.0f;
    return 7.0f - std::sqrt(q * q + pz * pz);
  });
  const sf::MeshStats s = sf::measure(sf::marchingCubes(v, 0.0f));
  CHECK(s.closed);
  CHECK(s.euler == 0);
  CHECK(s.volume == doctest::Approx(2.0 * std::numbers::pi * std::numbers::pi * 18.0 * 49.0).epsilon(0.01));
}

TEST_CASE(
    "marching cubes: random fields (ambiguous faces everywhere) give closed, oriented surfaces, whatever the threads") {
  std::uniform_real_distribution<float> any(0.0f, 1.0f);
  // Noise inside a border of zeros: every surface closes inside the volume.
  const glm::ivec3 d{24, 20, 18};
  for (const auto [seed, iso] : {std::pair{5u, 0.3f}, {6u, 0.5f}, {7u, 0.7f}, {8u, 0.45f}, {9u, 0.55f}}) {
    std::mt19937 rng(seed);
    vol::Volume v = vol::makeVolume(d, [&](int x, int y, int z) {
      const bool border = x == 0 || y == 0 || z == 0 || x == d.x - 1 || y == d.y - 1 || z == d.z - 1;
      return border ? 0.0f : any(rng);
    });
    const sf::Mesh m = sf::marchingCubes(v, iso);
    const sf::MeshStats s = sf::measure(m);
    CHECK(s.triangles > 1000);
    CHECK(s.closed);
    CHECK(s.volume > 0.0);
    // One thread: the same vertices and triangles in the same order.
    sf::Mesh one;
    tbb::task_arena(1).execute([&] { one = sf::marchingCubes(v, iso); });
    CHECK(one.vertices == m.vertices);
    CHECK(one.triangles == m.triangles);
  }
}

TEST_CASE("marching cubes: native int16 voxels give the mesh of their float copy") {
  vol::Volume n;
  n.dims = {16, 12, 10};
  auto& native = n.native.emplace<vol::VoxelVector<int16_t>>(n.voxelCount() + vol::kNativePadding, int16_t{0});
  for (size_t i = 0; i < n.voxelCount(); ++i) native[i] = static_cast<int16_t>((i * 7919) % 2000 - 1000);
  vol::updateRange(n);
  const vol::Volume f = vol::makeVolume(n.dims, [&](int x, int y, int z) { return n.at(x, y, z); });
  const sf::Mesh a = sf::marchingCubes(n, 100.5f), b = sf::marchingCubes(f, 100.5f);
  CHECK_FALSE(a.empty());
  CHECK(a.vertices == b.vertices);
  CHECK(a.triangles == b.triangles);
}

TEST_CASE(
    "Taubin smoothing keeps a rough sphere closed, its volume within 1%, and evens its radius; without mu it shrinks") {
  const float r = 12.0f;
  const glm::vec3 c(15.3f, 15.6f, 15.1f);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> noise(-0.35f, 0.35f);  // a rough sphere: its vertices off by up to ~0.35
  const vol::Volume v = vol::makeVolume(
      {32, 32, 32}, [&](int x, int y, int z) { return r - glm::length(glm::vec3(x, y, z) - c) + noise(rng); });
  const sf::Mesh m = sf::marchingCubes(v, 0.0f);
  auto spread = [&](const sf::Mesh& mesh) {  // the standard deviation of the vertices' distance to the centre
    double s = 0.0, s2 = 0.0;
    for (const auto& p : mesh.vertices) {
      const double d = glm::length(p - c);
      s += d, s2 += d * d;
    }
    const double n = static_cast<double>(mesh.vertices.size());
    return std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n)));
  };
  const sf::Mesh smooth = sf::taubinSmooth(m, 10);
  const sf::MeshStats a = sf::measure(m), b = sf::measure(smooth);
  CHECK(b.closed);
  CHECK(b.euler == 2);
  CHECK(smooth.triangles == m.triangles);
  CHECK(b.volume == doctest::Approx(a.volume).epsilon(0.01));
  CHECK(spread(smooth) < 0.7 * spread(m));
  const sf::Mesh shrunk = sf::taubinSmooth(m, 10, 0.5f, 0.0f);  // plain Laplacian steps: the sphere shrinks
  CHECK(sf::measure(shrunk).volume < 0.97 * a.volume);
  for (const auto& n : smooth.normals) CHECK(glm::length(n) == doctest::Approx(1.0f).epsilon(1e-4));
}

TEST_CASE("largestComponent keeps the bigger of two spheres, renumbered") {
  const vol::Volume v = vol::makeVolume({48, 24, 24}, [](int x, int y, int z) {
    const float a = 9.0f - glm::length(glm::vec3(x, y, z) - glm::vec3(11.5f, 11.5f, 11.5f));
    const float b = 5.0f - glm::length(glm::vec3(x, y, z) - glm::vec3(35.5f, 11.5f, 11.5f));
    return std::max(a, b);
  });
  const sf::Mesh both = sf::marchingCubes(v, 0.0f);
  CHECK(sf::measure(both).euler == 4);  // two spheres
  const sf::Mesh big = sf::largestComponent(both);
  const sf::MeshStats s = sf::measure(big);
  CHECK(s.closed);
  CHECK(s.euler == 2);
  CHECK(s.volume == doctest::Approx(4.0 / 3.0 * std::numbers::pi * 729.0).epsilon(0.02));
  CHECK(big.vertices.size() == big.normals.size());
  CHECK(s.hi.x < 24.0f);  // the one on the left
}

TEST_CASE("isosurface: several values in one mesh, then the largest piece, smoothing and face normals as asked") {
  // r - |p - c| on a 40^3 grid: the value 12 is the sphere of radius 8, the value 16 the sphere of radius 4.
  const glm::vec3 c(19.5f, 19.3f, 19.7f);
  const vol::Volume v =
      vol::makeVolume({40, 40, 40}, [&](int x, int y, int z) { return 20.0f - glm::length(glm::vec3(x, y, z) - c); });
  const sf::Mesh big = sf::marchingCubes(v, 12.0f), small = sf::marchingCubes(v, 16.0f);
  sf::IsosurfaceSettings s;
  s.values = {12.0f, 16.0f};
  const sf::Mesh both = sf::isosurface(v, s);
  // The second value's vertices after the first's, its triangles renumbered by that many.
  REQUIRE(both.vertices.size() == big.vertices.size() + small.vertices.size());
  REQUIRE(both.triangles.size() == big.triangles.size() + small.triangles.size());
  const auto base = static_cast<uint32_t>(big.vertices.size());
  CHECK(both.vertices[base] == small.vertices[0]);
  CHECK(both.triangles[big.triangles.size()][0] == small.triangles[0][0] + base);
  CHECK(both.normals.size() == both.vertices.size());
  CHECK(sf::measure(both).euler == 4);
  // The largest piece: the radius-8 sphere's triangles alone; face normals: three vertices a triangle.
  s.largestComponent = true;
  s.normals = sf::MeshNormals::Face;
  const sf::Mesh one = sf::isosurface(v, s);
  CHECK(one.triangles.size() == big.triangles.size());
  CHECK(one.vertices.size() == 3 * one.triangles.size());
  sf::MeshStats st;
  sf::isosurface(v, s, &st);
  CHECK(st.closed);  // measured before the face normals split the vertices
  CHECK(st.volume == doctest::Approx(4.0 / 3.0 * std::numbers::pi * 512.0).epsilon(0.02));
  // Smoothing keeps the triangles; no normals asked for: none; a count out of range is refused.
  s = {};
  s.values = {12.0f};
  s.smooth = 5;
  s.normals = sf::MeshNormals::None;
  const sf::Mesh smooth = sf::isosurface(v, s);
  CHECK(smooth.triangles.size() == big.triangles.size());
  CHECK(smooth.normals.empty());
  CHECK(sf::measure(smooth).closed);
  s.smooth = sf::kMaxSmoothIterations + 1;
  CHECK_THROWS_WITH_AS(sf::isosurface(v, s), doctest::Contains("must be in 0..1000"), vislab::Error);
  CHECK(std::string(sf::meshNormalsNames().name(static_cast<int>(sf::MeshNormals::Face))) == "face");
}

TEST_CASE("decimation: a sphere kept to a tenth stays closed and round, its volume within 1.5%") {
  const float r = 20.0f;
  const glm::vec3 c(24.3f, 24.6f, 24.1f);
  const vol::Volume v =
      vol::makeVolume({50, 50, 50}, [&](int x, int y, int z) { return r - glm::length(glm::vec3(x, y, z) - c); });
  const sf::Mesh full = sf::marchingCubes(v, 0.0f);
  double deviation = -1.0;
  size_t opened = 99;
  const sf::Mesh d = sf::decimate(full, 0.1, &deviation, &opened);
  CHECK(opened == 0);
  const sf::MeshStats s = sf::measure(d);
  CHECK(d.triangles.size() <= full.triangles.size() / 10 + 2);
  CHECK(d.triangles.size() >= full.triangles.size() / 12);
  CHECK(s.closed);
  CHECK(s.euler == 2);
  CHECK(s.volume == doctest::Approx(4.0 / 3.0 * std::numbers::pi * r * r * r).epsilon(0.015));
  float worst = 0.0f;  // every vertex kept lies on the sphere within half a voxel
  for (const auto& p : d.vertices) worst = std::max(worst, std::fabs(glm::length(p - c) - r));
  CHECK(worst < 0.5f);
  CHECK(deviation > 0.0);
  CHECK(deviation < 1.0);                          // voxels
  REQUIRE(d.normals.size() == d.vertices.size());  // the faces' mean, pointing out
  for (size_t i = 0; i < d.vertices.size(); ++i)
    CHECK(glm::dot(d.normals[i], glm::normalize(d.vertices[i] - c)) > 0.9f);
  CHECK(sf::decimate(full, 0.1).triangles == d.triangles);  // deterministic
  CHECK(sf::decimate(full, 1.0).triangles.size() == full.triangles.size());
  CHECK(sf::decimateProblem(0.0) != "");
  CHECK(sf::decimateProblem(1.5) != "");
  CHECK(sf::decimateProblem(0.25) == "");
}

TEST_CASE("decimation keeps thin shells closed: no collapse breaks the link condition, the topology stays") {
  // The CT phantom's thin shells fold under edge collapses that ignore the link condition (meshoptimizer opened 1-2
  // edges at 0.2 and 0.1); each collapse here is one OpenMesh allows, so the surface stays closed with its Euler
  // characteristic at every fraction, and the triangles come down to the fraction asked.
  const sf::Mesh full = sf::marchingCubes(vol::makeBuiltin("ct-phantom", 64), 0.5f);
  const sf::MeshStats before = sf::measure(full);
  REQUIRE(before.closed);
  for (const double keep : {0.5, 0.2, 0.1, 0.05}) {
    size_t opened = 99;
    const sf::Mesh d = sf::decimate(full, keep, nullptr, &opened);
    const sf::MeshStats after = sf::measure(d);
    INFO("keep " << keep << ": " << d.triangles.size() << " of " << full.triangles.size());
    CHECK(opened == 0);
    CHECK(after.closed);
    CHECK(after.euler == before.euler);
    CHECK(double(d.triangles.size()) <= keep * double(full.triangles.size()) + 2);
    CHECK(double(d.triangles.size()) >= 0.9 * keep * double(full.triangles.size()));
  }
}

TEST_CASE("isosurface: a cancel flag stops the extraction with 'cancelled'") {
  const auto v = vislab::volume::makeVolume({20, 20, 20}, [](int x, int y, int z) {
    return std::sqrt(static_cast<float>((x - 10) * (x - 10) + (y - 10) * (y - 10) + (z - 10) * (z - 10)));
  });
  std::atomic<bool> cancel{true};
  vislab::surface::IsosurfaceSettings s;
  s.values = {6.0f};
  s.cancel = &cancel;
  CHECK_THROWS_WITH_AS(vislab::surface::isosurface(v, s), doctest::Contains("cancelled"), vislab::Error);
  cancel = false;
  CHECK(!vislab::surface::isosurface(v, s).empty());
}
