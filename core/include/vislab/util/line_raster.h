#pragma once
// Lines one pixel wide drawn on the CPU into an RGBA8 overlay: what a software OpenGL spends most of its time on
// when it draws a thousand streamlines as GL lines (it sets up every segment on one thread), done in bands of rows
// in parallel. The overlay is premultiplied: each line goes over the earlier ones as GL's
// (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) blending would put it over the picture, so picture x (1 - a) + rgb is the same
// as drawing the lines in order over the picture.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace vislab::util {

// The segments of each band of rows (per chunk of the segments), kept between calls: a caller drawing every frame
// allocates them once.
struct LineBins {
  std::vector<std::vector<uint32_t>> bands;
};

struct LineOverlay {
  using Ink = std::array<int32_t, 4>;  // a colour as premultiplied r, g, b, a in 16.16 fixed point (0..255)
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // row 0 at the bottom (as GL's textures), premultiplied colour and coverage
  LineBins bins;
  std::vector<Ink> inks;  // the points' colours as drawn, kept between calls
};

// Lines of one colour need no order: n of them over a pixel leave picture x (1 - a)^n + rgb (1 - (1 - a)^n), so
// counting the lines that cross each pixel is enough (a byte a pixel, saturating at 255). Without an order the
// segments need no bands either: each worker counts its share into its own picture and the pictures are added.
struct LineCounts {
  int width = 0, height = 0;
  std::vector<uint8_t> counts;               // row 0 at the bottom
  std::vector<std::vector<uint8_t>> shares;  // the other workers' counts, kept between calls
};

// Draws the segments (point pairs, in pixels: pixel (i, j) covers [i, i + 1) x [j, j + 1), y up) into `out`,
// resized to width x height and cleared first. colors: one per point, interpolated along each segment, or empty
// for `color` everywhere. A segment lights one pixel per column (per row where it is steeper) whose centre lies
// in [a, b) along that axis, the one it crosses there (a DDA); b is left to the segment that starts there, so a
// polyline's joints are drawn once. Points in other units are taken to pixels as (p + offset) x scale on the way
// (the caller saves a pass over them).
void rasterizeLines(std::span<const glm::vec2> points, std::span<const glm::vec4> colors, glm::vec4 color, int width,
                    int height, LineOverlay& out, glm::vec2 scale = glm::vec2(1.0f),
                    glm::vec2 offset = glm::vec2(0.0f));
// The same pixels, counted.
void countLines(std::span<const glm::vec2> points, int width, int height, LineCounts& out,
                glm::vec2 scale = glm::vec2(1.0f), glm::vec2 offset = glm::vec2(0.0f));

}  // namespace vislab::util
