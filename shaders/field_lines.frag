#version 330 core
// One colour for every line (app/views/field2d_view.cpp).
uniform vec4 color;
out vec4 fragColor;
void main() {
  fragColor = color;
}
