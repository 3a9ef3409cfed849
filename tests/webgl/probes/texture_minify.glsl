// General minification of gradient32.png with mipmaps: a rotated, scaled lookup (the level of
// detail and the blend between levels are the implementation's).
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 p = (fragCoord - 0.5 * iResolution.xy) / iResolution.y;
  float a = 0.4;
  vec2 uv = mat2(cos(a), sin(a), -sin(a), cos(a)) * p * (1.5 + 2.5 * fragCoord.x / iResolution.x);
  fragColor = vec4(texture(iChannel0, uv).rgb, 1.0);
}
