#version 330 core
// A/B compare: composes the two sides' pictures into the view (side by side, a wipe, |A - B| amplified, or
// one of them: flicker).
in vec2 vUv;
out vec4 fragColor;
uniform sampler2D texA;
uniform sampler2D texB;
uniform int bottomUpA;  // 1: the texture's row 0 is the bottom (a framebuffer), 0: the top (a CPU image)
uniform int bottomUpB;
uniform int arrangement;     // 0 side by side, 1 wipe, 2 difference, 3 flicker (A or B by showB)
uniform int showB;      // flicker: 1 while B is shown
uniform float wipe;     // wipe position, fraction of the width
uniform float gain;     // difference amplification

// A side's colour as its 8-bit picture holds it: float targets (the ShaderToy image) are clamped and rounded, so
// the difference is of what each side shows, as `vislab compare` measures the screenshots.
vec3 fetch(sampler2D t, int bottomUp, vec2 uv) {
  vec3 c = texture(t, vec2(uv.x, bottomUp == 1 ? uv.y : 1.0 - uv.y)).rgb;
  return floor(clamp(c, 0.0, 1.0) * 255.0 + 0.5) / 255.0;
}

void main() {
  if (arrangement == 0) {
    bool left = vUv.x < 0.5;
    vec2 uv = vec2(left ? 2.0 * vUv.x : 2.0 * vUv.x - 1.0, vUv.y);
    fragColor = vec4(left ? fetch(texA, bottomUpA, uv) : fetch(texB, bottomUpB, uv), 1.0);
  } else if (arrangement == 1) {
    fragColor = vec4(vUv.x < wipe ? fetch(texA, bottomUpA, vUv) : fetch(texB, bottomUpB, vUv), 1.0);
  } else if (arrangement == 3) {
    fragColor = vec4(showB == 1 ? fetch(texB, bottomUpB, vUv) : fetch(texA, bottomUpA, vUv), 1.0);
  } else {
    fragColor = vec4(clamp(abs(fetch(texA, bottomUpA, vUv) - fetch(texB, bottomUpB, vUv)) * gain, 0.0, 1.0), 1.0);
  }
}
