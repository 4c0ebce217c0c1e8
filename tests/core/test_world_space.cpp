// Rendering in world space: rays from a world camera marched in index space through the volume's affine, and
// the cameras as ParaView states them, held against hand-computed projections and a sphere of known radius.
#include <doctest/doctest.h>

#include <cmath>

#include "render_scene.h"
#include "vislab/render/camera_spec.h"
#include "vislab/render/raycaster.h"
#include "vislab/render/view_annotations.h"
#include "vislab/util/error.h"
#include "vislab/volume/gradient.h"
#include "vislab/volume/second_derivative.h"

namespace r = vislab::render;
namespace vol = vislab::volume;
namespace tf = vislab::tf;

namespace {
// 0.7 x 0.6 x 1.2 mm voxels turned by 35 degrees about (1, 2, 2) / 3 (Rodrigues' formula), x flipped.
vol::Geometry obliqueGeometry() {
  const double a = 35.0 * 3.141592653589793 / 180.0;
  const glm::dvec3 k(1.0 / 3, 2.0 / 3, 2.0 / 3);
  const glm::dmat3 kx(0, k.z, -k.y, -k.z, 0, k.x, k.y, -k.x, 0);
  glm::dmat3 rot = glm::dmat3(1.0) + std::sin(a) * kx + (1 - std::cos(a)) * kx * kx;
  rot[0] = -rot[0];
  return vol::geometryFrom({0.7, 0.6, 1.2}, rot, {12.0, -30.0, 7.5}, true, "oblique");
}
// A solid sphere of radius `radius` (world units) about the world centre of the box: the value is 100 + radius
// minus the world distance, so the iso-surface 100 is the sphere whatever the grid (outside the box: 0).
vol::Volume sphereIn(const vol::Geometry& g, glm::ivec3 dims, double radius, glm::dvec3& centre) {
  centre = g.toWorld(0.5 * (glm::dvec3(dims) - 1.0));
  vol::Volume v = vol::makeVolume(dims, [&](int x, int y, int z) {
    return static_cast<float>(100.0 + radius - glm::length(g.toWorld({x, y, z}) - centre));
  });
  v.geometry = g;
  return v;
}
// Pixels whose ray hits the iso-surface (alpha 1 over a transparent background).
int hitPixels(const r::Image& img) {
  int n = 0;
  for (const auto& p : img.pixels) n += p.w > 0.5f ? 1 : 0;
  return n;
}
}  // namespace

TEST_CASE("a camera stated as ParaView does projects known points where a hand computation puts them") {
  // Eye 10 above the origin looking down -z, up +y, 90 degrees: the focal length is (h / 2) / tan(45) = 50 px
  // for h = 100; right = direction x up = (0, 0, -1) x (0, 1, 0) = (1, 0, 0).
  r::CameraSpec spec;
  spec.position = {0, 0, 10};
  spec.focalPoint = {0, 0, 0};
  spec.viewUp = {0, 1, 0.5f};  // not perpendicular: made so
  spec.viewAngle = 90;
  const r::VolumeCamera cam = r::cameraFromSpec(spec, 100, 100);
  glm::vec2 px;
  REQUIRE(cam.project({0, 5, 0}, 100, 100, px));  // 5 up at depth 10: 25 px above the centre
  CHECK(px.x == doctest::Approx(49.5));
  CHECK(px.y == doctest::Approx(24.5));           // row 0 at the top
  REQUIRE(cam.project({5, 0, 0}, 100, 100, px));  // 25 px right
  CHECK(px.x == doctest::Approx(74.5));
  CHECK(px.y == doctest::Approx(49.5));
  // The ray through that pixel passes through the point.
  const r::Ray ray = cam.ray(74.5f, 49.5f, 100, 100);
  const glm::vec3 onRay = ray.origin + 10.0f / std::fabs(ray.direction.z) * ray.direction;
  CHECK(onRay.x == doctest::Approx(5.0f).epsilon(1e-5));
  // Parallel projection: parallel scale 20 is half of 100 rows, 0.4 world units per pixel.
  spec.ortho = true;
  spec.parallelScale = 20;
  const r::VolumeCamera par = r::cameraFromSpec(spec, 100, 100);
  REQUIRE(par.project({4, -8, 3}, 100, 100, px));
  CHECK(px.x == doctest::Approx(49.5 + 10));
  CHECK(px.y == doctest::Approx(49.5 + 20));
  // And back: the spec of a camera is the spec it came from.
  const r::CameraSpec back = r::specOfCamera(par, 100);
  CHECK(back.parallelScale == doctest::Approx(20));
  CHECK(back.position.z == doctest::Approx(10));
  CHECK(back.viewUp.y == doctest::Approx(1));
  // Degenerate cameras are errors that name the option.
  spec.viewUp = {0, 0, 1};
  CHECK_THROWS_WITH_AS(r::cameraFromSpec(spec, 10, 10), doctest::Contains("--view-up"), vislab::Error);
  spec.viewUp = {0, 1, 0};
  spec.focalPoint = spec.position;
  CHECK_THROWS_WITH_AS(r::cameraFromSpec(spec, 10, 10), doctest::Contains("--camera-position"), vislab::Error);
}

