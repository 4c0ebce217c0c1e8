#version 330 core
// Each point's colour, blended between the two ends of a segment (app/views/field2d_view.cpp).
in vec4 lineColor;
out vec4 fragColor;
void main() {
  fragColor = lineColor;
}
