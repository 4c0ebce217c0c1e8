// Cube A of examples/shadertoy_cubemap.json: a sky drawn once per face texel along its ray (rayDir), with a sun that
// circles and a latitude / longitude grid coloured by the axis it faces, so a wrong face shows at once.
void mainCubemap(out vec4 fragColor, in vec2 fragCoord, in vec3 rayOri, in vec3 rayDir) {
  vec3 d = normalize(rayDir);
  vec3 sky = mix(vec3(0.85, 0.75, 0.6), vec3(0.15, 0.35, 0.8), clamp(d.y * 0.5 + 0.5, 0.0, 1.0));
  if (d.y < 0.0) sky = mix(vec3(0.25, 0.22, 0.2), vec3(0.45, 0.4, 0.35), exp(8.0 * d.y));
  vec3 sun = normalize(vec3(cos(0.3 * iTime), 0.35, sin(0.3 * iTime)));
  sky += vec3(1.0, 0.8, 0.5) * pow(max(dot(d, sun), 0.0), 400.0) * 4.0;
  float lat = asin(clamp(d.y, -1.0, 1.0)), lon = atan(d.z, d.x);
  float grid = max(smoothstep(0.996, 1.0, abs(cos(lat * 9.0))), smoothstep(0.996, 1.0, abs(cos(lon * 6.0))));
  fragColor = vec4(mix(sky, abs(d), 0.45 * grid), 1.0);
}
