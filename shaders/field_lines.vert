#version 330 core
// Lines over the 2D field view (streamlines as GL_LINES): positions in cells, cell centre (i, j) at the centre of
// texel (i, j) of the field texture, so the lines sit where the overlay would draw them; a colour per point (the
// speed's, or one for all: app/views/field2d_view.cpp).
layout(location = 0) in vec2 cell;
layout(location = 1) in vec4 color;
uniform vec2 gridSize;  // cells
out vec4 lineColor;
void main() {
  lineColor = color;
  gl_Position = vec4(2.0 * (cell + 0.5) / gridSize - 1.0, 0.0, 1.0);
}
