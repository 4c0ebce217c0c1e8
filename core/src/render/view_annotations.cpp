#include "vislab/render/view_annotations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <stb/stb_easy_font.h>

namespace vislab::render {

namespace {
// The screen direction (x right, y down) of a world vector, by the camera's right and up.
glm::vec2 onScreen(const VolumeCamera& cam, glm::vec3 v) {
  const glm::vec3 right = glm::normalize(glm::cross(cam.forward, cam.up));
  return {glm::dot(v, right), -glm::dot(v, cam.up)};
}
}  // namespace

Overlay orientationMarker(const VolumeCamera& cam, bool anatomical, int w, int h) {
  Overlay o;
  const float size = 0.035f * static_cast<float>(std::min(w, h)) + 12.0f;  // half the cube's edge, pixels
  const glm::vec2 centre(size * 1.6f + 6.0f, static_cast<float>(h) - size * 1.6f - 6.0f);
  const glm::vec3 axisColor[3] = {{1.0f, 0.35f, 0.3f}, {0.35f, 0.9f, 0.35f}, {0.4f, 0.6f, 1.0f}};
  if (!anatomical) {  // a triad: world x, y, z
    const char* names[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      glm::vec3 e(0.0f);
      e[k] = 1.0f;
      const glm::vec2 tip = centre + size * onScreen(cam, e);
      o.lines.push_back({centre, tip, axisColor[k], 2.0f});
      o.labels.push_back({centre + 1.3f * size * onScreen(cam, e), names[k], axisColor[k]});
    }
    return o;
  }
  // A cube of the world axes: its 12 edges, the faces that face the eye labelled (RAS: +x is the patient's right).
  for (int a = 0; a < 8; ++a)
    for (int k = 0; k < 3; ++k) {
      if (a & (1 << k)) continue;
      const int b = a | (1 << k);
      auto corner = [](int c) { return glm::vec3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1); };
      o.lines.push_back(
          {centre + size * onScreen(cam, corner(a)), centre + size * onScreen(cam, corner(b)), glm::vec3(0.85f), 1.0f});
    }
  const char* faces[3][2] = {{"R", "L"}, {"A", "P"}, {"S", "I"}};
  for (int k = 0; k < 3; ++k)
    for (int sgn = 0; sgn < 2; ++sgn) {
      glm::vec3 n(0.0f);
      n[k] = sgn == 0 ? 1.0f : -1.0f;
      if (glm::dot(n, cam.forward) >= -0.05f) continue;  // faces away from the eye
      o.labels.push_back({centre + size * onScreen(cam, n), faces[k][sgn], axisColor[k]});
    }
  return o;
}

double roundLength(double target) {
  if (!(target > 0.0)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  const double m = target / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

Overlay scaleBar(const VolumeCamera& cam, bool anatomical, int w, int h) {
  Overlay o;
  // World units per pixel at the focal point.
  const double perPixel =
      cam.ortho ? cam.orthoPixel / cam.zoom : cam.distance / static_cast<double>(cam.focalPixels(std::max(h, 1)));
  const double length = roundLength(0.2 * w * perPixel);
  const float px = static_cast<float>(length / perPixel);
  const glm::vec2 right(static_cast<float>(w) - 14.0f, static_cast<float>(h) - 16.0f);
  const glm::vec3 white(0.95f);
  o.lines.push_back({right - glm::vec2(px, 0.0f), right, white, 3.0f});
  o.lines.push_back({right - glm::vec2(px, 5.0f), right - glm::vec2(px, -5.0f), white, 1.5f});
  o.lines.push_back({right - glm::vec2(0.0f, 5.0f), right + glm::vec2(0.0f, 5.0f), white, 1.5f});
  char text[48];
  std::snprintf(text, sizeof text, "%g%s", length, anatomical ? " mm" : "");
  o.labels.push_back({right - glm::vec2(0.5f * px, 14.0f), text, white});
  return o;
}

namespace {
void fillRect(Image& img, float x0, float y0, float x1, float y1, glm::vec3 c) {
  const int ax = std::max(0, static_cast<int>(std::floor(x0))),
            bx = std::min(img.width, static_cast<int>(std::ceil(x1)));
  const int ay = std::max(0, static_cast<int>(std::floor(y0))),
            by = std::min(img.height, static_cast<int>(std::ceil(y1)));
  for (int y = ay; y < by; ++y)
    for (int x = ax; x < bx; ++x) img.at(x, y) = glm::vec4(c, 1.0f);
}
}  // namespace

void drawOverlay(Image& img, const Overlay& o) {
  for (const auto& l : o.lines) {
    const float len = glm::length(l.b - l.a);
    const int n = std::max(1, static_cast<int>(std::ceil(len * 2.0f)));
    const float r = 0.5f * l.width;
    for (int i = 0; i <= n; ++i) {
      const glm::vec2 p = glm::mix(l.a, l.b, static_cast<float>(i) / static_cast<float>(n));
      fillRect(img, p.x - r, p.y - r, p.x + r, p.y + r, l.color);
    }
  }
  // stb_easy_font's quads (axis-aligned rectangles, x, y, z and a colour per vertex), scaled 2x about the centre.
  std::vector<char> buffer(64 * 1024);
  for (const auto& label : o.labels) {
    std::vector<char> text(label.text.begin(), label.text.end());
    text.push_back('\0');
    const float tw = static_cast<float>(stb_easy_font_width(text.data())) * 2.0f, th = 7.0f * 2.0f;
    const int quads = stb_easy_font_print(0, 0, text.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
    const glm::vec2 at = label.centre - 0.5f * glm::vec2(tw, th);
    for (int q = 0; q < quads; ++q) {
      const float* v0 = reinterpret_cast<const float*>(buffer.data() + q * 4 * 16);
      const float* v2 = reinterpret_cast<const float*>(buffer.data() + (q * 4 + 2) * 16);
      fillRect(img, at.x + 2.0f * v0[0], at.y + 2.0f * v0[1], at.x + 2.0f * v2[0], at.y + 2.0f * v2[1], label.color);
    }
  }
}

}  // namespace vislab::render