TEST_CASE("perspective zoom narrows the field of view: a point's offset from the centre doubles at zoom 2") {
  r::VolumeCamera cam = r::cameraFromAngles({20, 20, 20}, 0, 0, 1.0f, false, 64, 64);
  glm::vec2 a, b;
  REQUIRE(cam.project(cam.target + glm::vec3(3, 0, 2), 64, 64, a));
  cam.zoom = 2.0f;
  REQUIRE(cam.project(cam.target + glm::vec3(3, 0, 2), 64, 64, b));
  CHECK(b.x - 31.5f == doctest::Approx(2.0f * (a.x - 31.5f)));
  CHECK(b.y - 31.5f == doctest::Approx(2.0f * (a.y - 31.5f)));
}

TEST_CASE("a sphere of radius r mm in an anisotropic, oblique grid renders as a circle of the right radius") {
  const vol::Geometry g = obliqueGeometry();
  glm::dvec3 centre;
  const double radius = 9.0;  // mm
  const vol::Volume v = sphereIn(g, {40, 44, 26}, radius, centre);
  const auto grads = vol::computeGradients(v);
  r::Scene sc = vislab::test::sceneOf(v, tf::TransferFunction1D({{0, {1, 1, 1, 1}}, {200, {1, 1, 1, 1}}}));
  sc.gradients = &grads;
  r::RenderSettings s;
  s.mode = r::Mode::Iso;
  s.isoValue = 100.0f;
  s.shading = r::Shading::Phong;
  s.background = glm::vec3(0.0f);
  s.step = 0.5f;
  const int w = 80, h = 80;
  // Parallel: scale 20 mm is half of 80 rows, 0.5 mm per pixel: radius 18 px, area pi 18^2.
  r::CameraSpec spec;
  spec.focalPoint = glm::vec3(centre);
  spec.position = glm::vec3(centre) + glm::vec3(30, -40, 50);
  spec.viewUp = {0, 0, 1};
  spec.ortho = true;
  spec.parallelScale = 20;
  r::Image img;
  r::renderImage(sc, s, r::cameraFromSpec(spec, w, h), w, h, img);
  const double pxRadius = std::sqrt(hitPixels(img) / 3.141592653589793);
  CHECK(pxRadius == doctest::Approx(radius / 0.5).epsilon(0.02));
  // The disc is centred on the image centre: its hit pixels balance about (39.5, 39.5).
  double sx = 0, sy = 0;
  int n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (img.at(x, y).w > 0.5f) sx += x, sy += y, ++n;
  CHECK(sx / n == doctest::Approx(39.5).epsilon(0.01));
  CHECK(sy / n == doctest::Approx(39.5).epsilon(0.01));
  // Diffuse light alone (at the eye) is N . V: 1 where the sphere faces the eye, at the disc's centre, with world
  // normals; index-space normals of this grid would lean by tens of degrees.
  s.material = {0.0f, 1.0f, 0.0f, 1.0f};
  s.isoColor = glm::vec3(1.0f);
  r::renderImage(sc, s, r::cameraFromSpec(spec, w, h), w, h, img);
  CHECK(img.at(40, 40).x >= 0.995f);
  CHECK(img.at(40, 40 + 9).x == doctest::Approx(std::cos(std::asin(9.5 * 0.5 / radius))).epsilon(0.02));
  // Perspective from 60 mm, 30 degrees: the silhouette's half-angle is asin(r / D), its radius on the image
  // f tan(asin(r / D)) with f = (h / 2) / tan(15 degrees).
  spec.ortho = false;
  spec.viewAngle = 30;
  spec.position = glm::vec3(centre) + 60.0f * glm::normalize(glm::vec3(30, -40, 50));
  r::renderImage(sc, s, r::cameraFromSpec(spec, w, h), w, h, img);
  const double f = 40.0 / std::tan(15.0 * 3.141592653589793 / 180.0);
  const double expected = f * std::tan(std::asin(radius / 60.0));
  CHECK(std::sqrt(hitPixels(img) / 3.141592653589793) == doctest::Approx(expected).epsilon(0.02));
}

