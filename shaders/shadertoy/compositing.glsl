// Direct volume rendering with three compositing schemes (course assignment 1, task 3a), written for
// vislab after the course's description: an animated volume of two radial sine waves in the box
// [-0.5, 0.5]^3, 150 samples per ray, a blue-white-red transfer function with alpha 0.1 v (0 below 0.2).
// Runs unchanged on shadertoy.com (technique 0 there); in the lab `technique` follows the Compositing panel's
// mode, as the ray casters do: composite (accumulation), MIP or average.

uniform int technique; // @setting mode composite mip average

const int NUM_SAMPLES = 150;
const float VOXEL_WIDTH = 1.0 / 64.0;
const vec3 BOX_MIN = vec3(-0.5);
const vec3 BOX_MAX = vec3(0.5);
const vec3 BACKGROUND = vec3(0.1, 0.2, 0.4);

// Two radial sine waves travelling out of two centres; values in [0, 1].
float volumeAt(vec3 p, float t) {
  float a = sin(20.0 * length(p - vec3(0.25, 0.0, 0.0)) - 3.0 * t);
  float b = sin(16.0 * length(p + vec3(0.25, 0.1, 0.0)) - 2.0 * t);
  return clamp(0.5 + 0.25 * (a + b), 0.0, 1.0);
}

// Blue (0) - white (0.5) - red (1); opacity 0.1 v, none below 0.2.
vec4 transferFunction(float v) {
  vec3 c = v < 0.5 ? mix(vec3(0.0, 0.0, 1.0), vec3(1.0), v * 2.0) : mix(vec3(1.0), vec3(1.0, 0.0, 0.0), v * 2.0 - 1.0);
  return vec4(c, v < 0.2 ? 0.0 : 0.1 * v);
}

// Slab test: entry and exit distances of the ray with the box; tNear > tFar means a miss.
vec2 intersectBox(vec3 ro, vec3 rd) {
  vec3 inv = 1.0 / rd;
  vec3 t0 = (BOX_MIN - ro) * inv, t1 = (BOX_MAX - ro) * inv;
  vec3 lo = min(t0, t1), hi = max(t0, t1);
  return vec2(max(max(lo.x, lo.y), max(lo.z, 0.0)), min(min(hi.x, hi.y), hi.z));
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
  float angle = 0.3 * iTime;
  vec3 eye = vec3(1.5 * cos(angle), 0.5, 1.5 * sin(angle));
  vec3 fwd = normalize(-eye), right = normalize(cross(fwd, vec3(0.0, 1.0, 0.0))), up = cross(right, fwd);
  vec3 rd = normalize(fwd * 1.8 + uv.x * right + uv.y * up);
  vec2 hit = intersectBox(eye, rd);
  if (hit.x > hit.y) {
    fragColor = vec4(BACKGROUND, 1.0);
    return;
  }
  float stepLength = (hit.y - hit.x) / float(NUM_SAMPLES);
  vec3 color = vec3(0.0);
  float alpha = 0.0, maxValue = 0.0, sum = 0.0;
  for (int i = 0; i < NUM_SAMPLES; ++i) {
    vec3 p = eye + rd * (hit.x + (float(i) + 0.5) * stepLength);
    float v = volumeAt(p, iTime);
    if (technique == 0) {
      vec4 s = transferFunction(v);
      // Opacity correction for the sample spacing relative to a voxel (course formula).
      s.a = 1.0 - pow(1.0 - s.a, 1.0 / (float(NUM_SAMPLES) * VOXEL_WIDTH));
      color += (1.0 - alpha) * s.a * s.rgb;  // front-to-back: C += (1 - A) a C
      alpha += (1.0 - alpha) * s.a;          //                A += (1 - A) a
      if (alpha > 0.99) break;
    } else if (technique == 1) {
      maxValue = max(maxValue, v);
    } else {
      sum += v;
    }
  }
  if (technique == 1) {
    vec4 s = transferFunction(maxValue);
    color = s.rgb;
    alpha = maxValue;
  } else if (technique == 2) {
    float mean = sum / float(NUM_SAMPLES);
    color = transferFunction(mean).rgb;
    alpha = mean;
  }
  fragColor = vec4(mix(BACKGROUND, color / max(alpha, 1e-4), alpha), 1.0);
  if (technique == 0) fragColor = vec4(color + (1.0 - alpha) * BACKGROUND, 1.0);
}
