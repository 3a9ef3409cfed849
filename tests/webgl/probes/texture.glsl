// Samples iChannel0 (configured by the case: filter, wrap, vflip) over uv in [-0.5, 1.5] x
// [-0.25, 1.25], so clamp and repeat show outside [0, 1]; texel centres land on pixel centres
// for the 8x8 grid at 64x36 (nearest is then exact).
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = vec2(-0.5, -0.25) + fragCoord / iResolution.xy * vec2(2.0, 1.5);
  fragColor = vec4(texture(iChannel0, uv).rgb, 1.0);
}