TEST_CASE("the clipping range cuts the sphere: a near plane past its front shows the inside") {
  glm::dvec3 centre;
  const vol::Volume v = sphereIn(obliqueGeometry(), {30, 34, 20}, 8.0, centre);
  r::Scene sc = vislab::test::sceneOf(v, tf::TransferFunction1D({{0, {1, 1, 1, 1}}, {200, {1, 1, 1, 1}}}));
  r::RenderSettings s;
  s.mode = r::Mode::Iso;
  s.isoValue = 100.0f;
  r::CameraSpec spec;
  spec.focalPoint = glm::vec3(centre);
  spec.position = glm::vec3(centre) + glm::vec3(0, -50, 0);
  spec.ortho = true;
  spec.parallelScale = 10;
  const r::Ray whole = r::cameraFromSpec(spec, 9, 9).ray(4, 4, 9, 9);
  float t, value;
  REQUIRE(r::firstHit(sc, s, whole, t, value));
  // The march ray's t counts the smallest spacing (0.6 mm): the front of the sphere is 50 - 8 mm away.
  CHECK(t * 0.6f == doctest::Approx(42.0f).epsilon(0.01));
  spec.clipRange = {45, 100};  // past the front: the first sample is inside, already above the iso value
  const r::Ray cut = r::cameraFromSpec(spec, 9, 9).ray(4, 4, 9, 9);
  REQUIRE(r::firstHit(sc, s, cut, t, value));
  CHECK(t * 0.6f == doctest::Approx(45.0f).epsilon(0.01));
  spec.clipRange = {1, 40};  // the far plane before the sphere: nothing
  CHECK_FALSE(r::firstHit(sc, s, r::cameraFromSpec(spec, 9, 9).ray(4, 4, 9, 9), t, value));
}

TEST_CASE("world gradients: index differences over the spacing, turned by the direction") {
  // f = 2 x_world + 3 y_world - z_world is linear: its world gradient is (2, 3, -1) everywhere inside.
  const vol::Geometry g = obliqueGeometry();
  vol::Volume v = vol::makeVolume({8, 8, 8}, [&](int x, int y, int z) {
    const glm::dvec3 p = g.toWorld({x, y, z});
    return static_cast<float>(2 * p.x + 3 * p.y - p.z);
  });
  v.geometry = g;
  const auto grads = vol::computeGradients(v);
  const glm::vec3 gr = grads.at(4, 4, 4);
  CHECK(gr.x == doctest::Approx(2.0f).epsilon(1e-4));
  CHECK(gr.y == doctest::Approx(3.0f).epsilon(1e-4));
  CHECK(gr.z == doctest::Approx(-1.0f).epsilon(1e-4));
}

TEST_CASE("the same picture in index and in world units when the geometry only moves and scales the box") {
  // A sphere in an isotropic grid of 2 mm voxels, shifted: the world camera fitted to it sees what the
  // identity camera sees of the same voxels.
  vol::Volume a = vol::makeVolume({24, 24, 24}, [](int x, int y, int z) {
    return 10.0f - std::sqrt(static_cast<float>((x - 11.5) * (x - 11.5) + (y - 11.5) * (y - 11.5) + (z - 9) * (z - 9)));
  });
  vol::Volume b = a;
  b.geometry = vol::geometryFrom({2, 2, 2}, glm::dmat3(1.0), {-100, 40, 3}, false, "scaled");
  const tf::TransferFunction1D t({{-20, {1, 0.5f, 0, 0}}, {0, {1, 0.5f, 0, 0.1f}}, {10, {1, 1, 1, 0.6f}}});
  r::RenderSettings s;
  s.mode = r::Mode::Composite;
  r::Image ia, ib;
  r::renderImage(vislab::test::sceneOf(a, t), s, r::cameraFromAngles(a.dims, 30, 20, 1, false, 40, 40), 40, 40, ia);
  r::renderImage(vislab::test::sceneOf(b, t), s, r::cameraFromAngles(b.geometry, b.dims, 30, 20, 1, false, 40, 40), 40,
                 40, ib);
  float most = 0;
  for (size_t i = 0; i < ia.pixels.size(); ++i)
    for (int k = 0; k < 4; ++k) most = std::max(most, std::fabs(ia.pixels[i][k] - ib.pixels[i][k]));
  CHECK(most < 1e-3f);
}

