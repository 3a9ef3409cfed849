// fragCoord semantics: pixel centres (x + 0.5), y up from the bottom row, iResolution.
// R: a 16-px ramp in x (exact steps of 1/16 + 1/32), G: y / height, B: every other column.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  float r = fract(fragCoord.x / 16.0);
  float g = fragCoord.y / iResolution.y;
  float b = step(0.5, fract(fragCoord.x * 0.5));
  fragColor = vec4(r, g, b, 1.0);
}
