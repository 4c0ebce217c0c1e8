// The image of examples/shadertoy_cubemap.json: a mirror sphere and the sky of Cube A (iChannel0, a samplerCube)
// seen by a camera that circles it; the reflection and the background are both cube map lookups.
// @iChannel0 cubeA
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 p = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
  float a = 0.2 * iTime + 0.6;
  vec3 eye = vec3(3.2 * cos(a), 0.9, 3.2 * sin(a)), fwd = normalize(-eye);
  vec3 right = normalize(cross(fwd, vec3(0, 1, 0))), up = cross(right, fwd);
  vec3 rd = normalize(fwd * 1.8 + p.x * right + p.y * up);
  float b = dot(eye, rd), c = dot(eye, eye) - 1.0, h = b * b - c;  // the unit sphere at the origin
  vec3 col = texture(iChannel0, rd).rgb;
  if (h > 0.0) {
    vec3 n = normalize(eye + (-b - sqrt(h)) * rd);
    float fresnel = 0.25 + 0.75 * pow(1.0 - max(dot(-rd, n), 0.0), 3.0);
    col = mix(vec3(0.05), texture(iChannel0, reflect(rd, n)).rgb, fresnel);
  }
  fragColor = vec4(pow(col, vec3(0.9)), 1.0);
}
