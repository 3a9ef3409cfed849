// A stable scene: an analytic ray-sphere intersection (no marching, no epsilons), Lambert
// shading over a sky gradient. Every stress check should pass.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = (fragCoord - 0.5 * iResolution.xy) / iResolution.y;
  vec3 ro = vec3(0, 0, 3), rd = normalize(vec3(uv, -1.5));
  vec3 col = mix(vec3(0.2, 0.3, 0.5), vec3(0.8, 0.9, 1.0), 0.5 + 0.5 * rd.y);
  float b = dot(ro, rd), c = dot(ro, ro) - 1.0, h = b * b - c;
  if (h > 0.0) {
    vec3 n = normalize(ro + rd * (-b - sqrt(h)));
    col = vec3(0.9, 0.6, 0.3) * max(dot(n, normalize(vec3(1, 1, 1))), 0.05);
  }
  fragColor = vec4(col, 1.0);
}
