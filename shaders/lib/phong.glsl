// Phong reflection (ambient + diffuse + specular) with material = (k_a, k_d, k_s, alpha).
// Returns (ambient + diffuse factor, specular term): colour = base * x + specular colour * y.
vec2 phongTerms(vec3 n, vec3 toLight, vec3 toEye, vec4 material) {
  float diff = max(dot(n, toLight), 0.0);
  vec3 r = reflect(-toLight, n);
  float spec = diff > 0.0 ? pow(max(dot(r, toEye), 0.0), material.w) : 0.0;
  return vec2(material.x + material.y * diff, material.z * spec);
}
