// dFdx / dFdy / fwidth: GLSL ES 3.00 leaves their accuracy to the implementation (coarse or fine,
// per 2x2 quad). f depends on x*y, so a coarse derivative differs from a fine one by a row.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.xy;
  float f = uv.x * uv.y * 40.0 + uv.x * uv.x * 20.0;
  fragColor = vec4(dFdx(f) * 0.75, dFdy(f) * 0.8, fwidth(f) * 0.4, 1.0);
}
