#version 330 core
// The 2D field view: the scalar field (a R32F texture, row 0 = y 0 at the bottom) through the colormap, shaded by
// the velocity's LIC when the LIC panel asks: colour x mix(1, 2 l, strength), l the LIC stretched about its mean;
// then the one-pixel lines (streamlines, trails) over it.
#include "lib/colormap.glsl"
#include "lib/lic.glsl"
in vec2 vUv;
out vec4 fragColor;
uniform sampler2D field;
// LINES or LINE_COUNTS: the lab's #defines while lines are drawn, an overlay at the viewport's pixels
// (util::rasterizeLines, util::countLines).
#if defined(LINES) || defined(LINE_COUNTS)
uniform sampler2D lines;    // LINES: premultiplied, colour x (1 - a) + rgb puts the lines over the colour in order;
                            // LINE_COUNTS: n / 255, the lines of lineColor over the pixel
uniform ivec2 linesOrigin;  // the viewport's lower-left pixel
uniform vec4 lineColor;     // LINE_COUNTS: their one colour (straight alpha)
uniform float lineKeep;     // LINE_COUNTS: log2(1 - its alpha), what one line leaves of the colour below
#endif
void main() {
  vec3 c = licShade(mapValue(texture(field, vUv).r), vUv);
#if defined(LINES)
  vec4 l = texelFetch(lines, ivec2(gl_FragCoord.xy) - linesOrigin, 0);
  c = l.rgb + c * (1.0 - l.a);
#elif defined(LINE_COUNTS)
  float n = texelFetch(lines, ivec2(gl_FragCoord.xy) - linesOrigin, 0).r * 255.0;
  float through = exp2(n * lineKeep);  // (1 - a)^n: what n lines of alpha a leave of the colour below
  c = mix(lineColor.rgb, c, through);
#endif
  fragColor = vec4(c, 1.0);
}
