// The lab's lighting models, written once for every shader (the CPU's twins are render::shadePhong,
// shadeBlinnPhong and shadeGooch). n, l and v are unit vectors: the normal, towards the light, towards the
// eye; material = (k_a, k_d, k_s, alpha). The callers decide whether the surface is two-sided (faceViewer).

// n turned to face the eye: volumes have no inside and outside, so both sides of an iso-surface are lit.
vec3 faceViewer(vec3 n, vec3 v) { return dot(n, v) < 0.0 ? -n : n; }

// Phong (1975): (k_a + k_d max(n.l, 0), k_s (r.v)^alpha), to combine as base * x + white * y. A highlight below
// 2^-12 is left out, as the CPU does to skip the power where it cannot show.
vec2 phongTerms(vec3 n, vec3 l, vec3 v, vec4 material) {
  float diff = max(dot(n, l), 0.0);
  float rv = dot(reflect(-l, n), v);
  float spec = (diff > 0.0 && rv > 0.0 && material.w * log2(rv) > -12.0) ? pow(rv, material.w) : 0.0;
  return vec2(material.x + material.y * diff, material.z * spec);
}

// Blinn-Phong (Blinn 1977): as phongTerms with the half vector h = normalize(l + v) in place of r.
vec2 blinnPhongTerms(vec3 n, vec3 l, vec3 v, vec4 material) {
  float diff = max(dot(n, l), 0.0), nh = dot(n, normalize(l + v));
  float spec = diff > 0.0 && nh > 0.0 ? pow(nh, material.w) : 0.0;
  return vec2(material.x + material.y * diff, material.z * spec);
}

vec3 litColor(vec3 base, vec2 terms) { return base * terms.x + vec3(terms.y); }

// Gooch et al. (1998): cool-to-warm tone, gooch = (k_blue, k_yellow, alpha, beta); edge > 0 darkens the
// silhouette by min(1, |n.v| / edge).
vec3 goochColor(vec3 base, vec3 n, vec3 l, vec3 v, vec4 gooch, float edge) {
  float t = 0.5 * (1.0 + dot(n, l));
  vec3 col = t * (vec3(gooch.y, gooch.y, 0.0) + gooch.w * base) + (1.0 - t) * (vec3(0.0, 0.0, gooch.x) + gooch.z * base);
  if (edge > 0.0) col *= min(1.0, abs(dot(n, v)) / edge);
  return col;
}
