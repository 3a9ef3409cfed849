// Buffer A of nonfinite_image.glsl: w = 1 everywhere, x = +Inf where fragCoord.x > 3.
void mainImage(out vec4 c, in vec2 f) {
  c = vec4(f.x > 3.0 ? uintBitsToFloat(0x7f800000u) : f.x, f.y, 0.0, 1.0);
}
