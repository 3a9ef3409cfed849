// iMouse semantics: a red disc at iMouse.xy, a green disc at abs(iMouse.zw) (where the button
// went down), and in blue the signs of z (held: 0.5) and w (click frame: 0.25).
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  float r = step(length(fragCoord - iMouse.xy), 6.0);
  float g = step(length(fragCoord - abs(iMouse.zw)), 6.0);
  float b = (iMouse.z > 0.0 ? 0.5 : 0.0) + (iMouse.w > 0.0 ? 0.25 : 0.0);
  fragColor = vec4(r, g, b, 1.0);
}
