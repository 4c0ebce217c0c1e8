#version 330 core
// Lines over the 2D field view (streamlines as GL_LINES): positions in cells, cell centre (i, j) at the centre of
// texel (i, j) of the field texture, so the lines sit where the overlay would draw them.
layout(location = 0) in vec2 cell;
uniform vec2 gridSize;  // cells
void main() {
  gl_Position = vec4(2.0 * (cell + 0.5) / gridSize - 1.0, 0.0, 1.0);
}
