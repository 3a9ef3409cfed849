// WebGL2 (ANGLE) zero-initialises locals declared without a value; GLSL leaves them undefined.
// ANGLE: c = (0.25 + 0, 4 * 0.125, 0) -> (0.25, 0.5, 0).
float accumulate(float x, int n) {
  float sum;
  for (int i = 0; i < n; i++) sum += x;
  return sum;
}
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec3 c;
  c.x += 0.25;
  c.y = accumulate(0.125, 4 + int(iResolution.z) - 1);
  vec2 scratch[3];
  c.z = scratch[int(fragCoord.x) % 3].y + fragCoord.x / iResolution.x * 0.5;
  fragColor = vec4(c, 1.0);
}
