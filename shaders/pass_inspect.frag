#version 330 core
// ShaderToy pass inspector: shows one pass's float target, with NaN, Inf and values outside 0..1 marked in loud
// colours when `mark` is on (the counts beside it come from the same tests on the CPU).
in vec2 vUv;
out vec4 fragColor;
uniform sampler2D src;
uniform int mark;

void main() {
  // texelFetch, not texture: a filtered read weighs an Inf neighbour by 0, and 0 x Inf is NaN.
  vec4 c = texelFetch(src, ivec2(gl_FragCoord.xy), 0);
  if (mark == 1) {
    // By the bits (exponent all ones; mantissa zero for Inf), which fast-math compilers cannot fold away.
    uvec4 bits = floatBitsToUint(c);
    bvec4 special = equal(bits & uvec4(0x7f800000u), uvec4(0x7f800000u));
    bvec4 mantissa = notEqual(bits & uvec4(0x007fffffu), uvec4(0u));
    if (any(bvec4(special.x && mantissa.x, special.y && mantissa.y, special.z && mantissa.z, special.w && mantissa.w))) {
      fragColor = vec4(1.0, 0.0, 1.0, 1.0);  // NaN: magenta
      return;
    }
    if (any(special)) {
      fragColor = vec4(1.0, 1.0, 0.0, 1.0);  // Inf: yellow
      return;
    }
    if (any(lessThan(c.rgb, vec3(0.0)))) {
      fragColor = vec4(0.0, 1.0, 1.0, 1.0);  // below 0: cyan
      return;
    }
    if (any(greaterThan(c.rgb, vec3(1.0)))) {
      fragColor = vec4(1.0, 0.5, 0.0, 1.0);  // above 1: orange
      return;
    }
  }
  fragColor = vec4(clamp(c.rgb, 0.0, 1.0), 1.0);
}
