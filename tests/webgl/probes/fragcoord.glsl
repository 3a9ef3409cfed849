// fragCoord is at pixel centres (x.5), y up; iResolution = (w, h, 1).
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 f = fract(fragCoord);                       // 0.5 everywhere
  vec2 uv = fragCoord / iResolution.xy;
  fragColor = vec4(uv.x, uv.y, f.x * f.y * 4.0 * iResolution.z * 0.5, 0.0);
}
