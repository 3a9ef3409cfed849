// Buffer B: depends only on the frame's time (read by A and the Image pass this frame).
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor = vec4(0.0, 0.0, fract(iTime * 3.0 + fragCoord.x / iResolution.x), 1.0);
}
