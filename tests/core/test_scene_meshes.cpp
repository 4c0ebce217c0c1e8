// Meshes inside the volume view: hand-placed quads in a uniform medium, where what a ray composites is worked out
// by hand (the samples before the quad, the quad lit head-on, the samples behind it).
#include <doctest/doctest.h>

#include <cmath>

#include "render_scene.h"
#include "vislab/render/march_plan.h"
#include "vislab/render/ray_trace.h"
#include "vislab/render/raycaster.h"
#include "vislab/render/scene_meshes.h"
#include "vislab/util/cpu.h"
#include "vislab/volume/bound_grid.h"
#include "vislab/volume/volume.h"

namespace r = vislab::render;
namespace vol = vislab::volume;
namespace tf = vislab::tf;

namespace {
// A square of side 2 h centred on (cx, cy) in the plane z = z0, normal +z, as two triangles.
vislab::surface::Mesh quad(float z0, float cx = 0.0f, float cy = 0.0f, float h = 100.0f) {
  vislab::surface::Mesh m;
  m.vertices = {{cx - h, cy - h, z0}, {cx + h, cy - h, z0}, {cx + h, cy + h, z0}, {cx - h, cy + h, z0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// A 4 x 4 x 16 volume of ones with a TF of red at opacity 0.1 everywhere: each sample at step 1 takes 0.1.
struct Medium {
  vol::Volume v = vol::makeVolume({4, 4, 16}, [](int, int, int) { return 1.0f; });
  tf::TransferFunction1D t{{{0.0f, {1, 0, 0, 0.1f}}, {2.0f, {1, 0, 0, 0.1f}}}};
  r::Scene scene = vislab::test::sceneOf(v, t);
};
}  // namespace

TEST_CASE("mesh layers: nearest first, one past an opaque surface, the near and far limits honoured") {
  const auto a = quad(5.0f), b = quad(8.0f), c = quad(8.0f + 1e-7f);
  const r::Ray ray{{0.3f, -0.2f, 0.0f}, {0, 0, 1}};
  r::MeshHit hits[r::kMaxMeshLayers];
  {
    const r::SceneMeshes opaque({{&b}, {&a}});
    CHECK(opaque.layersNeeded() == 1);
    REQUIRE(opaque.trace(ray, hits) == 1);
    CHECK(hits[0].t == doctest::Approx(5.0f));
    CHECK(hits[0].mesh == 1);
    CHECK(std::fabs(hits[0].normal.z) == doctest::Approx(1.0f));  // area-weighted normals made for a bare mesh
  }
  const r::SceneMeshes glass({{&b, {1, 1, 1}, 0.5f}, {&a, {1, 1, 1}, 0.5f}, {&c, {1, 1, 1}, 0.5f}});
  CHECK(glass.layersNeeded() == r::kMaxMeshLayers);
  REQUIRE(glass.trace(ray, hits) == 2);  // c lies within the separation of b: one surface
  CHECK(hits[0].t == doctest::Approx(5.0f));
  CHECK(hits[1].t == doctest::Approx(8.0f));
  r::Ray clipped = ray;
  clipped.tMin = 6.0f;
  REQUIRE(glass.trace(clipped, hits) == 1);
  CHECK(hits[0].t == doctest::Approx(8.0f));
  clipped.tMin = 0.0f, clipped.tMax = 4.0f;
  CHECK(glass.trace(clipped, hits) == 0);
  const r::Ray away{{0.3f, -0.2f, 0.0f}, {0, 0, -1}};
  CHECK(glass.trace(away, hits) == 0);
}

TEST_CASE("an opaque mesh stops the ray: the volume before it over the lit mesh") {
  Medium md;
  const auto m = quad(7.5f, 1.5f, 1.5f);
  const r::SceneMeshes meshes({{&m, {0, 1, 0}, 1.0f}});
  md.scene.meshes = &meshes;
  r::RenderSettings s;
  s.earlyTermination = 1.0f;
  const r::Ray ray{{1.5f, 1.5f, -5.0f}, {0, 0, 1}};
  // Samples at z = 0 .. 7 (8 of them) before the quad; the quad faces the eye with the light there: Phong gives
  // k_a + k_d = 0.8 of green and k_s = 0.2 of white.
  const float av = 1.0f - std::pow(0.9f, 8.0f);
  const glm::vec4 c = r::castRay(md.scene, s, ray, 0.0f);
  CHECK(c.x == doctest::Approx(av + (1 - av) * 0.2f).epsilon(1e-5));
  CHECK(c.y == doctest::Approx((1 - av) * 1.0f).epsilon(1e-5));
  CHECK(c.z == doctest::Approx((1 - av) * 0.2f).epsilon(1e-5));
  CHECK(c.w == doctest::Approx(1.0f));
  // A mesh in front of the box hides it all; one behind it leaves the volume's 16 samples over it.
  const auto front = quad(-2.0f, 1.5f, 1.5f), back = quad(20.0f, 1.5f, 1.5f);
  const r::SceneMeshes before({{&front, {0, 0, 1}, 1.0f}}), behind({{&back, {0, 0, 1}, 1.0f}});
  md.scene.meshes = &before;
  const glm::vec4 f = r::castRay(md.scene, s, ray, 0.0f);
  CHECK(f.x == doctest::Approx(0.2f));
  CHECK(f.z == doctest::Approx(1.0f));
  md.scene.meshes = &behind;
  const glm::vec4 g = r::castRay(md.scene, s, ray, 0.0f);
  const float a16 = 1.0f - std::pow(0.9f, 16.0f);
  CHECK(g.x == doctest::Approx(a16 + (1 - a16) * 0.2f).epsilon(1e-5));
  CHECK(g.z == doctest::Approx((1 - a16) * 1.0f).epsilon(1e-5));
}

TEST_CASE("a translucent mesh is composited between the volume's samples") {
  Medium md;
  const auto m = quad(7.5f, 1.5f, 1.5f);
  const r::SceneMeshes meshes({{&m, {0, 1, 0}, 0.5f}});
  md.scene.meshes = &meshes;
  r::RenderSettings s;
  s.earlyTermination = 1.0f;
  s.background = {0, 0, 1};
  const r::Ray ray{{1.5f, 1.5f, -5.0f}, {0, 0, 1}};
  // 8 samples (z = 0 .. 7), the quad at half opacity, then 8 samples from z = 7.5 (7.5 .. 14.5), then the blue
  // background.
  const float a8 = 1.0f - std::pow(0.9f, 8.0f);
  glm::vec3 C(a8, 0, 0);
  float A = a8;
  C += (1 - A) * 0.5f * glm::vec3(0.2f, 1.0f, 0.2f);
  A += (1 - A) * 0.5f;
  C += (1 - A) * a8 * glm::vec3(1, 0, 0);
  A += (1 - A) * a8;
  const glm::vec4 c = r::castRay(md.scene, s, ray, 0.0f);
  CHECK(c.x == doctest::Approx(C.x).epsilon(1e-5));
  CHECK(c.y == doctest::Approx(C.y).epsilon(1e-5));
  CHECK(c.z == doctest::Approx(C.z + (1 - A)).epsilon(1e-5));
  CHECK(c.w == doctest::Approx(A).epsilon(1e-5));

  // The ray inspector's record of it: the 16 samples, the quad between them at t = 12.5 (5 before the box) with its
  // lit colour at half opacity, the samples behind it accumulating over it, and castRay's colour.
  const r::RayTrace tr = r::traceRay(md.scene, s, ray, 0.0f);
  CHECK(tr.color == c);
  REQUIRE(tr.samples.size() == 16);
  REQUIRE(tr.meshes.size() == 1);
  CHECK(tr.meshes[0].t == doctest::Approx(12.5f));
  CHECK(tr.meshes[0].mesh == 0);
  CHECK(tr.meshes[0].color.y == doctest::Approx(0.5f));
  CHECK(tr.meshes[0].acc.w == doctest::Approx(a8 + (1 - a8) * 0.5f));
  CHECK(tr.samples[7].t < tr.meshes[0].t);
  CHECK(tr.samples[8].t == doctest::Approx(tr.meshes[0].t));  // the volume behind starts at the surface
  CHECK(tr.samples[7].acc.w == doctest::Approx(a8));
  CHECK(tr.samples[15].acc.w == doctest::Approx(A).epsilon(1e-5));  // over the quad and what lies before it
  CHECK(tr.stop == r::RayStop::LeftBox);
  CHECK(r::rayTraceCsv(tr).find("# mesh: 0 at t=12.5 color=") != std::string::npos);
  // Opaque, it ends the record there.
  const r::SceneMeshes wall({{&m, {0, 1, 0}, 1.0f}});
  md.scene.meshes = &wall;
  const r::RayTrace stopped = r::traceRay(md.scene, s, ray, 0.0f);
  CHECK(stopped.samples.size() == 8);
  CHECK(stopped.stop == r::RayStop::Mesh);
  CHECK(stopped.stopT == doctest::Approx(12.5f));
  CHECK(stopped.color == r::castRay(md.scene, s, ray, 0.0f));
}

TEST_CASE("MIP shows a mesh where the projection is dark; renderImage draws meshes outside the box") {
  const auto v = vol::makeVolume({4, 4, 4}, [](int x, int, int) { return x < 2 ? 0.0f : 1.0f; });
  const tf::TransferFunction1D t({{0.0f, {1, 1, 1, 0.0f}}, {1.0f, {1, 1, 1, 1.0f}}});
  auto sc = vislab::test::sceneOf(v, t);
  const auto m = quad(10.0f);  // behind the box, and wider than it
  const r::SceneMeshes meshes({{&m, {0, 0, 1}, 1.0f}});
  sc.meshes = &meshes;
  r::RenderSettings s;
  s.mode = r::Mode::Mip;
  const auto cam = r::cameraFromView(v.dims, "+z", 0.5f, true, 8, 8);  // zoom 0.5: the box fills the middle
  r::Image img;
  REQUIRE(r::renderImage(sc, s, cam, 8, 8, img));
  // Blue lit head-on: 0.8 of blue and 0.2 of white, where the maximum is 0 (x < 2) and beside the box.
  CHECK(img.at(0, 4).z == doctest::Approx(1.0f));
  CHECK(img.at(0, 4).x == doctest::Approx(0.2f));
  CHECK(img.at(3, 4).z == doctest::Approx(1.0f));
  CHECK(img.at(5, 4).x == doctest::Approx(1.0f));  // the maximum 1 hides the mesh
  CHECK(img.at(5, 4).z == doctest::Approx(1.0f));
  CHECK(r::volumeLayer(r::Mode::Composite, {0.5f, 0.5f, 0.5f, 0.25f}, glm::vec3(0.4f)).x == doctest::Approx(0.2f));
}

TEST_CASE("renderImage with opaque meshes: the packets march to the surface and give castRay's colour") {
  const auto v = vol::makeVolume({40, 36, 30}, [](int x, int y, int z) {
    return std::sin(0.3f * static_cast<float>(x)) * std::cos(0.2f * static_cast<float>(y)) + 0.05f * z;
  });
  const tf::TransferFunction1D t({{-2.0f, {0.2f, 0.4f, 1.0f, 0.0f}},
                                  {0.0f, {0.2f, 0.4f, 1.0f, 0.0f}},
                                  {0.5f, {1.0f, 0.6f, 0.2f, 0.2f}},
                                  {2.5f, {1, 1, 1, 0.6f}}});
  auto sc = vislab::test::sceneOf(v, t);
  const vol::BoundGrid bound = vol::boundGrid(v);  // what the packets need (with AVX2 and FMA)
  sc.skipBound = &bound;
  sc.gradientsFromVoxels = true;
  vislab::surface::Mesh sheet;  // tilted through the middle, wider than the box
  sheet.vertices = {{-20, -20, 5}, {60, -20, 25}, {60, 60, 25}, {-20, 60, 5}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  const r::SceneMeshes meshes({{&sheet, {0.3f, 0.9f, 0.5f}, 1.0f}});
  sc.meshes = &meshes;
  for (const r::Mode mode : {r::Mode::Composite, r::Mode::Mip}) {
    r::RenderSettings s;
    s.mode = mode;
    s.shading = mode == r::Mode::Composite ? r::Shading::Phong : r::Shading::None;
    const int w = 48, h = 40;
    const auto cam = r::cameraFromAngles(v.dims, 30, 20, 1.0f, false, w, h);
    const r::MarchPlan plan = r::planMarch(sc, s);
    CHECK((plan.compositePackets || plan.mipPackets) == (vislab::util::hasAvx2() && vislab::util::hasFma()));
    r::Image img;
    REQUIRE(r::renderImage(sc, s, cam, w, h, img));
    float most = 0.0f;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const glm::vec4 c = r::castRay(sc, s, cam.ray(static_cast<float>(x), static_cast<float>(y), w, h), 0.0f);
        for (int k = 0; k < 4; ++k) most = std::max(most, std::fabs(c[k] - img.at(x, y)[k]));
      }
    CAPTURE(static_cast<int>(mode));
    CHECK(most <= 2e-6f);
  }
}
