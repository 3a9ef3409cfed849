// The site's favourite hash, fract(sin(x) * 43758.5453), plus value-noise fbm built on it: it
// amplifies ulp differences in sin() into different pixels (chaotic by construction).
float hash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }
float noise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(hash(i), hash(i + vec2(1, 0)), u.x), mix(hash(i + vec2(0, 1)), hash(i + 1.0), u.x), u.y);
}
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 p = fragCoord / iResolution.y * 6.0;
  float f = 0.0, a = 0.5;
  for (int k = 0; k < 5; k++) { f += a * noise(p); p *= 2.03; a *= 0.5; }
  fragColor = vec4(hash(fragCoord), f, hash(fragCoord * 0.37 + 11.0), 1.0);
}
