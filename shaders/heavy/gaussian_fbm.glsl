// Heavy-compile shape: nested constant-bound loops. A depth-of-field style blur of a procedural
// fbm pattern: the Gaussian weights are computed into a local array, and the R x R tap loops index
// it with the loop counters, so NIR force-unrolls both loops (an array indexed by the induction
// variable with trip count == array size) and inlines fbm (5 octaves, itself unrolled) into every
// tap: R*R copies of the pattern in one basic block.
#ifndef R
#define R 11
#endif

float hash(vec2 p) {
  p = fract(p * vec2(123.34, 456.21));
  p += dot(p, p + 45.32);
  return fract(p.x * p.y);
}
float noise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(hash(i), hash(i + vec2(1, 0)), u.x), mix(hash(i + vec2(0, 1)), hash(i + vec2(1, 1)), u.x), u.y);
}
float fbm(vec2 p) {
  float s = 0.0, a = 0.5;
  mat2 m = mat2(1.6, 1.2, -1.2, 1.6);
  for (int o = 0; o < 5; o++) {
    s += a * noise(p);
    p = m * p;
    a *= 0.5;
  }
  return s;
}
vec3 pattern(vec2 uv) {
  float f = fbm(uv * 3.0 + vec2(0.1 * iTime, 0.0));
  float g = fbm(uv * 3.0 + 4.0 * f);
  return mix(vec3(0.1, 0.2, 0.4), vec3(1.0, 0.8, 0.5), g) * (0.6 + 0.4 * f);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.y;
  float w[R];
  float sum = 0.0;
  for (int i = 0; i < R; i++) {
    float x = float(i - R / 2);
    w[i] = exp(-0.5 * x * x / 4.0);
    sum += w[i];
  }
  // the blur radius grows away from the focal line
  float radius = 2.0 * abs(uv.y - 0.5) / iResolution.y;
  vec3 col = vec3(0.0);
  for (int j = 0; j < R; j++)
    for (int i = 0; i < R; i++)
      col += w[i] * w[j] * pattern(uv + radius * vec2(i - R / 2, j - R / 2));
  fragColor = vec4(col / (sum * sum), 1.0);
}