TEST_CASE("opacity refers to the smallest spacing, or to the opacity unit distance in world units") {
  // A uniform medium of 0.5 mm voxels, 21 samples at step 1 (0.5 mm apart) over 10 mm: per sample the TF's 0.1
  // as it is (the reference is one smallest spacing), or corrected to 0.5 / 1 of it with a unit distance of 1 mm.
  vol::Volume v = vol::makeVolume({4, 4, 21}, [](int, int, int) { return 1.0f; });
  v.geometry = vol::geometryFrom({0.5, 0.5, 0.5}, glm::dmat3(1.0), {0, 0, 0}, false, "half");
  const tf::TransferFunction1D t({{0.0f, {1, 1, 1, 0.1f}}, {2.0f, {1, 1, 1, 0.1f}}});
  r::RenderSettings s;
  s.earlyTermination = 1.0f;
  s.emptySpaceSkipping = false;
  const r::Ray ray{{0.75f, 0.75f, -3.0f}, {0, 0, 1}};
  const auto sc = vislab::test::sceneOf(v, t);
  CHECK(r::castRay(sc, s, ray, 0.0f).w == doctest::Approx(1.0 - std::pow(0.9, 21)).epsilon(1e-4));
  s.opacityUnitDistance = 1.0f;
  CHECK(r::castRay(sc, s, ray, 0.0f).w == doctest::Approx(1.0 - std::pow(0.9, 21 * 0.5)).epsilon(1e-4));
}

TEST_CASE("annotations: the orientation cube labels the faces that face the eye; the scale bar is a round length") {
  // Looking along +y (from behind the patient): only the posterior face, P, faces the eye.
  r::VolumeCamera cam = r::cameraFromView({10, 10, 10}, "+y", 1.0f, true, 200, 100);
  auto marker = r::orientationMarker(cam, true, 200, 100);
  REQUIRE(marker.labels.size() == 1);
  CHECK(marker.labels[0].text == "P");
  CHECK(marker.lines.size() == 12);  // the cube's edges
  // Without an anatomical frame: a triad x, y, z; +x points right in the image, +z up (row numbers fall).
  marker = r::orientationMarker(cam, false, 200, 100);
  REQUIRE(marker.lines.size() == 3);
  CHECK(marker.lines[0].b.x > marker.lines[0].a.x);
  CHECK(marker.lines[2].b.y < marker.lines[2].a.y);
  // 0.5 world units per pixel: a fifth of 200 px is 20 units, a round length: 40 px, labelled "20 mm".
  cam.orthoPixel = 0.5f;
  const auto bar = r::scaleBar(cam, true, 200, 100);
  CHECK(bar.lines[0].b.x - bar.lines[0].a.x == doctest::Approx(40.0f));
  CHECK(bar.labels[0].text == "20 mm");
  CHECK(r::roundLength(76) == 100);
  CHECK(r::roundLength(0.031) == doctest::Approx(0.02));
  r::Image img;
  img.width = 200, img.height = 100;
  img.pixels.assign(200 * 100, glm::vec4(0.0f));
  r::drawOverlay(img, bar);
  const glm::vec2 mid = 0.5f * (bar.lines[0].a + bar.lines[0].b);
  CHECK(img.at(static_cast<int>(mid.x), static_cast<int>(mid.y)).x > 0.9f);
  CHECK(img.at(5, 5).x == 0.0f);
}

TEST_CASE("the second derivative along the gradient in world units: a paraboloid in an oblique grid") {
  // f = |p_world - c|^2 has H = 2 I in the world: f'' = 2 along any direction, whatever the grid.
  const vol::Geometry g = obliqueGeometry();
  const glm::dvec3 c = g.toWorld({6, 6, 6});
  vol::Volume v = vol::makeVolume({13, 13, 13}, [&](int x, int y, int z) {
    const glm::dvec3 d = g.toWorld({x, y, z}) - c;
    return static_cast<float>(glm::dot(d, d));
  });
  v.geometry = g;
  const auto second = vol::computeSecondDerivative(vol::computeGradients(v), v.geometry);
  for (glm::ivec3 p : {glm::ivec3(4, 6, 6), glm::ivec3(7, 5, 8), glm::ivec3(6, 8, 4)}) {
    INFO(p.x << "," << p.y << "," << p.z);
    CHECK(second.at(p.x, p.y, p.z) == doctest::Approx(2.0).epsilon(1e-3));
  }
}
