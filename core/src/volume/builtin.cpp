#include "vislab/volume/builtin.h"

#include <algorithm>
#include <cmath>

#include "vislab/util/error.h"

namespace vislab::volume {

namespace {
constexpr float kPi = 3.14159265358979f;

// The ShaderToy lighting scene (course assignment 1, task 3b): two cubes (centre 0, half-width 1;
// centre (1, 1, 1), half-width 1.5) and a sphere (centre (1, 0, 3), radius 0.5) with densities 0.015,
// 0.02, 0.03 that add up, in the box (-1.5)^3 .. (2.5, 2.5, 3.5). Stored x1000 (15, 20, 30).
Volume lightingScene(int size) {
  const glm::vec3 lo(-1.5f), hi(2.5f, 2.5f, 3.5f);
  const float step = (hi.z - lo.z) / (size - 1);
  const glm::ivec3 dims(static_cast<int>((hi.x - lo.x) / step) + 1, static_cast<int>((hi.y - lo.y) / step) + 1, size);
  return makeVolume(dims, [&](int x, int y, int z) {
    const glm::vec3 p = lo + step * glm::vec3(x, y, z);
    auto inCube = [&](glm::vec3 c, float h) { return glm::all(glm::lessThanEqual(glm::abs(p - c), glm::vec3(h))); };
    float d = 0.0f;
    if (inCube(glm::vec3(0.0f), 1.0f)) d += 15.0f;
    if (inCube(glm::vec3(1.0f), 1.5f)) d += 20.0f;
    if (glm::length(p - glm::vec3(1.0f, 0.0f, 3.0f)) <= 0.5f) d += 30.0f;
    return d;
  });
}

// Marschner and Lobb, "An evaluation of reconstruction filters for volume rendering" (1994): on
// [-1, 1]^3, f = (1 - sin(pi z / 2) + a (1 + cos(2 pi fM cos(pi r / 2)))) / (2 (1 + a)), r = sqrt(x^2 + y^2),
// fM = 6, a = 0.25.
Volume marschnerLobb(int size) {
  const float fM = 6.0f, a = 0.25f;
  return makeVolume(glm::ivec3(size), [&](int x, int y, int z) {
    const float px = -1 + 2.0f * x / (size - 1), py = -1 + 2.0f * y / (size - 1), pz = -1 + 2.0f * z / (size - 1);
    const float r = std::sqrt(px * px + py * py);
    return (1 - std::sin(kPi * pz / 2) + a * (1 + std::cos(2 * kPi * fM * std::cos(kPi * r / 2)))) / (2 * (1 + a));
  });
}

// 3D Shepp-Logan phantom (Kak and Slaney's ellipsoids, Toft's modified intensities) on [-1, 1]^3.
Volume sheppLogan(int size) {
  struct E {
    float A, a, b, c, x0, y0, z0, phiDeg;
  };
  const E es[] = {
      {1.0f, 0.69f, 0.92f, 0.81f, 0, 0, 0, 0},           {-0.8f, 0.6624f, 0.874f, 0.78f, 0, -0.0184f, 0, 0},
      {-0.2f, 0.11f, 0.31f, 0.22f, 0.22f, 0, 0, -18},    {-0.2f, 0.16f, 0.41f, 0.28f, -0.22f, 0, 0, 18},
      {0.1f, 0.21f, 0.25f, 0.41f, 0, 0.35f, -0.15f, 0},  {0.1f, 0.046f, 0.046f, 0.05f, 0, 0.1f, 0.25f, 0},
      {0.1f, 0.046f, 0.046f, 0.05f, 0, -0.1f, 0.25f, 0}, {0.1f, 0.046f, 0.023f, 0.05f, -0.08f, -0.605f, 0, 0},
      {0.1f, 0.023f, 0.023f, 0.02f, 0, -0.606f, 0, 0},   {0.1f, 0.023f, 0.046f, 0.02f, 0.06f, -0.605f, 0, 0}};
  return makeVolume(glm::ivec3(size), [&](int x, int y, int z) {
    const glm::vec3 p(-1 + 2.0f * x / (size - 1), -1 + 2.0f * y / (size - 1), -1 + 2.0f * z / (size - 1));
    float v = 0.0f;
    for (const E& e : es) {
      const float phi = e.phiDeg * kPi / 180.0f, c = std::cos(phi), s = std::sin(phi);
      const glm::vec3 q = p - glm::vec3(e.x0, e.y0, e.z0);
      const float u = c * q.x + s * q.y, w = -s * q.x + c * q.y;
      if (u * u / (e.a * e.a) + w * w / (e.b * e.b) + q.z * q.z / (e.c * e.c) <= 1.0f) v += e.A;
    }
    return v;
  });
}

// A CT-like test object in CT numbers + 1000 (air 0, fat 900, soft tissue 1040, bone 1800, metal 3000):
// an elliptic body with a fat layer, two lungs (air), a spine and ribs (bone) and a metal implant.
Volume ctPhantom(int size) {
  const int nz = std::max(8, size * 3 / 4);
  return makeVolume(glm::ivec3(size, size, nz), [&](int x, int y, int z) {
    const float px = -1 + 2.0f * x / (size - 1), py = -1 + 2.0f * y / (size - 1), pz = -1 + 2.0f * z / (nz - 1);
    const float body = px * px / 0.81f + py * py / 0.49f;
    if (body > 1.0f || std::fabs(pz) > 0.9f) return 0.0f;
    float v = body > 0.8f ? 900.0f : 1040.0f;
    for (float side : {-0.4f, 0.4f})
      if ((px - side) * (px - side) / 0.08f + (py + 0.05f) * (py + 0.05f) / 0.16f + pz * pz / 0.5f < 1.0f) v = 150.0f;
    if (px * px + (py - 0.5f) * (py - 0.5f) < 0.012f) v = 1800.0f;  // spine
    const float ring = std::sqrt(px * px / 0.64f + py * py / 0.36f);
    if (std::fabs(ring - 0.93f) < 0.03f && std::fmod(std::fabs(pz) + 1.0f, 0.25f) < 0.08f) v = 1800.0f;  // ribs
    if ((px + 0.1f) * (px + 0.1f) + (py + 0.35f) * (py + 0.35f) + (pz - 0.3f) * (pz - 0.3f) < 0.004f) v = 3000.0f;
    return v;
  });
}
}  // namespace

const std::vector<std::string>& builtinNames() {
  static const std::vector<std::string> names = {"lighting-scene", "marschner-lobb", "shepp-logan", "ct-phantom"};
  return names;
}

Volume makeBuiltin(const std::string& nameIn, int size) {
  const std::string name = nameIn.rfind("builtin:", 0) == 0 ? nameIn.substr(8) : nameIn;
  if (size < 8 || size > 512) throw Error("builtin:" + name, "size must be in 8..512");
  Volume v;
  if (name == "lighting-scene")
    v = lightingScene(size);
  else if (name == "marschner-lobb")
    v = marschnerLobb(size);
  else if (name == "shepp-logan")
    v = sheppLogan(size);
  else if (name == "ct-phantom")
    v = ctPhantom(size);
  else
    throw Error("builtin:" + name,
                "unknown built-in volume; choose lighting-scene, marschner-lobb, shepp-logan or ct-phantom");
  return v;
}

}  // namespace vislab::volume
