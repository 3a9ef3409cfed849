// The Image pass forces alpha to 1 whatever mainImage writes.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor = vec4(fragCoord / iResolution.xy, 0.5, 0.0);
}
