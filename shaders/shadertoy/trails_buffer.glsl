// Buffer A of the trails example: a bright dot circles (or follows the mouse while a button is down) and
// the buffer keeps 97 % of its own previous frame on iChannel0: feedback, as ShaderToy's buffers do.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.xy;
  vec2 dot = iMouse.z > 0.0 ? iMouse.xy : iResolution.xy * (0.5 + 0.3 * vec2(cos(2.0 * iTime), sin(3.0 * iTime)));
  float d = length(fragCoord - dot) / iResolution.y;
  vec3 previous = texture(iChannel0, uv).rgb * 0.97;
  vec3 ink = 0.5 + 0.5 * cos(iTime + vec3(0.0, 2.0, 4.0));
  fragColor = vec4(max(previous, ink * smoothstep(0.03, 0.0, d)), 1.0);
}
