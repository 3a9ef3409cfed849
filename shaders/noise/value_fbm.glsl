// Value-noise fbm over a sin hash: six octaves of smoothly interpolated lattice values, each
// from fract(sin(dot(i, vec2(127.1, 311.7))) * 43758.5453). The interpolation is smooth, but
// every lattice value is as fragile as the hash itself, so a change of a few ulps in sin moves
// nearly every pixel (docs/stability.md).
float hash(vec2 p) { return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453); }

float noise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(hash(i), hash(i + vec2(1, 0)), u.x), mix(hash(i + vec2(0, 1)), hash(i + vec2(1, 1)), u.x),
             u.y);
}

float fbm(vec2 p) {
  float s = 0.0, a = 0.5;
  for (int o = 0; o < 6; o++) {
    s += a * noise(p);
    p = p * 2.03 + vec2(1.7, 9.2);
    a *= 0.5;
  }
  return s;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.y;
  float v = fbm(uv * 6.0);
  fragColor = vec4(mix(vec3(0.1, 0.2, 0.4), vec3(1.0, 0.9, 0.7), v), 1.0);
}
