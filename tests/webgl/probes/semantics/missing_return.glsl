// A non-void function that falls off its end: WebGL2 (ANGLE) returns zero / false.
float pick(float x) {
  if (x > 0.5) return 1.0;
}
bool isBig(float x) {
  if (x > 0.75) return true;
}
vec2 half2(vec2 p) {
  if (p.x > 1e9) return p * 0.5;
}
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.xy;
  fragColor = vec4(pick(uv.x) * 0.5 + 0.25, isBig(uv.y) ? 1.0 : 0.5, half2(uv).x + 0.125, 1.0);
}
