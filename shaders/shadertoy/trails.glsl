// The image of the trails example: Buffer A on iChannel0, with a slight glow.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.xy;
  vec3 c = texture(iChannel0, uv).rgb;
  fragColor = vec4(pow(c, vec3(0.8)), 1.0);
}
